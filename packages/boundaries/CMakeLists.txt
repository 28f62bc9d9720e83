nami_add_package(boundaries
  SOURCES CubicSpline.cpp TableFile.cpp WallMotion.cpp MovingWall.cpp InflowSeries.cpp OpenBoundary.cpp
  DEPENDS Nami::core Nami::neighbors)
