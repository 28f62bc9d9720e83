nami_add_unit_test(partition_cells SOURCES PartitionTest.cpp DEPENDS Nami::partition RANKS 1 2 3 8)
