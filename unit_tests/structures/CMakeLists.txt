nami_add_unit_test(structures_footprints SOURCES BuildingFootprintsTest.cpp DEPENDS Nami::structures RANKS 1 2 3)
if(NAMI_WITH_GDAL)
  target_compile_definitions(structures_footprints PRIVATE NAMI_TEST_READS_THROUGH_OGR)
endif()
