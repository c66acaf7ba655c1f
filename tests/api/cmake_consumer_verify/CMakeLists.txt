# A downstream project that uses the installed exact verifier, orthowatch::verify (links CGAL).
# tests/test_cmake_consumer.py builds it against a temporary install prefix. The verify component
# is what makes find_package look up CGAL; without it only orthowatch::orthowatch is defined.
cmake_minimum_required(VERSION 3.15)
project(orthowatch_verify_consumer LANGUAGES CXX)

find_package(orthowatch 0.1 REQUIRED COMPONENTS verify)
if(NOT TARGET orthowatch::verify)
  message(FATAL_ERROR "orthowatch was found without orthowatch::verify")
endif()

add_executable(verify_consumer main.cpp)
target_link_libraries(verify_consumer PRIVATE orthowatch::verify)
