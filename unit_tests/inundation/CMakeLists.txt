nami_add_unit_test(inundation_maps SOURCES InundationMapsTest.cpp DEPENDS Nami::inundation RANKS 1 2 3)
if(NAMI_WITH_GDAL)
  # The test reads the GeoTIFF maps back with GDAL.
  target_link_libraries(inundation_maps PRIVATE GDAL::GDAL)
  target_compile_definitions(inundation_maps PRIVATE NAMI_TEST_READS_GEOTIFF)
endif()
