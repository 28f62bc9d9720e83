nami_add_package(probes
  SOURCES BuildingForces.cpp ProbeContributions.cpp PressureProbes.cpp RunUp.cpp TsunamiGauges.cpp WaterLevelGauges.cpp
          ProbeSeries.cpp
  DEPENDS Nami::neighbors Nami::operators)
