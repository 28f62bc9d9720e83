# nami: the driver that runs one XML input deck.
add_executable(nami nami.cpp JobFailure.cpp)
target_link_libraries(nami PRIVATE Nami::simulation)
nami_set_warnings(nami)

# Benchmarks: print numbers, assert nothing (see doc/performance.md).
add_executable(nami-bench-neighbors NeighborBenchmark.cpp)
target_link_libraries(nami-bench-neighbors PRIVATE Nami::operators Nami::scene)
nami_set_warnings(nami-bench-neighbors)
add_executable(nami-bench-probes ProbeBenchmark.cpp)
target_link_libraries(nami-bench-probes PRIVATE Nami::probes Nami::scene)
nami_set_warnings(nami-bench-probes)
add_executable(nami-bench-xdmf-index XdmfIndexBenchmark.cpp)
target_link_libraries(nami-bench-xdmf-index PRIVATE Nami::io)
nami_set_warnings(nami-bench-xdmf-index)

install(TARGETS nami nami-bench-neighbors nami-bench-probes nami-bench-xdmf-index RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
