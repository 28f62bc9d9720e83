nami_add_unit_test(neighbors_list SOURCES NeighborListTest.cpp DEPENDS Nami::neighbors Nami::scene RANKS 1 2 3)
nami_add_unit_test(neighbors_migration SOURCES MigrationTest.cpp DEPENDS Nami::neighbors Nami::scene RANKS 1 2 3 8)
nami_add_unit_test(neighbors_density_bitwise SOURCES DensityReproducibilityTest.cpp
  DEPENDS Nami::operators Nami::scene RANKS 1 2 3)
nami_add_unit_test(neighbors_work_balance SOURCES WorkBalanceTest.cpp DEPENDS Nami::neighbors Nami::scene RANKS 1 2 3 8)
nami_add_unit_test(neighbors_outflow SOURCES OutflowPlaneTest.cpp DEPENDS Nami::neighbors Nami::scene RANKS 1 2 3)
