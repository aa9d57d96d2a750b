// Helpers for the libFuzzer targets: a reader of typed values from the fuzzer's bytes, and a
// check that stops the run (a "crash" libFuzzer keeps) when an invariant breaks.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// A target is libFuzzer's entry point, or, in the regression test that replays the corpora
// and every input a run once found (tests/fuzz/regressions), a plain function.
#ifdef SPLINEPACE_FUZZ_REGRESSION
#define FUZZ_TARGET(name) int fuzz_##name(const uint8_t* data, size_t size)
#else
#define FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#endif

namespace fuzz {

/// Fails the run: libFuzzer records the input as a crash.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
  }
}

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double number() {
    double v = 0;
    if (pos_ + sizeof v <= size_) {
      std::memcpy(&v, data_ + pos_, sizeof v);
      pos_ += sizeof v;
    } else {
      pos_ = size_;
    }
    return v;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace fuzz
