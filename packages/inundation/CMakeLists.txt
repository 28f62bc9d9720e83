nami_add_package(inundation SOURCES DepthPicture.cpp InundationMaps.cpp DEPENDS Nami::core Nami::io Nami::input)
