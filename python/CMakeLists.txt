# The Python module splinepace (pybind11 + NumPy), built against Debian's interpreter
# (/usr/bin/python3 unless Python3_EXECUTABLE says otherwise): the package goes to
# <build>/python/splinepace, importable with PYTHONPATH=<build>/python.
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(splinepace_python MODULE src/module.cpp)
set_target_properties(splinepace_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/splinepace")
target_link_libraries(splinepace_python PRIVATE splinepace splinepace_job splinepace_io)
foreach(f __init__.py __init__.pyi py.typed dask.py)
  configure_file(splinepace/${f} "${CMAKE_CURRENT_BINARY_DIR}/splinepace/${f}" COPYONLY)
endforeach()

set(SPLINEPACE_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS splinepace_python LIBRARY DESTINATION "${SPLINEPACE_PYTHON_INSTALL_DIR}/splinepace")
install(FILES splinepace/__init__.py splinepace/__init__.pyi splinepace/py.typed splinepace/dask.py
        DESTINATION "${SPLINEPACE_PYTHON_INSTALL_DIR}/splinepace")

if(SPLINEPACE_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(cli "")
  if(SPLINEPACE_BUILD_CLI)
    set(cli ";SPLINEPACE_CLI=$<TARGET_FILE:splinepace_cli>")
  endif()
  # The README's pip install in a temporary venv (builds the module once more: a few minutes).
  add_test(NAME PipInstall COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${PROJECT_SOURCE_DIR}
                                   ${CMAKE_CURRENT_BINARY_DIR}/pip-install)
  set_tests_properties(PipInstall PROPERTIES TIMEOUT 1200)
  # splinepace.dask on a LocalCluster of two worker processes (Debian's python3-distributed).
  add_test(NAME Dask COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests_dask)
  set_tests_properties(Dask PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 900)
  set_tests_properties(python PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SPLINEPACE_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples${cli}")
endif()
