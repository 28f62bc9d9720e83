nami_add_unit_test(terrain_raster_readers SOURCES RasterReadersTest.cpp DEPENDS Nami::terrain RANKS 1 2 3)
if(NAMI_WITH_GDAL)
  # The test writes a GeoTIFF with GDAL's API for the reader to read back.
  target_link_libraries(terrain_raster_readers PRIVATE GDAL::GDAL)
  target_compile_definitions(terrain_raster_readers PRIVATE NAMI_TEST_WRITES_GEOTIFF)
endif()
