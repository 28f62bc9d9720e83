nami_add_package(schemes
  SOURCES EisphSolver.cpp IsphSolver.cpp ProjectionStep.cpp SchemeParameters.cpp
  DEPENDS Nami::operators)
