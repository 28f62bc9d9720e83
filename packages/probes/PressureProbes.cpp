#include "probes/PressureProbes.hpp"

#include <cmath>
#include <stdexcept>

#include <Teuchos_Comm.hpp>

#include "probes/ProbeContributions.hpp"
#include "probes/ProbeLocator.hpp"

namespace nami {

template <int Dim>
Point<Dim> PressureSensor<Dim>::measurementPoint() const
{
  Point<Dim> p;
  for (int a = 0; a < Dim; ++a) p[a] = position[a] + offset * normal[a];
  return p;
}

template <int Dim>
PressureProbes<Dim>::PressureProbes(std::vector<PressureSensor<Dim>> sensors) : sensors_(std::move(sensors))
{
  for (auto& s : sensors_) {
    double norm2 = 0.0;
    for (int a = 0; a < Dim; ++a) norm2 += s.normal[a] * s.normal[a];
    if (!(norm2 > 0.0)) throw std::invalid_argument("pressure sensor \"" + s.name + "\": the normal is zero");
    if (!(s.offset >= 0.0)) throw std::invalid_argument("pressure sensor \"" + s.name + "\": negative offset");
    const double norm = std::sqrt(norm2);
    for (int a = 0; a < Dim; ++a) s.normal[a] /= norm;
  }
}

template <int Dim>
std::vector<std::string> PressureProbes<Dim>::names() const
{
  std::vector<std::string> out;
  for (const auto& s : sensors_) out.push_back(s.name);
  return out;
}

template <int Dim>
std::vector<double> PressureProbes<Dim>::measure(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel) const
{
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);
  const ConstFieldView m = particles.field(fields::mass);
  const ConstFieldView rho = particles.field(fields::density);
  const ConstFieldView p = particles.field(fields::pressure);
  const double support2 = kernel.support() * kernel.support();
  const int numSensors = static_cast<int>(sensors_.size());
  std::vector<Point<Dim>> points;
  for (const auto& s : sensors_) points.push_back(s.measurementPoint());

  // Each term V_f W is a function of one particle's data alone, so computing
  // it on the owner gives the same bits as anywhere else; only the sums need
  // the fixed order.
  const ProbeLocator<Dim> locator = locatorAround<Dim>(points, kernel.support());
  ProbeContributions contributions(2);  // V_f W(|x_p - x_f|), P_f
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    double position[Dim];
    for (int a = 0; a < Dim; ++a) position[a] = x(i, a);
    locator.forEachCandidate(position, [&](int s) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = points[s][a] - x(i, a);
        r2 += d * d;
      }
      if (r2 >= support2) return;
      const double record[2] = {m(i) / rho(i) * kernel.value(std::sqrt(r2)), p(i)};
      contributions.add(s, particles.id(i), record);
    });
  }
  contributions.gatherToRoot(*particles.comm());

  std::vector<double> pressures(numSensors, 0.0);
  if (particles.comm()->getRank() == 0) {
    for (int s = 0; s < numSensors; ++s) {
      double weighted = 0.0, weights = 0.0;
      for (int k = contributions.begin(s); k < contributions.end(s); ++k) {
        const double* v = contributions.values(k);
        weighted += v[0] * v[1];
        weights += v[0];
      }
      pressures[s] = weights > 0.0 ? weighted / weights : 0.0;
    }
  }
  broadcastFromRoot(*particles.comm(), pressures);
  return pressures;
}

template struct PressureSensor<2>;
template struct PressureSensor<3>;
NAMI_INSTANTIATE_FOR_DIMENSIONS(PressureProbes)

}  // namespace nami
