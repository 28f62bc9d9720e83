nami_add_unit_test(wcsph_scheme SOURCES WcsphTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
