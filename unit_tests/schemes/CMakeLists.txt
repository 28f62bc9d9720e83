nami_add_unit_test(schemes_memory SOURCES SchemeMemoryTest.cpp DEPENDS Nami::simulation RANKS 1 2)
