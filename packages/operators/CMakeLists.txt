nami_add_package(operators
  SOURCES SummationDensity.cpp PressurePoisson.cpp Viscosity.cpp EddyViscosity.cpp PressureGradient.cpp
          ParticleShifting.cpp SpongeLayer.cpp WallContact.cpp FreeSurface.cpp KernelCorrection.cpp
          PairGeometry.cpp
  DEPENDS Nami::neighbors)
