# Third-party packages, found once for the whole tree. Trilinos' exported
# targets reference MPI and the Scotch libraries, so MPI comes first.
find_package(MPI REQUIRED COMPONENTS C CXX)

find_package(Trilinos REQUIRED COMPONENTS Teuchos Tpetra Belos Ifpack2 MueLu Zoltan2)
message(STATUS "Trilinos ${Trilinos_VERSION} at ${Trilinos_DIR}")
# Trilinos 13.2 exports plain library names plus include dirs; wrap them in
# one interface target so that packages link `Nami::trilinos` and nothing else.
add_library(nami_trilinos INTERFACE)
target_include_directories(nami_trilinos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(nami_trilinos INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)

find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(nami_metis INTERFACE)
target_include_directories(nami_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(nami_metis INTERFACE ${METIS_LIBRARY})

set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Nami needs a parallel (MPI) HDF5; on Debian install libhdf5-openmpi-dev")
endif()
# Plain paths rather than HDF5::HDF5, which an installed NamiConfig.cmake would
# have to find again; HDF5's MPI comes with nami_trilinos (MPI::MPI_CXX).
add_library(nami_hdf5 INTERFACE)
target_include_directories(nami_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(nami_hdf5 INTERFACE ${HDF5_C_LIBRARIES})

find_package(Boost 1.74 REQUIRED)

# GDAL reads terrain rasters of any format (packages/terrain); the native
# ESRI ASCII and XYZ readers need nothing. Looked for after HDF5, and linked
# privately by nami_terrain alone: its include directory (/usr/include/gdal)
# holds no HDF5 header, so the parallel HDF5 above keeps its place.
find_package(GDAL CONFIG QUIET)
option(NAMI_WITH_GDAL "Read terrain rasters (GeoTIFF, ...) and building footprints (Shapefile, ...) through GDAL" ${GDAL_FOUND})
if(NAMI_WITH_GDAL AND NOT GDAL_FOUND)
  message(FATAL_ERROR "NAMI_WITH_GDAL is ON but GDAL was not found; on Debian install libgdal-dev")
endif()
message(STATUS "GDAL terrain rasters and building footprints: ${NAMI_WITH_GDAL}")

# zlib compresses the PNG pictures of the inundation maps (packages/io).
find_package(ZLIB REQUIRED)

# nlohmann/json parses GeoJSON building footprints (packages/structures), header-only.
find_package(nlohmann_json 3 REQUIRED)
