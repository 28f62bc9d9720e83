nami_add_unit_test(schemes_solver_memory SOURCES PressureSolverMemoryTest.cpp HeapCounter.cpp DEPENDS Nami::simulation
  RANKS 1 2 3)
nami_add_unit_test(schemes_pressure_level SOURCES PressureLevelTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
nami_add_unit_test(schemes_eisph_jacobi SOURCES EisphJacobiTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
nami_add_unit_test(schemes_isph_residual SOURCES IsphResidualTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
nami_add_unit_test(schemes_registry SOURCES SchemeRegistryTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
