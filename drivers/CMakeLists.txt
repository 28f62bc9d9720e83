add_executable(nami-bench-neighbors NeighborBenchmark.cpp)
target_link_libraries(nami-bench-neighbors PRIVATE Nami::operators Nami::scene)
nami_set_warnings(nami-bench-neighbors)
install(TARGETS nami-bench-neighbors RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
