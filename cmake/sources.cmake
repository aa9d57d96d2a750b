# The source files of each library and of the command, relative to the project root: one list
# for the native build (CMakeLists.txt) and the WebAssembly build (web/CMakeLists.txt).
set(SPLINEPACE_CORE_SOURCES
  src/arc_length.cpp src/cubic_spline.cpp src/curvature_rule.cpp src/easing.cpp src/fast_placement.cpp
  src/implicit.cpp src/input_data.cpp src/interpolants.cpp src/large_allocator.cpp src/measures.cpp src/motion.cpp src/paper_method.cpp
  src/path_integral.cpp src/placement.cpp src/rules.cpp src/frames.cpp src/time_optimal.cpp src/kernels/dispatch.cpp src/kernels/kernels_baseline.cpp)
# The hot loops once more for each x86-64 target chosen at run time (src/kernels/).
set(SPLINEPACE_X86_KERNEL_SOURCES src/kernels/kernels_avx2.cpp src/kernels/kernels_avx512.cpp)
set(SPLINEPACE_EXPR_SOURCES expr/src/expression.cpp expr/src/speed_expression.cpp)
# The job layer: one sampling run from its description, for every front end.
set(SPLINEPACE_JOB_SOURCES
  job/src/columns.cpp job/src/options.cpp job/src/path.cpp job/src/plan.cpp job/src/reports.cpp job/src/run.cpp
  job/src/many.cpp job/src/sampler.cpp
  job/src/worker_pool.cpp)
set(SPLINEPACE_IO_SOURCES
  io/src/csv.cpp io/src/features.cpp io/src/input.cpp io/src/numbers.cpp io/src/points.cpp io/src/samples.cpp
  io/src/svg_path.cpp io/src/svg_plot.cpp io/src/text.cpp)
# The command without main(): tools/cli/run.hpp runs one command line.
set(SPLINEPACE_CLI_SOURCES
  tools/cli/run.cpp tools/cli/commands.cpp tools/cli/common.cpp tools/cli/sample.cpp tools/cli/plots.cpp tools/cli/frames_plot.cpp
  tools/cli/figures.cpp)
