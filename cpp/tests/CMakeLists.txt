find_package(doctest REQUIRED)

# One test executable per feature, in the style of Clipper2's tests.
foreach(feature polygon slabs route paper decomposition path orientation covers heuristic optimal
        solver_table holes interrupt region clearance)
  add_executable(test_${feature} test_main.cpp test_${feature}.cpp)
  target_link_libraries(test_${feature} PRIVATE orthowatch::orthowatch doctest::doctest)
  target_compile_options(test_${feature} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Werror>)
  add_test(NAME ${feature} COMMAND test_${feature})
endforeach()

if(TARGET orthowatch::verify)
  add_executable(test_verify test_main.cpp test_verify.cpp)
  target_link_libraries(test_verify PRIVATE orthowatch::verify doctest::doctest)
  add_test(NAME verify COMMAND test_verify)
endif()
