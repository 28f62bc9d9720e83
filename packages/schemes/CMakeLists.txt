nami_add_package(schemes
  SOURCES BoundaryPressure.cpp EisphSolver.cpp EisphScheme.cpp IsphSolver.cpp IsphScheme.cpp PressureLevel.cpp
          PressureMatrix.cpp ProjectionScheme.cpp ProjectionStep.cpp SchemeParameters.cpp SchemeRegistry.cpp
  DEPENDS Nami::operators ${CMAKE_DL_LIBS})
