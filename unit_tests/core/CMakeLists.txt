nami_add_unit_test(core_kernels SOURCES KernelTest.cpp DEPENDS Nami::core)
