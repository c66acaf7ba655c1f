# A downstream project that uses an installed orthowatch through its CMake package.
# tests/test_cmake_consumer.py installs orthowatch into a temporary prefix and builds this with
# -DCMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.15)
project(orthowatch_consumer LANGUAGES CXX)

find_package(orthowatch 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE orthowatch::orthowatch)
