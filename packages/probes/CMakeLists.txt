nami_add_package(probes
  SOURCES ProbeContributions.cpp PressureProbes.cpp RunUp.cpp WaterLevelGauges.cpp ProbeSeries.cpp
  DEPENDS Nami::neighbors)
