nami_add_package(scene
  SOURCES LatticeBox.cpp ParticleBuilder.cpp SceneParameters.cpp TankWalls.cpp
  DEPENDS Nami::core)
