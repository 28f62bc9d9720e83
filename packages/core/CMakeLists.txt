nami_add_package(core
  SOURCES Kernel.cpp CellGrid.cpp ParticleSet.cpp RawMpi.cpp
  DEPENDS nami_trilinos)
