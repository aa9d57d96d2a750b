// The processor-specific kernels of the hot loops (the exact method's batch, the fast method's
// placement): the same C++ compiled once for each target, baseline x86-64 (SSE2), AVX2 with FMA
// and AVX-512, chosen at run time for the processor the program runs on, so that a build without
// -march=native (a distribution package, a pip install) runs at the native build's speed.
// The kernels agree to a few ulps of the path length (FMA contracts differently, and the AVX-512
// one takes square roots from the processor's estimate refined by Newton steps).
//
// Why GCC's target pragmas and not a SIMD library (Google Highway): the kernels are plain loops
// without branches that the compiler vectorizes for each target as it is; Highway would mean
// rewriting each of them in its operations. The environment variable SPLINEPACE_KERNEL
// (baseline, avx2, avx512) chooses one, e.g. to compare them.
#pragma once

#include <string_view>
#include <vector>

namespace splinepace {

/// The kernel in use: "avx512", "avx2" or "baseline" (the best this processor and build have,
/// unless SPLINEPACE_KERNEL or use_kernel() chose another).
std::string_view active_kernel();

/// The kernels this processor can run, best first ("baseline" always, last).
std::vector<std::string_view> supported_kernels();

/// Runs the hot loops with kernel `name` from now on, in every thread.
/// @throws Error (invalid_argument) for a name that is not a kernel, or one this processor lacks.
void use_kernel(std::string_view name);

}  // namespace splinepace
