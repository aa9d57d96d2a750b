// The kernels for x86-64 processors with AVX2 and FMA (Haswell, Zen and later).
#include "kernel_headers.hpp"

#pragma GCC push_options
#pragma GCC target("avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe")
namespace splinepace::kernels {
#define SPLINEPACE_KERNEL_NAME "avx2"
#define SPLINEPACE_KERNEL_TABLE avx2
#include "kernels.inl"
}  // namespace splinepace::kernels
#pragma GCC pop_options
