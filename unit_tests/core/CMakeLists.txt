nami_add_unit_test(core_kernels SOURCES KernelTest.cpp DEPENDS Nami::core)
nami_add_unit_test(core_periodic_box SOURCES PeriodicBoxTest.cpp DEPENDS Nami::core)
nami_add_unit_test(core_reproducible_mean SOURCES ReproducibleMeanTest.cpp DEPENDS Nami::core RANKS 1 2 3)
nami_add_unit_test(core_cell_grid SOURCES CellGridTest.cpp DEPENDS Nami::core)
