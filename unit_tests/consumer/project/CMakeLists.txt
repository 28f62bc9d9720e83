# A research extension outside the Nami tree: it finds an installed Nami and
# builds a scheme of its own, a shared library that the installed `nami`
# driver loads from a deck (Run/Scheme Libraries).
cmake_minimum_required(VERSION 3.20)
project(NamiConsumer CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Nami REQUIRED)
message(STATUS "Nami ${Nami_VERSION} at ${Nami_DIR}")

add_library(nami_relaxed_jacobi MODULE RelaxedJacobiScheme.cpp)
target_link_libraries(nami_relaxed_jacobi PRIVATE Nami::schemes)
