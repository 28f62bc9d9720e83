nami_add_package(inundation SOURCES InundationMaps.cpp DEPENDS Nami::core Nami::io Nami::input)
