cmake_minimum_required(VERSION 3.15...3.30)
project(orthowatch VERSION 0.1.0 LANGUAGES CXX)

# Tests and benchmarks only when orthowatch is the top-level project and not being built as a
# Python wheel by scikit-build-core.
set(_ow_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR AND NOT SKBUILD)
  set(_ow_top_level ON)
endif()
option(ORTHOWATCH_BUILD_TESTS "Build the C++ unit tests" ${_ow_top_level})
# The exact verifier needs CGAL (Debian: libcgal-dev). With the default ON a missing CGAL is a
# configure error; OFF builds everything else and orthowatch.verify raises a clear error.
option(ORTHOWATCH_WITH_CGAL "Build the CGAL-based exact verifier (GPL-3.0-or-later)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# --- the version: project(VERSION) above is its one source -----------------------------------
# orthowatch/version.hpp is generated from it; the Python package and the CLI read it from the
# compiled core, and pyproject.toml reads it from this file.
set(_ow_generated_include ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(cmake/version.hpp.in ${_ow_generated_include}/orthowatch/version.hpp @ONLY)

# --- the header-only core (MIT, no dependencies): cpp/include --------------------------------
add_library(orthowatch INTERFACE)
add_library(orthowatch::orthowatch ALIAS orthowatch)
target_include_directories(orthowatch INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${_ow_generated_include}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(orthowatch INTERFACE cxx_std_17)

# --- the exact verifier (links CGAL, GPL-3.0-or-later): its own include root, cpp/verify/include
if(ORTHOWATCH_WITH_CGAL)
  find_package(CGAL REQUIRED)
  add_library(orthowatch_verify INTERFACE)
  add_library(orthowatch::verify ALIAS orthowatch_verify)
  set_target_properties(orthowatch_verify PROPERTIES EXPORT_NAME verify)
  target_include_directories(orthowatch_verify INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/verify/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(orthowatch_verify INTERFACE orthowatch::orthowatch CGAL::CGAL)
endif()

# --- the Python extensions ---------------------------------------------------------------------
if(SKBUILD)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE bindings/module.cpp)
  target_link_libraries(_core PRIVATE orthowatch::orthowatch)
  pybind11_add_module(_verify MODULE bindings/verify_module.cpp)
  if(ORTHOWATCH_WITH_CGAL)
    target_link_libraries(_verify PRIVATE orthowatch::verify)
  else()
    target_link_libraries(_verify PRIVATE orthowatch::orthowatch)
    target_compile_definitions(_verify PRIVATE ORTHOWATCH_NO_CGAL)
  endif()
  install(TARGETS _core _verify DESTINATION orthowatch)
endif()

# --- install + export so that find_package(orthowatch) works --------------------------------
if(NOT SKBUILD)
  install(TARGETS orthowatch EXPORT orthowatchTargets)
  # The MIT headers only; verify.hpp (GPL) comes with orthowatch::verify below.
  install(DIRECTORY cpp/include/orthowatch ${_ow_generated_include}/orthowatch
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT orthowatchTargets NAMESPACE orthowatch::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orthowatch)
  if(ORTHOWATCH_WITH_CGAL)
    install(TARGETS orthowatch_verify EXPORT orthowatchVerifyTargets)
    install(FILES cpp/verify/include/orthowatch/verify.hpp
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orthowatch)
    install(EXPORT orthowatchVerifyTargets NAMESPACE orthowatch::
            DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orthowatch)
    install(FILES LICENSES/GPL-3.0-or-later.txt DESTINATION ${CMAKE_INSTALL_DOCDIR}/LICENSES)
  endif()
  # The licence texts, in GNUInstallDirs' documentation folder (CMAKE_INSTALL_DOCDIR, by default
  # share/doc/orthowatch): LICENSE says which part is under which; the GPL text comes only
  # with verify.hpp above.
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(FILES LICENSES/MIT.txt DESTINATION ${CMAKE_INSTALL_DOCDIR}/LICENSES)
  configure_package_config_file(cmake/orthowatchConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/orthowatchConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orthowatch)
  # Header-only: any architecture can use the package, so the version file is arch-independent.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/orthowatchConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orthowatchConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/orthowatchConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orthowatch)
endif()

if(ORTHOWATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(cpp/tests)
endif()
