#include "simulation/ProbePlacement.hpp"

#include <iomanip>
#include <sstream>
#include <string>

#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"
#include "probes/PressureProbes.hpp"
#include "probes/RunUp.hpp"
#include "probes/TsunamiGauges.hpp"
#include "probes/WaterLevelGauges.hpp"
#include "simulation/ProbeRecorder.hpp"

namespace nami {

namespace {
const std::string sensorsPath = "Nami/Probes/Pressure Sensors";
const std::string gaugesPath = "Nami/Probes/Water Level Gauges";

template <std::size_t N>
std::string text(const std::array<double, N>& p)
{
  std::string t = "{";
  for (std::size_t a = 0; a < N; ++a) t += (a ? ", " : "") + numberText(p[a]);
  return t + "}";
}

std::string probe(const std::string& what, std::size_t k, const std::string& name)
{
  return what + " " + std::to_string(k) + " ('" + name + "')";
}

template <int Dim>
bool insideDomain(const Point<Dim>& p, const DomainSettings<Dim>& domain, int axes = Dim)
{
  for (int a = 0; a < axes; ++a)
    if (!(p[a] >= domain.lower[a] && p[a] <= domain.upper[a])) return false;
  return true;
}

template <int Dim>
std::string domainText(const DomainSettings<Dim>& domain)
{
  return text(domain.lower) + " - " + text(domain.upper);
}

template <int Dim>
void requireSensorsPlaced(const PressureProbes<Dim>& probes, const SceneLayout<Dim>& scene,
                          const DomainSettings<Dim>& domain)
{
  const double margin = 0.5 * scene.spacing;
  const std::string accepted =
      "; accepted: points inside 'Nami/Domain' and at most half a Particle Spacing into a wall or obstacle (a "
      "sensor sits on a wall's face)";
  const auto& sensors = probes.sensors();
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const auto& s = sensors[k];
    const std::string who = probe("sensor", k, s.name);
    if (!insideDomain<Dim>(s.position, domain))
      throw InputError("parameter '" + sensorsPath + "/Positions': " + who + " at " + text(s.position) +
                       " lies outside the Domain " + domainText(domain) + accepted);
    const std::string solid = scene.solidContaining(s.position, margin);
    if (!solid.empty())
      throw InputError("parameter '" + sensorsPath + "/Positions': " + who + " at " + text(s.position) +
                       " lies inside " + solid + accepted);
    const Point<Dim> reads = s.measurementPoint();
    const std::string where = who + " reads the fluid at " + text(reads) + " (Positions + Offset dx Normals), ";
    if (!insideDomain<Dim>(reads, domain))
      throw InputError("parameter '" + sensorsPath + "/Normals': " + where + "outside the Domain " +
                       domainText(domain) + "; accepted: normals pointing into the fluid");
    const std::string readSolid = scene.solidContaining(reads, margin);
    if (!readSolid.empty())
      throw InputError("parameter '" + sensorsPath + "/Normals': " + where + "inside " + readSolid +
                       "; accepted: normals pointing into the fluid");
  }
}

template <int Dim>
void requireGaugesPlaced(const WaterLevelGauges<Dim>& levels, const SceneLayout<Dim>& scene,
                         const DomainSettings<Dim>& domain)
{
  constexpr int up = Dim - 1;
  const double margin = 0.5 * scene.spacing;
  const auto& gauges = levels.gauges();
  for (std::size_t k = 0; k < gauges.size(); ++k) {
    const auto& g = gauges[k];
    const std::string who = probe("gauge", k, g.name);
    Point<Dim> foot{};
    for (int a = 0; a < up; ++a) foot[a] = g.horizontal[a];
    if (!insideDomain<Dim>(foot, domain, up))
      throw InputError("parameter '" + gaugesPath + "/Positions': " + who + " at " + text(g.horizontal) +
                       " lies outside the Domain " + domainText(domain) +
                       "; accepted: horizontal positions inside 'Nami/Domain'");
    if (!(g.top >= domain.lower[up] && g.bottom <= domain.upper[up]))
      throw InputError("parameters '" + gaugesPath + "/Bottom' and 'Top': the line from " + numberText(g.bottom) +
                       " to " + numberText(g.top) + " m lies outside the Domain's vertical extent " +
                       numberText(domain.lower[up]) + " - " + numberText(domain.upper[up]) +
                       "; accepted: a line that meets 'Nami/Domain'");
    if (scene.tankInner) {
      bool inFootprint = true;
      for (int a = 0; a < up; ++a)
        inFootprint = inFootprint && g.horizontal[a] >= scene.tankInner->lower[a] - margin &&
                      g.horizontal[a] <= scene.tankInner->upper[a] + margin;
      if (!inFootprint)
        throw InputError("parameter '" + gaugesPath + "/Positions': " + who + " at " + text(g.horizontal) +
                         " stands outside the inner box of the tank 'Nami/Scene/Tank' (" +
                         text(scene.tankInner->lower) + " - " + text(scene.tankInner->upper) +
                         "), in its wall or beyond; accepted: positions over the tank's floor");
    }
    // A line in the obstacle's footprint that ends below its top and starts
    // at or above its base meets no fluid.
    if (scene.obstacle) {
      const auto& o = *scene.obstacle;
      bool inFootprint = true;
      for (int a = 0; a < up; ++a)
        inFootprint = inFootprint && g.horizontal[a] > o.lower[a] + margin && g.horizontal[a] < o.upper[a] - margin;
      if (inFootprint && g.top <= o.upper[up] + margin && g.bottom >= o.lower[up] - margin) {
        std::ostringstream os;
        os << std::setprecision(6) << "parameter '" << gaugesPath << "/Positions': " << who << " at "
           << text(g.horizontal) << ": its whole line from Bottom " << g.bottom << " to Top " << g.top
           << " m stands inside the obstacle 'Nami/Scene/Obstacle', whose top is at " << o.upper[up]
           << " m; accepted: lines that reach the fluid (over the obstacle or beside it)";
        throw InputError(os.str());
      }
    }
  }
}
}  // namespace

template <int Dim>
void requireProbesPlaced(const Teuchos::ParameterList& probesList, const SceneLayout<Dim>& scene,
                         const DomainSettings<Dim>& domain)
{
  if (const auto sensors = pressureProbesFromParameters<Dim>(probesList, scene.spacing))
    requireSensorsPlaced(*sensors, scene, domain);
  if (const auto gauges = waterLevelGaugesFromParameters<Dim>(probesList)) requireGaugesPlaced(*gauges, scene, domain);
  tsunamiGaugesFromParameters<Dim>(probesList, scene.spacing);  // its own checks: Positions, Top > Bottom
  // The run-up's droplet test counts fluid neighbours within 2.5 dx in the neighbour list.
  if (runUpFromParameters<Dim>(probesList, scene.spacing) && domain.support + domain.skin < 2.5 * scene.spacing)
    throw InputError(
        "parameter 'Nami/Probes/Run-up/Enabled' = true needs a neighbour search radius of at least 2.5 "
        "Particle Spacings, and this run's (kernel support x (1 + Nami/Neighbors/Skin)) is " +
        std::to_string((domain.support + domain.skin) / scene.spacing) +
        "; accepted: a larger Kernel smoothing length or Skin");
}

template void requireProbesPlaced<2>(const Teuchos::ParameterList&, const SceneLayout<2>&, const DomainSettings<2>&);
template void requireProbesPlaced<3>(const Teuchos::ParameterList&, const SceneLayout<3>&, const DomainSettings<3>&);

}  // namespace nami
