# A project that uses an installed splinepace, as a user's would (tests/consumer/run.cmake
# installs the build into a temporary prefix and builds this against it).
cmake_minimum_required(VERSION 3.21)
project(splinepace_consumer LANGUAGES CXX)
find_package(splinepace 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE splinepace::splinepace)
