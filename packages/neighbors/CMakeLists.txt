nami_add_package(neighbors
  SOURCES DomainParameters.cpp RedistributionPlanner.cpp NeighborList.cpp ParticleDomain.cpp
  DEPENDS Nami::partition)
