find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(splinepace_tests
  job_test.cpp
  many_test.cpp
  kernels_test.cpp
  worker_pool_test.cpp
  arc_length_test.cpp
  cubic_spline_test.cpp
  curvature_rule_test.cpp
  easing_test.cpp
  fast_placement_test.cpp
  charconv_test.cpp
  expr_test.cpp
  motion_test.cpp
  implicit_test.cpp
  interpolants_test.cpp
  io_test.cpp
  large_allocator_test.cpp
  measures_test.cpp
  paper_method_test.cpp
  placement_test.cpp
  accuracy_test.cpp
  frames_test.cpp
  frames_job_test.cpp
  rules_test.cpp
  time_optimal_test.cpp
  vec_test.cpp)
target_link_libraries(splinepace_tests PRIVATE splinepace splinepace_job splinepace_io splinepace_expr GTest::gtest GTest::gmock GTest::gtest_main
                                               splinepace_warnings)
target_include_directories(splinepace_tests PRIVATE ${PROJECT_SOURCE_DIR}/job/src)
target_compile_definitions(splinepace_tests PRIVATE SPLINEPACE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(splinepace_tests DISCOVERY_TIMEOUT 60)

if(SPLINEPACE_BUILD_CLI)
  add_executable(splinepace_cli_tests cli_test.cpp hostile_test.cpp first_hour_test.cpp many_cli_test.cpp limits_cli_test.cpp)
  target_link_libraries(splinepace_cli_tests PRIVATE splinepace_io nlohmann_json::nlohmann_json GTest::gtest GTest::gmock
                                                     GTest::gtest_main splinepace_warnings)
  find_program(SPLINEPACE_XMLLINT xmllint)
  find_program(SPLINEPACE_RSVG rsvg-convert)
  target_compile_definitions(splinepace_cli_tests PRIVATE
    SPLINEPACE_CLI="$<TARGET_FILE:splinepace_cli>"
    SPLINEPACE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    SPLINEPACE_XMLLINT="$<$<BOOL:${SPLINEPACE_XMLLINT}>:${SPLINEPACE_XMLLINT}>"
    SPLINEPACE_RSVG="$<$<BOOL:${SPLINEPACE_RSVG}>:${SPLINEPACE_RSVG}>"
    SPLINEPACE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(splinepace_cli_tests splinepace_cli)
  gtest_discover_tests(splinepace_cli_tests DISCOVERY_TIMEOUT 60)

  # The README: sample --help's groups are its sections, in order; its Quick start runs as
  # printed (with the Python module, where it is built).
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(readme_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_check.py)
  add_test(NAME ReadmeFollowsTheHelp COMMAND ${readme_check} help-order ${PROJECT_SOURCE_DIR}/README.md
                                             $<TARGET_FILE:splinepace_cli>)
  if(SPLINEPACE_BUILD_PYTHON)
    add_test(NAME ReadmeQuickStart COMMAND ${readme_check} quick-start ${PROJECT_SOURCE_DIR}/README.md
                                           $<TARGET_FILE:splinepace_cli> ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
  endif()
endif()

# The fuzz targets' bodies, replayed on their corpora and on every input a fuzzing run found.
add_executable(splinepace_fuzz_regressions fuzz/regression_test.cpp fuzz/fuzz_readers.cpp fuzz/fuzz_expressions.cpp
                                           fuzz/fuzz_fit_place.cpp)
target_compile_definitions(splinepace_fuzz_regressions PRIVATE SPLINEPACE_FUZZ_REGRESSION
                           SPLINEPACE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
target_link_libraries(splinepace_fuzz_regressions PRIVATE splinepace splinepace_job splinepace_io splinepace_expr GTest::gtest
                                                          GTest::gtest_main splinepace_warnings)
gtest_discover_tests(splinepace_fuzz_regressions DISCOVERY_TIMEOUT 60)

# An installed splinepace used from another project (find_package and pkg-config).
add_test(NAME InstallAndConsume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DCXX=${CMAKE_CXX_COMPILER}
                 -DSANITIZE=${SPLINEPACE_SANITIZE} -DPYTHON=$<$<BOOL:${SPLINEPACE_BUILD_PYTHON}>:${Python3_EXECUTABLE}>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)

# The portable build (no -march=native) runs anywhere: AVX and AVX-512 code only in the kernels'
# internal functions (src/kernels/), never in a merged inline function.
if(SPLINEPACE_DISPATCH AND NOT SPLINEPACE_NATIVE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME PortableCodeStaysPortable
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/isa_check.py $<TARGET_OBJECTS:splinepace>)
endif()
