nami_add_package(operators
  SOURCES SummationDensity.cpp
  DEPENDS Nami::neighbors)
