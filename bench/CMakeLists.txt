find_package(benchmark REQUIRED)
# Baselines a user would otherwise write, from Debian's packages (libboost-dev, libgsl-dev).
find_package(Boost 1.71 REQUIRED)
find_package(GSL REQUIRED)
add_executable(splinepace_bench fit_bench.cpp place_bench.cpp baselines_bench.cpp)
target_link_libraries(splinepace_bench PRIVATE splinepace benchmark::benchmark_main Boost::headers GSL::gsl
                                               splinepace_warnings)
