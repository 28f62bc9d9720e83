nami_add_package(simulation
  SOURCES InputSchema.cpp BoundaryParameters.cpp RunParameters.cpp ParticleStatistics.cpp TimeStepControl.cpp BlowUpCheck.cpp
          PeriodicScene.cpp ProbeRecorder.cpp ProbePlacement.cpp OutputDirectory.cpp MemoryEstimate.cpp
          RunPreflight.cpp RestartProvenance.cpp RunDiagnostics.cpp RunSummary.cpp StabilityGuard.cpp Simulation.cpp
  DEPENDS Nami::schemes Nami::scene Nami::probes Nami::io)
