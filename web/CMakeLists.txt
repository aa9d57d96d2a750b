# The web page's WebAssembly module: the library and the command, built with Emscripten
# (emcmake; scripts/web). A separate project because the native build finds Debian's x86-64
# libraries, which a wasm build cannot link: muParser and TinyXML2 are compiled here from
# Debian's source packages (SPLINEPACE_WEB_DEPS, fetched by scripts/web), nlohmann-json and
# CLI11 are Debian's header-only packages (SPLINEPACE_WEB_HEADERS: a folder with links to
# their include directories only, so that no other host header is seen).
cmake_minimum_required(VERSION 3.21)
project(splinepace_web LANGUAGES CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "configure web/ with emcmake (see scripts/web)")
endif()
set(SPLINEPACE_WEB_DEPS "" CACHE PATH "unpacked Debian sources of muparser and tinyxml2")
set(SPLINEPACE_WEB_HEADERS "" CACHE PATH "a folder with nlohmann/ and CLI/")
get_filename_component(root "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
include("${root}/cmake/sources.cmake")
file(GLOB muparser_dir LIST_DIRECTORIES true "${SPLINEPACE_WEB_DEPS}/muparser-*")
file(GLOB tinyxml2_dir LIST_DIRECTORIES true "${SPLINEPACE_WEB_DEPS}/tinyxml2-*")
if(NOT muparser_dir OR NOT tinyxml2_dir)
  message(FATAL_ERROR "muparser and tinyxml2 sources not found in SPLINEPACE_WEB_DEPS='${SPLINEPACE_WEB_DEPS}'")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The library reports bad input by exceptions: wasm needs them switched on.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

add_library(web_deps STATIC
  ${muparser_dir}/src/muParser.cpp ${muparser_dir}/src/muParserBase.cpp ${muparser_dir}/src/muParserBytecode.cpp
  ${muparser_dir}/src/muParserCallback.cpp ${muparser_dir}/src/muParserError.cpp
  ${muparser_dir}/src/muParserTokenReader.cpp ${tinyxml2_dir}/tinyxml2.cpp)
target_include_directories(web_deps SYSTEM PUBLIC ${muparser_dir}/include ${tinyxml2_dir})
target_compile_definitions(web_deps PUBLIC MUPARSER_STATIC)

list(TRANSFORM SPLINEPACE_CORE_SOURCES PREPEND "${root}/")
list(TRANSFORM SPLINEPACE_IO_SOURCES PREPEND "${root}/")
list(TRANSFORM SPLINEPACE_EXPR_SOURCES PREPEND "${root}/")
list(TRANSFORM SPLINEPACE_JOB_SOURCES PREPEND "${root}/")
list(TRANSFORM SPLINEPACE_CLI_SOURCES PREPEND "${root}/")
file(READ "${root}/examples/figure8.csv" SPLINEPACE_FIGURE8_CSV)
configure_file("${root}/tools/cli/figure8_data.cpp.in" "${CMAKE_CURRENT_BINARY_DIR}/figure8_data.cpp" @ONLY)

add_executable(splinepace_web src/web_module.cpp ${SPLINEPACE_CORE_SOURCES} ${SPLINEPACE_IO_SOURCES}
               ${SPLINEPACE_EXPR_SOURCES} ${SPLINEPACE_JOB_SOURCES} ${SPLINEPACE_CLI_SOURCES} "${CMAKE_CURRENT_BINARY_DIR}/figure8_data.cpp")
target_include_directories(splinepace_web PRIVATE "${root}/include" "${root}/io/include" "${root}/expr/include"
                                                  "${root}/job/include"
                                                  "${root}/tools/cli")
target_include_directories(splinepace_web SYSTEM PRIVATE "${SPLINEPACE_WEB_HEADERS}")
target_compile_options(splinepace_web PRIVATE -Wall -Wextra -fno-math-errno)
target_link_libraries(splinepace_web PRIVATE web_deps)
# One ES module with the wasm inside (base64), the core of the npm package (web/package): it
# loads in node, in browsers and in bundlers without a separate .wasm to locate. Built for the
# "web" environment only: Emscripten 3.1.6's node support reads __dirname, which an ES module in
# node does not have, and with the wasm inside nothing needs node's file system (node has atob
# and WebAssembly). The page bundles the package into one classic script (scripts/web).
target_link_options(splinepace_web PRIVATE --bind -sSINGLE_FILE=1 -sMODULARIZE=1 -sEXPORT_ES6=1
                    -sEXPORT_NAME=createSplinepaceCore -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web
                    -sEXPORTED_RUNTIME_METHODS=FS -sINCOMING_MODULE_JS_API=print,printErr)
set_target_properties(splinepace_web PROPERTIES OUTPUT_NAME splinepace-core SUFFIX ".js")
