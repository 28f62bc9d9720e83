#include "probes/WaterLevelGauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Teuchos_Comm.hpp>

#include "probes/ProbeContributions.hpp"
#include "probes/ProbeLocator.hpp"

namespace nami {

namespace {
constexpr double surfaceColour = 0.5;
}  // namespace

template <int Dim>
double colourOnLine(const ProbeContributions& c, int begin, int end, const std::array<double, Dim - 1>& horizontal,
                    double z, const Kernel<Dim>& kernel)
{
  const double support2 = kernel.support() * kernel.support();
  double sum = 0.0;
  for (int k = begin; k < end; ++k) {
    const double* v = c.values(k);  // x_f (Dim), V_f
    double r2 = (z - v[Dim - 1]) * (z - v[Dim - 1]);
    for (int a = 0; a < Dim - 1; ++a) r2 += (horizontal[a] - v[a]) * (horizontal[a] - v[a]);
    if (r2 < support2) sum += v[Dim] * kernel.value(std::sqrt(r2));
  }
  return sum;
}

template <int Dim>
double waterLevelOnLine(const ProbeContributions& c, int begin, int end, const std::array<double, Dim - 1>& horizontal,
                        double bottom, double top, const Kernel<Dim>& kernel)
{
  if (begin == end) return std::numeric_limits<double>::quiet_NaN();
  const double step = 0.25 * kernel.smoothingLength();
  // Samples bottom + k step below top, then top itself, searched upward.
  const long long last = static_cast<long long>(std::ceil((top - bottom) / step));
  auto height = [&](long long k) { return k >= last ? top : std::min(bottom + static_cast<double>(k) * step, top); };
  bool wet = false;
  double below = 0.0;  // C at the sample below the current one
  for (long long k = 0; k <= last; ++k) {
    const double z = height(k);
    const double colour = colourOnLine<Dim>(c, begin, end, horizontal, z, kernel);
    if (colour >= surfaceColour) {
      wet = true;
    } else if (wet) {
      return height(k - 1) + (below - surfaceColour) / (below - colour) * (z - height(k - 1));
    }
    below = colour;
  }
  return wet ? top : std::numeric_limits<double>::quiet_NaN();
}

template <int Dim>
WaterLevelGauges<Dim>::WaterLevelGauges(std::vector<WaterLevelGauge<Dim>> gauges) : gauges_(std::move(gauges))
{
  for (const auto& g : gauges_)
    if (!(g.top > g.bottom)) throw std::invalid_argument("water-level gauge \"" + g.name + "\": needs top > bottom");
}

template <int Dim>
std::vector<std::string> WaterLevelGauges<Dim>::names() const
{
  std::vector<std::string> out;
  for (const auto& g : gauges_) out.push_back(g.name);
  return out;
}

template <int Dim>
std::vector<double> WaterLevelGauges<Dim>::measure(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel) const
{
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);
  const ConstFieldView m = particles.field(fields::mass);
  const ConstFieldView rho = particles.field(fields::density);
  const double support = kernel.support();
  const int numGauges = static_cast<int>(gauges_.size());

  // Only particles within the support of the line segment can contribute.
  std::vector<std::array<double, Dim - 1>> centres;
  for (const auto& g : gauges_) centres.push_back(g.horizontal);
  const ProbeLocator<Dim - 1> locator = locatorAround<Dim - 1>(centres, support);
  ProbeContributions contributions(Dim + 1);  // x_f, V_f
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    double horizontal[Dim - 1];
    for (int a = 0; a < Dim - 1; ++a) horizontal[a] = x(i, a);
    locator.forEachCandidate(horizontal, [&](int g) {
      const auto& gauge = gauges_[g];
      const double z = x(i, Dim - 1);
      if (z <= gauge.bottom - support || z >= gauge.top + support) return;
      double r2 = 0.0;
      for (int a = 0; a < Dim - 1; ++a) r2 += (gauge.horizontal[a] - x(i, a)) * (gauge.horizontal[a] - x(i, a));
      if (r2 >= support * support) return;
      double record[Dim + 1];
      for (int a = 0; a < Dim; ++a) record[a] = x(i, a);
      record[Dim] = m(i) / rho(i);
      contributions.add(g, particles.id(i), record);
    });
  }
  contributions.gatherToRoot(*particles.comm());

  std::vector<double> depths(numGauges, 0.0);
  if (particles.comm()->getRank() == 0)
    for (int g = 0; g < numGauges; ++g) {
      const auto& gauge = gauges_[g];
      const double level = waterLevelOnLine<Dim>(contributions, contributions.begin(g), contributions.end(g),
                                                 gauge.horizontal, gauge.bottom, gauge.top, kernel);
      if (!std::isnan(level)) depths[g] = level - gauge.bottom;
    }
  broadcastFromRoot(*particles.comm(), depths);
  return depths;
}

template double colourOnLine<2>(const ProbeContributions&, int, int, const std::array<double, 1>&, double,
                                const Kernel<2>&);
template double colourOnLine<3>(const ProbeContributions&, int, int, const std::array<double, 2>&, double,
                                const Kernel<3>&);
template double waterLevelOnLine<2>(const ProbeContributions&, int, int, const std::array<double, 1>&, double, double,
                                    const Kernel<2>&);
template double waterLevelOnLine<3>(const ProbeContributions&, int, int, const std::array<double, 2>&, double, double,
                                    const Kernel<3>&);
template struct WaterLevelGauge<2>;
template struct WaterLevelGauge<3>;
NAMI_INSTANTIATE_FOR_DIMENSIONS(WaterLevelGauges)

}  // namespace nami
