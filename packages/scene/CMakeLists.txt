nami_add_package(scene
  SOURCES LatticeBox.cpp ParticleBuilder.cpp
  DEPENDS Nami::core)
