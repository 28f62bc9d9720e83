nami_add_package(neighbors
  SOURCES RedistributionPlanner.cpp NeighborList.cpp ParticleDomain.cpp
  DEPENDS Nami::partition)
