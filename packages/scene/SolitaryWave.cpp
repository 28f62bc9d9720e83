#include "scene/SolitaryWave.hpp"

#include <cmath>
#include <utility>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"

namespace nami {

double SolitaryWave::gamma() const
{
  return std::sqrt(3.0 * height / (4.0 * depth));
}

double SolitaryWave::elevation(double x) const
{
  const double sech = 1.0 / std::cosh(gamma() * (x - crest) / depth);
  return height * sech * sech;
}

double SolitaryWave::velocity(double x, double /*z*/, double gravity) const
{
  return direction * elevation(x) * std::sqrt(gravity / depth);
}

double SolitaryWave::celerity(double gravity) const
{
  return std::sqrt(gravity * (depth + height));
}

template <int Dim>
void appendSolitaryWaveColumn(std::vector<LatticeBox<Dim>>& boxes, const SolitaryWave& wave, const Point<Dim>& lower,
                              const Point<Dim>& upper, double dx)
{
  constexpr int up = Dim - 1;
  const auto columns = static_cast<long long>(std::round((upper[0] - lower[0]) / dx));
  for (long long i = 0; i < columns; ++i) {
    const double x = lower[0] + (static_cast<double>(i) + 0.5) * dx;
    // Nodes lower + (k + 1/2) dx strictly below the surface: k < (s - lower) / dx - 1/2.
    const double nodes = std::ceil((wave.surface(x) - lower[up]) / dx - 0.5);
    if (nodes < 1.0) continue;
    Point<Dim> lo = lower, hi = upper;
    lo[0] = x - 0.5 * dx;
    hi[0] = x + 0.5 * dx;
    hi[up] = lower[up] + nodes * dx;
    boxes.emplace_back(lo, hi, dx, ParticleKind::Fluid);
  }
}

template <int Dim>
void setSolitaryWaveVelocity(ParticleSet<Dim>& particles, const SolitaryWave& wave, double gravity, GlobalId latticeEnd)
{
  particles.addField(fields::velocity, Dim);
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const FieldView u = particles.field(fields::velocity);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid) || particles.id(i) >= latticeEnd) continue;
    for (int a = 0; a < Dim; ++a) u(i, a) = 0.0;
    u(i, 0) = wave.velocity(x(i, 0), x(i, Dim - 1), gravity);
  }
}

void declareSolitaryWaveParameters(Teuchos::ParameterList& scene)
{
  auto& wave = addSublist(scene, "Solitary Wave",
                          "A first-order solitary wave on the still water at t = 0, travelling along axis 0 (Titov & "
                          "Synolakis 1995): eta = H sech^2(sqrt(3H/4d) (x - x_s)/d), u = eta sqrt(g/d); Type = Tank");
  addBool(wave, "Enabled", false, "Whether the scene starts with the wave");
  addNumber(wave, "Height", 0.01, 1e-9, 1e9, "Wave height H above the still-water level (m)");
  addNumber(wave, "Depth", 0.1, 1e-9, 1e9,
            "Still-water depth d under the crest (m); Type = Tank: the water column's top minus the tank floor");
  addNumber(wave, "Crest Position", 0.0, -1e9, 1e9, "x_s, the crest's coordinate on axis 0 (m)");
  addInteger(wave, "Direction", 1, -1, 1, "+1: the wave travels towards +x (the shore side); -1: towards -x");
}

std::optional<SolitaryWave> solitaryWaveFromParameters(const Teuchos::ParameterList& sceneList)
{
  const auto& list = sceneList.sublist("Solitary Wave");
  if (!list.get<bool>("Enabled")) return std::nullopt;
  const std::string type = sceneList.get<std::string>("Type");
  if (type != "Tank" && type != "Terrain")
    throw InputError("parameter 'Nami/Scene/Solitary Wave/Enabled' = true needs a scene with still water, and Type '" +
                     type + "' has none; accepted with Type 'Tank' or 'Terrain'");
  const int direction = list.get<int>("Direction");
  if (direction == 0)
    throw InputError("parameter 'Nami/Scene/Solitary Wave/Direction' = 0 is not accepted; accepted: 1, -1");
  SolitaryWave wave;
  wave.height = list.get<double>("Height");
  wave.depth = list.get<double>("Depth");
  wave.crest = list.get<double>("Crest Position");
  wave.direction = direction;
  return wave;
}

template void setSolitaryWaveVelocity<2>(ParticleSet<2>&, const SolitaryWave&, double, GlobalId);
template void setSolitaryWaveVelocity<3>(ParticleSet<3>&, const SolitaryWave&, double, GlobalId);
template void appendSolitaryWaveColumn<2>(std::vector<LatticeBox<2>>&, const SolitaryWave&, const Point<2>&,
                                          const Point<2>&, double);
template void appendSolitaryWaveColumn<3>(std::vector<LatticeBox<3>>&, const SolitaryWave&, const Point<3>&,
                                          const Point<3>&, double);

}  // namespace nami
