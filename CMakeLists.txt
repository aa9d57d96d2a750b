cmake_minimum_required(VERSION 3.21)
project(splinepace VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Sample points on cubic splines with spacing that follows a rule")

option(SPLINEPACE_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEPACE_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEPACE_BUILD_CLI "Build the splinepace command" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEPACE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SPLINEPACE_NATIVE "Optimize for this machine's processor (-march=native)" OFF)
set(SPLINEPACE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(SPLINEPACE_FUZZ "Build the libFuzzer targets (needs clang; see scripts/fuzz)" OFF)
option(SPLINEPACE_BUILD_PYTHON "Build the Python module (pybind11, NumPy)" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(cmake/sources.cmake)
if(SPLINEPACE_BUILD_TESTS)
  enable_testing()
endif()
# The libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings live on an interface target so that they apply to our code only.
add_library(splinepace_warnings INTERFACE)
target_compile_options(splinepace_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
# GCC 12 at -O3 reports -Wrestrict inside std::string for plain assignments of short literals
# (GCC bug 105329, fixed in 13): a false positive, silenced there only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(splinepace_warnings INTERFACE -Wno-restrict)
endif()
if(SPLINEPACE_WARNINGS_AS_ERRORS)
  target_compile_options(splinepace_warnings INTERFACE -Werror)
endif()

if(SPLINEPACE_NATIVE)
  add_compile_options(-march=native)
endif()

add_library(splinepace_sanitizers INTERFACE)
if(SPLINEPACE_SANITIZE)
  target_compile_options(splinepace_sanitizers INTERFACE -fsanitize=${SPLINEPACE_SANITIZE} -fno-omit-frame-pointer
                                                         -fno-sanitize-recover=all)
  target_link_options(splinepace_sanitizers INTERFACE -fsanitize=${SPLINEPACE_SANITIZE})
endif()

# A library target of the project: `name` (the file name), exported as splinepace::`export`, with
# its public headers under `include_dir`.
function(splinepace_library name export include_dir)
  add_library(${name} ${ARGN})
  add_library(splinepace::${export} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${include_dir}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

# ---- core library -------------------------------------------------------------------------
# On x86-64 the kernels of the hot loops are compiled for AVX2 and AVX-512 too (target pragmas in
# their files) and the processor's best is chosen at run time (include/splinepace/kernels.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(SPLINEPACE_DISPATCH ON)
  list(APPEND SPLINEPACE_CORE_SOURCES ${SPLINEPACE_X86_KERNEL_SOURCES})
endif()
splinepace_library(splinepace splinepace include ${SPLINEPACE_CORE_SOURCES})
if(SPLINEPACE_DISPATCH)
  target_compile_definitions(splinepace PRIVATE SPLINEPACE_DISPATCH)
endif()
target_compile_features(splinepace PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(splinepace PUBLIC Threads::Threads)
# sqrt without errno lets the quadrature loops vectorize; nothing here reads errno.
target_compile_options(splinepace PRIVATE -fno-math-errno)
target_link_libraries(splinepace PRIVATE $<BUILD_INTERFACE:splinepace_warnings>
                                 PUBLIC $<BUILD_INTERFACE:splinepace_sanitizers>)

# ---- expressions (muParser): the speed and increments expressions of the rules ----------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
splinepace_library(splinepace_expr expr expr/include ${SPLINEPACE_EXPR_SOURCES})
target_link_libraries(splinepace_expr PUBLIC splinepace
                                      PRIVATE PkgConfig::MUPARSER $<BUILD_INTERFACE:splinepace_warnings>)

# ---- the job layer: one sampling run (spec, options, run, sinks) for every front end ----------
find_package(nlohmann_json 3 REQUIRED)
splinepace_library(splinepace_job job job/include ${SPLINEPACE_JOB_SOURCES})
target_compile_options(splinepace_job PRIVATE -fno-math-errno)
target_link_libraries(splinepace_job PUBLIC splinepace splinepace_expr nlohmann_json::nlohmann_json
                                     PRIVATE $<BUILD_INTERFACE:splinepace_warnings>)

# ---- I/O library (CSV, JSON, SVG input; sample files; plots): not part of the core -----------
splinepace_library(splinepace_io io io/include ${SPLINEPACE_IO_SOURCES})
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
target_link_libraries(splinepace_io PUBLIC splinepace splinepace_job nlohmann_json::nlohmann_json
                                    PRIVATE PkgConfig::TINYXML2 $<BUILD_INTERFACE:splinepace_warnings>)

# ---- command line ---------------------------------------------------------------------------
if(SPLINEPACE_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(READ "${PROJECT_SOURCE_DIR}/examples/figure8.csv" SPLINEPACE_FIGURE8_CSV)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/figure8.csv")
  configure_file(tools/cli/figure8_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/figure8_data.cpp" @ONLY)
  add_executable(splinepace_cli tools/cli/main.cpp ${SPLINEPACE_CLI_SOURCES} "${CMAKE_CURRENT_BINARY_DIR}/figure8_data.cpp")
  target_include_directories(splinepace_cli PRIVATE tools/cli)
  set_target_properties(splinepace_cli PROPERTIES OUTPUT_NAME splinepace)
  target_link_libraries(splinepace_cli PRIVATE splinepace_io splinepace_job CLI11::CLI11 splinepace_warnings)
endif()

# ---- install: libraries, headers, the command, a CMake package and a pkg-config file ---------
include(CMakePackageConfigHelpers)
install(TARGETS splinepace splinepace_expr splinepace_job splinepace_io EXPORT splinepaceTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/splinepace io/include/splinepace expr/include/splinepace job/include/splinepace
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(SPLINEPACE_BUILD_CLI)
  install(TARGETS splinepace_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
set(SPLINEPACE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/splinepace)
install(EXPORT splinepaceTargets NAMESPACE splinepace:: DESTINATION ${SPLINEPACE_CMAKE_DIR})
configure_package_config_file(cmake/splinepaceConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/splinepaceConfig.cmake"
                              INSTALL_DESTINATION ${SPLINEPACE_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/splinepaceConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/splinepaceConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/splinepaceConfigVersion.cmake"
        DESTINATION ${SPLINEPACE_CMAKE_DIR})
# Relocatable: the prefix is found from the .pc file's own place, so `cmake --install --prefix`
# anywhere works.
file(RELATIVE_PATH SPLINEPACE_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" SPLINEPACE_PC_TO_PREFIX "${SPLINEPACE_PC_TO_PREFIX}")
configure_file(cmake/splinepace.pc.in "${CMAKE_CURRENT_BINARY_DIR}/splinepace.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/splinepace.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(SPLINEPACE_BUILD_PYTHON)
  # Debian's interpreter, which has NumPy; another python3 may come first on PATH.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
  set(PYBIND11_FINDPYTHON ON)
  add_subdirectory(python)
endif()

if(SPLINEPACE_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(SPLINEPACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SPLINEPACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
