nami_add_package(io
  SOURCES SnapshotWriter.cpp XdmfIndex.cpp Checkpoint.cpp detail/Hdf5.cpp
  DEPENDS Nami::core nami_hdf5)
# Nami::io's exported link interface names nami_hdf5, so it goes into the same
# export set as nami_trilinos and nami_metis.
install(TARGETS nami_hdf5 EXPORT NamiTargets)
