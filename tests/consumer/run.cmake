# Installs the splinepace build BUILD_DIR into a fresh prefix under WORK_DIR, then builds and
# runs the consumer project against it twice: with find_package (CMake) and with pkg-config.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
# A sanitizer build's libraries need the sanitizer runtime in the program that links them.
set(extra "")
if(SANITIZE)
  set(extra "-fsanitize=${SANITIZE}")
endif()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${extra}" "-DCMAKE_EXE_LINKER_FLAGS=${extra}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
# pkg-config: the same program, compiled by hand.
find_program(PKG_CONFIG pkg-config REQUIRED)
file(GLOB pc_dirs "${prefix}/lib*/pkgconfig" "${prefix}/lib/*/pkgconfig")
list(JOIN pc_dirs ":" pc_path)
set(ENV{PKG_CONFIG_PATH} "${pc_path}")
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs --static splinepace OUTPUT_VARIABLE flags RESULT_VARIABLE rc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config cannot find splinepace in ${pc_path}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${CXX} ${extra} "${SOURCE_DIR}/main.cpp" -o "${WORK_DIR}/consumer_pc" ${flags})
run("${WORK_DIR}/consumer_pc")

# The Python module, from the same prefix, in Debian's interpreter.
if(PYTHON)
  file(GLOB_RECURSE init "${prefix}/__init__.py")
  list(GET init 0 init)
  get_filename_component(pkg "${init}" DIRECTORY)
  get_filename_component(site "${pkg}" DIRECTORY)
  set(ENV{PYTHONPATH} "${site}")
  run(${PYTHON} -c "import splinepace as sp; print('python', sp.__version__, sp.fit([[0, 0], [1, 2], [3, 1]]).length)")
endif()
