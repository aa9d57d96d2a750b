// The kernels for x86-64 processors with AVX-512 (F, DQ, VL, BW: Skylake-SP, Ice Lake, Zen 4 and
// later), with 512-bit vectors.
#include <immintrin.h>

#include "kernel_headers.hpp"

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe,prefer-vector-width=512")
namespace splinepace::kernels {
#define SPLINEPACE_KERNEL_NAME "avx512"
#define SPLINEPACE_KERNEL_TABLE avx512
#define SPLINEPACE_KERNEL_AVX512 1
#include "kernels.inl"
}  // namespace splinepace::kernels
#pragma GCC pop_options
