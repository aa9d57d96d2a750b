find_package(benchmark REQUIRED)
# Baselines a user would otherwise write, from Debian's packages (libboost-dev, libgsl-dev).
find_package(Boost 1.71 REQUIRED)
find_package(GSL REQUIRED)
add_executable(splinepace_bench fit_bench.cpp place_bench.cpp paper_bench.cpp baselines_bench.cpp limits_bench.cpp)
target_link_libraries(splinepace_bench PRIVATE splinepace benchmark::benchmark_main Boost::headers GSL::gsl
                                               splinepace_warnings)
# The same random walk as a CSV file, for timing the command from outside (scripts/end-to-end).
add_executable(splinepace_walk write_walk.cpp)
target_link_libraries(splinepace_walk PRIVATE splinepace benchmark::benchmark splinepace_warnings)
# The Boost.Math composite as a program, timed from outside like the command (scripts/end-to-end),
# compiled as its user would: -O2 -march=native.
add_executable(splinepace_boost_walk boost_walk.cpp)
target_link_libraries(splinepace_boost_walk PRIVATE splinepace Boost::headers splinepace_warnings)
target_compile_options(splinepace_boost_walk PRIVATE -O2 -march=native)
# Every benchmark once, untimed: it runs, its counters are finite and its error counters within
# the limits it states (smoke.py), so the baselines are exercised by every test run.
if(SPLINEPACE_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME BenchSmoke COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/smoke.py $<TARGET_FILE:splinepace_bench>)
  set_tests_properties(BenchSmoke PROPERTIES TIMEOUT 600)
endif()
