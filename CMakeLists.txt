cmake_minimum_required(VERSION 3.20)
project(Nami VERSION 0.1.0 LANGUAGES C CXX)

# Nami: incompressible SPH (ISPH and fully explicit EISPH) on Trilinos.
# One configure finds every third-party package; each folder under packages/
# is one library (one concern) with its own CMakeLists.txt.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NAMI_WARNINGS_AS_ERRORS "Treat warnings in Nami's own code as errors" OFF)
option(NAMI_BUILD_TESTS "Build unit tests and register them with CTest" ON)
option(BUILD_SHARED_LIBS "Build Nami's libraries as shared libraries" ON)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NamiDependencies)
include(NamiPackage)

if(NAMI_BUILD_TESTS)
  enable_testing()
  include(NamiTesting)
endif()

add_subdirectory(packages)
add_subdirectory(drivers)
if(NAMI_BUILD_TESTS)
  add_subdirectory(unit_tests)
  add_subdirectory(verification)
  # The tree follows .clang-format; drift fails the test run (and so CI).
  add_test(NAME style_clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(style_clang_format PROPERTIES LABELS style)
endif()

include(NamiExport)
