nami_add_package(core
  SOURCES Kernel.cpp KernelParameters.cpp CellGrid.cpp ParticleSet.cpp RawMpi.cpp AgreedError.cpp ReproducibleMean.cpp
          ScratchArray.cpp
  DEPENDS Nami::input nami_trilinos)
