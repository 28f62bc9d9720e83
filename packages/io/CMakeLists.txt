nami_add_package(io
  SOURCES SnapshotWriter.cpp XdmfIndex.cpp Checkpoint.cpp MapRasterWriter.cpp GeoTiffMap.cpp PngImage.cpp detail/Hdf5.cpp
  DEPENDS Nami::core nami_hdf5)
# Nami::io's exported link interface names nami_hdf5, so it goes into the same
# export set as nami_trilinos and nami_metis.
install(TARGETS nami_hdf5 EXPORT NamiTargets)
# zlib compresses the PNG pictures (io/PngImage.hpp); private.
target_link_libraries(nami_io PRIVATE ZLIB::ZLIB)
if(NAMI_WITH_GDAL)
  # GeoTIFF maps; private, and looked for after HDF5 (cmake/NamiDependencies.cmake).
  target_link_libraries(nami_io PRIVATE GDAL::GDAL)
  target_compile_definitions(nami_io PRIVATE NAMI_WITH_GDAL)
endif()
