nami_add_unit_test(terrain_raster_readers SOURCES RasterReadersTest.cpp DEPENDS Nami::terrain RANKS 1 2 3)
