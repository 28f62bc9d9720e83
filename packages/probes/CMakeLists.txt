nami_add_package(probes
  SOURCES ProbeContributions.cpp PressureProbes.cpp RunUp.cpp TsunamiGauges.cpp WaterLevelGauges.cpp ProbeSeries.cpp
  DEPENDS Nami::neighbors)
