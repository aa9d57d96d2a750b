// The kernels for any processor of the build's architecture (the build's own flags).
#include "kernel_headers.hpp"

namespace splinepace::kernels {
#define SPLINEPACE_KERNEL_NAME "baseline"
#define SPLINEPACE_KERNEL_TABLE baseline
#include "kernels.inl"
}  // namespace splinepace::kernels
