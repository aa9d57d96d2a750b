// Replays every seed input and every input a fuzzing run once found (a crash or a timeout,
// tests/fuzz/regressions/TARGET) through the fuzz targets' bodies: each must finish, quickly,
// without breaking an invariant.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int fuzz_readers(const uint8_t* data, size_t size);
int fuzz_expressions(const uint8_t* data, size_t size);
int fuzz_fit_place(const uint8_t* data, size_t size);

namespace {

void replay(const std::string& target, int (*body)(const uint8_t*, size_t)) {
  std::size_t n = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const std::filesystem::path dir = std::filesystem::path(SPLINEPACE_FUZZ_DIR) / kind / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const auto t0 = std::chrono::steady_clock::now();
      body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // Not a timing test: a bound a hundred times the usual cost catches only a hang.
      EXPECT_LT(seconds, 30.0) << e.path();
      ++n;
    }
  }
  EXPECT_GT(n, 0u) << target;
}

}  // namespace

TEST(FuzzRegressions, Readers) { replay("readers", fuzz_readers); }
TEST(FuzzRegressions, Expressions) { replay("expressions", fuzz_expressions); }
TEST(FuzzRegressions, FitPlace) { replay("fit_place", fuzz_fit_place); }
