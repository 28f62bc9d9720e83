nami_add_package(partition
  SOURCES CellPartitioner.cpp PartitionParameters.cpp BisectionPartitioner.cpp MetisPartitioner.cpp RcbPartitioner.cpp
  DEPENDS Nami::core nami_metis)
