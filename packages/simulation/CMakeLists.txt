nami_add_package(simulation
  SOURCES InputSchema.cpp ParticleStatistics.cpp Simulation.cpp
  DEPENDS Nami::operators Nami::scene)
