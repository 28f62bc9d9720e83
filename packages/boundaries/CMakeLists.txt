nami_add_package(boundaries
  SOURCES WallMotion.cpp MovingWall.cpp
  DEPENDS Nami::core)
