// The kernels for x86-64 processors with AVX2 and FMA (Haswell, Zen and later).
#include "kernel_headers.hpp"

#if defined(__clang__)  // clang has no GCC target pragma: the attribute on every function instead
#pragma clang attribute push(__attribute__((target("avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe")
#endif
namespace splinepace::kernels {
#define SPLINEPACE_KERNEL_NAME "avx2"
#define SPLINEPACE_KERNEL_TABLE avx2
#include "kernels.inl"
}  // namespace splinepace::kernels
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
