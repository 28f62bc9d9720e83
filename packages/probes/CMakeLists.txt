nami_add_package(probes
  SOURCES ProbeContributions.cpp PressureProbes.cpp WaterLevelGauges.cpp ProbeSeries.cpp
  DEPENDS Nami::core)
