nami_add_package(simulation
  SOURCES InputSchema.cpp BoundaryParameters.cpp RunParameters.cpp ParticleStatistics.cpp TimeStepControl.cpp BlowUpCheck.cpp
          PeriodicScene.cpp ProbeRecorder.cpp ProbePlacement.cpp OutputDirectory.cpp MemoryEstimate.cpp
          RunPreflight.cpp RestartProvenance.cpp RunDiagnostics.cpp RunSummary.cpp StabilityGuard.cpp Simulation.cpp
  DEPENDS Nami::schemes Nami::wcsph Nami::scene Nami::probes Nami::io Nami::inundation Nami::boundaries)
# The scheme packages (Nami::wcsph) register their schemes when they load,
# and nothing calls into them by name: a linker that drops unreferenced
# shared libraries (Debian's gcc passes --as-needed) must keep them.
target_link_options(nami_simulation PUBLIC "LINKER:--no-as-needed")
