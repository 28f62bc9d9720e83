nami_add_package(scene
  SOURCES Drop.cpp ExtraParticles.cpp InitialFlow.cpp LatticeBox.cpp LatticePerturbation.cpp ParticleBuilder.cpp
    SceneLayout.cpp SceneParameters.cpp SolitaryWave.cpp TankWalls.cpp TerrainBed.cpp TerrainBuildings.cpp TerrainLattice.cpp TerrainStructures.cpp
    TerrainParameters.cpp
  DEPENDS Nami::core Nami::terrain Nami::structures)
