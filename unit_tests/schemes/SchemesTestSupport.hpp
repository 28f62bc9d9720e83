#pragma once
// A tank in motion for the scheme tests: the default 2D tank (dx = 0.02) run
// a few steps of a scheme through the real Simulation, so that its state has
// a free surface, walls at their extrapolated pressure, a nonzero pressure
// and velocity.
#include <memory>
#include <sstream>
#include <string>

#include <Teuchos_DefaultComm.hpp>

#include "schemes/ProjectionScheme.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace nami::testing {

/// The projection step of a run of EISPH or ISPH.
template <int Dim>
ProjectionStep<Dim>& projectionStep(Simulation<Dim>& sim)
{
  return dynamic_cast<ProjectionScheme<Dim>&>(*sim.scheme()).step();
}

/// The default tank after `steps` steps of `scheme`, ready for the next one;
/// its output under `folder`_np<ranks>.
inline std::unique_ptr<Simulation<2>> tankAfterSteps(const std::string& scheme, int steps, const std::string& folder)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", scheme);
  input.sublist("Scene").set("Particle Spacing", 0.02);
  input.sublist("Time").set("Maximum Steps", steps);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory", folder + "_np" + std::to_string(comm->getSize()));
  validateRunInput(input);
  auto sim = std::make_unique<Simulation<2>>(comm, input);
  std::ostringstream log;
  sim->run(log);
  // What the next step would begin with: ghosts (or the list) caught up
  // with the moved particles, and their summation density.
  if (sim->domain().needsRebuild())
    sim->domain().rebuild();
  else
    sim->domain().updateGhosts({fields::position, fields::velocity, fields::pressure});
  projectionStep(*sim).computeDensity();
  return sim;
}

}  // namespace nami::testing
