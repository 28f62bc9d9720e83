nami_add_unit_test(simulation_run_records SOURCES RunRecordsTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
nami_add_unit_test(simulation_stability_guard SOURCES StabilityGuardTest.cpp DEPENDS Nami::simulation RANKS 1)
nami_add_unit_test(simulation_time_step_control SOURCES TimeStepControlTest.cpp DEPENDS Nami::simulation RANKS 1)
nami_add_unit_test(simulation_blow_up_check SOURCES BlowUpCheckTest.cpp DEPENDS Nami::simulation RANKS 1 2 3)
