nami_add_package(schemes
  SOURCES BoundaryPressure.cpp EisphSolver.cpp IsphSolver.cpp PressureLevel.cpp PressureMatrix.cpp ProjectionStep.cpp SchemeParameters.cpp
  DEPENDS Nami::operators)
