nami_add_unit_test(probes_pressure SOURCES PressureProbesTest.cpp DEPENDS Nami::probes Nami::scene RANKS 1 2 3)
nami_add_unit_test(probes_gauges SOURCES WaterLevelGaugesTest.cpp DEPENDS Nami::probes Nami::scene RANKS 1 2 3)
nami_add_unit_test(probes_bitwise SOURCES ProbesBitwiseTest.cpp DEPENDS Nami::probes Nami::scene RANKS 1 2 3)
nami_add_unit_test(probes_series SOURCES ProbeSeriesTest.cpp DEPENDS Nami::probes Nami::scene RANKS 1 2 3)
