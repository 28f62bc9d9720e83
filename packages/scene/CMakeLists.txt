nami_add_package(scene
  SOURCES LatticeBox.cpp ParticleBuilder.cpp SceneParameters.cpp
  DEPENDS Nami::core)
