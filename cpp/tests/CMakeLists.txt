find_package(doctest REQUIRED)

# doctest's main() compiled once for every test executable.
add_library(test_main OBJECT test_main.cpp)
target_link_libraries(test_main PRIVATE doctest::doctest)

# One test executable per feature, in the style of Clipper2's tests.
foreach(feature polygon slabs route paper decomposition path orientation covers heuristic optimal
        solver_table holes interrupt region clearance)
  add_executable(test_${feature} test_${feature}.cpp $<TARGET_OBJECTS:test_main>)
  target_link_libraries(test_${feature} PRIVATE orthowatch::orthowatch doctest::doctest)
  target_compile_options(test_${feature} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Werror>)
  add_test(NAME ${feature} COMMAND test_${feature})
endforeach()

if(TARGET orthowatch::verify)
  add_executable(test_verify test_verify.cpp $<TARGET_OBJECTS:test_main>)
  target_link_libraries(test_verify PRIVATE orthowatch::verify doctest::doctest)
  add_test(NAME verify COMMAND test_verify)

  # The fuzz target (tests/fuzz) replayed by a plain main() on its corpus, every input the
  # fuzzer kept and every crash it found, and on deterministic mutations of each, in every
  # build and with any compiler (libFuzzer's search: scripts/fuzz.sh).
  set(ORTHOWATCH_FUZZ_MUTATIONS 16 CACHE STRING "Mutations of each corpus input in fuzz_corpus")
  set(_ow_fuzz ${PROJECT_SOURCE_DIR}/tests/fuzz)
  add_executable(fuzz_replay ${_ow_fuzz}/fuzz_entry_points.cpp ${_ow_fuzz}/replay_main.cpp)
  target_link_libraries(fuzz_replay PRIVATE orthowatch::verify)
  target_compile_options(fuzz_replay PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Werror>)
  add_test(NAME fuzz_corpus COMMAND fuzz_replay ${_ow_fuzz}/corpus
           --mutations ${ORTHOWATCH_FUZZ_MUTATIONS})
endif()

# libFuzzer's build of the fuzz target (scripts/fuzz.sh: clang, with the sanitizers in
# CMAKE_CXX_FLAGS). Optimised whatever the build type, for the fuzzer's rate of executions.
option(ORTHOWATCH_FUZZ "Build the libFuzzer target fuzz_entry_points (clang only)" OFF)
if(ORTHOWATCH_FUZZ AND TARGET orthowatch::verify)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ORTHOWATCH_FUZZ needs clang (libFuzzer): CXX=clang++")
  endif()
  add_executable(fuzz_entry_points ${_ow_fuzz}/fuzz_entry_points.cpp)
  target_link_libraries(fuzz_entry_points PRIVATE orthowatch::verify)
  target_compile_options(fuzz_entry_points PRIVATE -O1 -fsanitize=fuzzer)
  target_link_options(fuzz_entry_points PRIVATE -fsanitize=fuzzer)
endif()
