# A research extension outside the Nami tree: it finds an installed Nami and
# builds a scheme of its own against Nami's exported targets.
cmake_minimum_required(VERSION 3.20)
project(NamiConsumer CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Nami REQUIRED)
message(STATUS "Nami ${Nami_VERSION} at ${Nami_DIR}")

add_executable(my_scheme MyScheme.cpp)
target_link_libraries(my_scheme PRIVATE Nami::operators Nami::scene)
