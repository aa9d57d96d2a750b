// The kernels for x86-64 processors with AVX-512 (F, DQ, VL, BW: Skylake-SP, Ice Lake, Zen 4 and
// later), with 512-bit vectors.
#include <immintrin.h>

#include "kernel_headers.hpp"

#if defined(__clang__)  // clang has no GCC target pragma: the attribute on every function instead
#pragma clang attribute push(__attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe,prefer-vector-width=512")
#endif
namespace splinepace::kernels {
#define SPLINEPACE_KERNEL_NAME "avx512"
#define SPLINEPACE_KERNEL_TABLE avx512
#define SPLINEPACE_KERNEL_AVX512 1
#include "kernels.inl"
}  // namespace splinepace::kernels
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
