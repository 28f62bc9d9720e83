nami_add_unit_test(schemes_memory SOURCES SchemeMemoryTest.cpp DEPENDS Nami::simulation RANKS 1 2)
nami_add_unit_test(schemes_pressure_level SOURCES PressureLevelTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
