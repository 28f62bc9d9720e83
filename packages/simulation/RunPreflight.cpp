#include "simulation/RunPreflight.hpp"

#include <ostream>
#include <string>

#include <Teuchos_Comm.hpp>

#include "core/KernelParameters.hpp"
#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"
#include "inundation/InundationMaps.hpp"
#include "neighbors/DomainParameters.hpp"
#include "scene/InitialFlow.hpp"
#include "scene/SceneParameters.hpp"
#include "schemes/SchemeParameters.hpp"
#include "simulation/BoundaryParameters.hpp"
#include "simulation/OutputDirectory.hpp"
#include "simulation/PeriodicScene.hpp"
#include "simulation/ProbePlacement.hpp"

namespace nami {

namespace {
template <int Dim>
void requireOrderedCorners(const DomainSettings<Dim>& s)
{
  for (int a = 0; a < Dim; ++a)
    if (!(s.upper[a] > s.lower[a]))
      throw InputError("Nami/Domain: 'Upper Corner' must exceed 'Lower Corner' on every axis; axis " +
                       std::to_string(a) + " has " + std::to_string(s.lower[a]) + " and " + std::to_string(s.upper[a]));
}

// Particles outside the Domain are removed at the first rebuild: a terrain
// (its walls and dummies included) must lie inside it.
template <int Dim>
void requireTerrainInsideDomain(const TerrainLattice<Dim>& terrain, const DomainSettings<Dim>& s)
{
  for (int a = 0; a < Dim; ++a)
    if (terrain.lower()[a] < s.lower[a] || terrain.upper()[a] > s.upper[a])
      throw InputError("Nami/Domain: 'Lower Corner' and 'Upper Corner' on axis " + std::to_string(a) + " (" +
                       numberText(s.lower[a]) + " to " + numberText(s.upper[a]) +
                       ") do not hold the terrain scene, whose particles fill " + numberText(terrain.lower()[a]) +
                       " to " + numberText(terrain.upper()[a]) +
                       " (footprint, the walls around it and the dummies under the bed); accepted: a Domain holding "
                       "it");
}
}  // namespace

template <int Dim>
Preflight<Dim> preflight(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input, const Kernel<Dim>& kernel)
{
  Preflight<Dim> p;
  p.domain = domainSettingsFromParameters<Dim>(input, kernel.support());
  requireOrderedCorners(p.domain);
  p.domain.outflow = outflowFromParameters<Dim>(input, p.domain);
  p.sponge = spongeFromParameters(input);
  p.movingWall = movingWallFromParameters<Dim>(input);
  const auto& sceneList = input.sublist("Scene");
  p.openBoundaries = openBoundariesFromParameters<Dim>(input, p.domain, particleSpacing(sceneList), kernel.support(),
                                                       referenceDensity(sceneList));
  const auto periodicAxes = input.sublist("Domain").get<std::string>("Periodic Axes");
  requirePeriodicAxesFit(p.domain, periodicAxes);
  requireSceneFitsPeriodicAxes(p.domain, sceneList, periodicAxes);
  requireInitialFlowFits(sceneList);
  // A fluid filling a periodic box has no free surface: no particle may be
  // taken for one by the density threshold, and the pressure level is its mean.
  p.closedBox = sceneFillsPeriodicBox(p.domain, sceneList);
  const auto& schemeList = input.sublist("Scheme");
  const bool stepping = schemeName(schemeList) != "None";
  if (p.closedBox && stepping && schemeList.get<bool>("Clamp Negative Pressure"))
    throw InputError(
        "parameter 'Nami/Scheme/Clamp Negative Pressure' = true: the Block fills a periodic box, whose "
        "pressure has zero mean (doc/theory.md), so clamping would cut off its negative half; accepted: "
        "false");
  requireExtraParticlesInside<Dim>(sceneList, p.domain.lower, p.domain.upper);
  p.scene = sceneLayout<Dim>(comm, sceneList, kernel);
  if (p.scene.terrain) requireTerrainInsideDomain(*p.scene.terrain, p.domain);
  if (stepping) {  // only a time-stepping run has probes and writes output
    requireProbesPlaced<Dim>(input.sublist("Probes"), p.scene, p.domain);
    requireOutputDirectoryUsable(input.sublist("Output").get<std::string>("Directory"));
    const InundationMapSettings maps =
        inundationMapsFromParameters(input.sublist("Output").sublist("Inundation Maps"), Dim);
    if (maps.cell > 0.0) requireInundationMapGrid(maps, particleSpacing(sceneList), p.scene.terrain != nullptr, Dim);
  }
  p.memory = estimateMemory<Dim>(comm, input, p.scene, kernel);
  p.budget = memoryBudget(comm, input);
  return p;
}

template <int Dim>
void dryRun(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input, std::ostream& log)
{
  const auto kernel = kernelFromParameters<Dim>(input.sublist("Kernel"), particleSpacing(input.sublist("Scene")));
  const Preflight<Dim> p = preflight<Dim>(comm, input, kernel);
  if (comm.getRank() == 0) {
    log << "Nami dry run: the deck is valid (" << Dim << "D, " << comm.getSize() << " rank(s)); estimate:\n";
    printMemoryEstimate(log, p.memory, p.budget);
  }
  requireMemoryFits(p.memory, p.budget);
  if (comm.getRank() == 0) log << "  fits: nothing was built or written\n";
}

template Preflight<2> preflight<2>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, const Kernel<2>&);
template Preflight<3> preflight<3>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, const Kernel<3>&);
template void dryRun<2>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, std::ostream&);
template void dryRun<3>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, std::ostream&);

}  // namespace nami
