// Which kernel table runs: the best the processor supports, or SPLINEPACE_KERNEL's choice.
#include <atomic>
#include <cstdlib>
#include <string>

#include "kernels.hpp"
#include "splinepace/error.hpp"
#include "splinepace/kernels.hpp"

namespace splinepace {
namespace {

/// The tables of this build, best first, with whether the processor runs them.
struct Candidate {
  const kernels::Table* table;
  bool supported;
};

std::vector<Candidate> candidates() {
#if defined(__x86_64__) && defined(SPLINEPACE_DISPATCH)
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
  const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  return {{&kernels::avx512, avx512}, {&kernels::avx2, avx2}, {&kernels::baseline, true}};
#else
  return {{&kernels::baseline, true}};
#endif
}

const kernels::Table* find(std::string_view name) {
  for (const Candidate& c : candidates())
    if (name == c.table->name) {
      if (!c.supported)
        throw Error(ErrorCode::invalid_argument,
                    "kernel '" + std::string(name) + "' needs instructions this processor does not have");
      return c.table;
    }
  std::string names;
  for (const Candidate& c : candidates()) names += (names.empty() ? "" : ", ") + std::string(c.table->name);
  throw Error(ErrorCode::invalid_argument, "no kernel '" + std::string(name) + "' in this build (it has " + names + ")");
}

const kernels::Table* initial() {
  if (const char* env = std::getenv("SPLINEPACE_KERNEL"); env && *env) return find(env);
  for (const Candidate& c : candidates())
    if (c.supported) return c.table;
  return &kernels::baseline;
}

std::atomic<const kernels::Table*>& current() {
  static std::atomic<const kernels::Table*> table{initial()};
  return table;
}

}  // namespace

const kernels::Table& kernels::active() { return *current().load(std::memory_order_relaxed); }

std::string_view active_kernel() { return kernels::active().name; }

std::vector<std::string_view> supported_kernels() {
  std::vector<std::string_view> out;
  for (const Candidate& c : candidates())
    if (c.supported) out.push_back(c.table->name);
  return out;
}

void use_kernel(std::string_view name) { current().store(find(name), std::memory_order_relaxed); }

}  // namespace splinepace
