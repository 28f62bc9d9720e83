#include "probes/TsunamiGauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Teuchos_Comm.hpp>

#include "probes/ProbeContributions.hpp"
#include "probes/ProbeLocator.hpp"
#include "probes/WaterLevelGauges.hpp"

namespace nami {

namespace {
// u(z) on the line, Shepard-normalised, from records x_f (Dim), V_f, u_f (Dim - 1).
template <int Dim>
std::array<double, Dim - 1> velocityOnLine(const ProbeContributions& c, int begin, int end,
                                           const std::array<double, Dim - 1>& horizontal, double z,
                                           const Kernel<Dim>& kernel)
{
  const double support2 = kernel.support() * kernel.support();
  double weight = 0.0;
  std::array<double, Dim - 1> sum{};
  for (int k = begin; k < end; ++k) {
    const double* v = c.values(k);
    double r2 = (z - v[Dim - 1]) * (z - v[Dim - 1]);
    for (int a = 0; a < Dim - 1; ++a) r2 += (horizontal[a] - v[a]) * (horizontal[a] - v[a]);
    if (r2 >= support2) continue;
    const double w = v[Dim] * kernel.value(std::sqrt(r2));
    weight += w;
    for (int a = 0; a < Dim - 1; ++a) sum[a] += w * v[Dim + 1 + a];
  }
  if (weight > 0.0)
    for (double& s : sum) s /= weight;
  return sum;
}
}  // namespace

template <int Dim>
TsunamiGauges<Dim>::TsunamiGauges(std::vector<TsunamiGauge<Dim>> gauges, double stillLevel, double dx)
    : gauges_(std::move(gauges)), stillLevel_(stillLevel), dx_(dx)
{
  for (const auto& g : gauges_)
    if (!(g.top > g.bottom)) throw std::invalid_argument("tsunami gauge \"" + g.name + "\": needs top > bottom");
}

template <int Dim>
std::vector<std::string> TsunamiGauges<Dim>::names() const
{
  std::vector<std::string> out;
  for (const auto& g : gauges_) out.push_back(g.name);
  return out;
}

template <int Dim>
std::vector<TsunamiReading<Dim>> TsunamiGauges<Dim>::measure(const ParticleSet<Dim>& particles,
                                                             const Kernel<Dim>& kernel) const
{
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);
  const ConstFieldView m = particles.field(fields::mass);
  const ConstFieldView rho = particles.field(fields::density);
  const ConstFieldView u = particles.field(fields::velocity);
  const double support = kernel.support();
  const int numGauges = static_cast<int>(gauges_.size());
  constexpr double fluid = static_cast<double>(ParticleKind::Fluid), wall = static_cast<double>(ParticleKind::Wall);

  // A fluid particle counts within the support, a wall particle within dx/2 (its column).
  const double reach = std::max(support, 0.5 * dx_ * (1.0 + 1e-6));
  std::vector<std::array<double, Dim - 1>> centres;
  for (const auto& g : gauges_) centres.push_back(g.horizontal);
  const ProbeLocator<Dim - 1> locator = locatorAround<Dim - 1>(centres, reach);

  ProbeContributions water(2 * Dim);  // x_f, V_f, horizontal u_f
  ProbeContributions bed(1);          // z_w of the wall particles in the column
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluid && kind(i) != wall) continue;
    double horizontal[Dim - 1];
    for (int a = 0; a < Dim - 1; ++a) horizontal[a] = x(i, a);
    locator.forEachCandidate(horizontal, [&](int g) {
      const auto& gauge = gauges_[g];
      double r2 = 0.0, widest = 0.0;
      for (int a = 0; a < Dim - 1; ++a) {
        const double d = gauge.horizontal[a] - x(i, a);
        r2 += d * d;
        widest = std::max(widest, std::abs(d));
      }
      if (kind(i) == wall) {
        // A gauge on a column boundary takes both columns (the margin absorbs round-off).
        if (widest <= 0.5 * dx_ * (1.0 + 1e-6) && x(i, Dim - 1) < gauge.top) {
          const double z = x(i, Dim - 1);
          bed.add(g, particles.id(i), &z);
        }
        return;
      }
      if (r2 >= support * support) return;
      double record[2 * Dim];
      for (int a = 0; a < Dim; ++a) record[a] = x(i, a);
      record[Dim] = m(i) / rho(i);
      for (int a = 0; a < Dim - 1; ++a) record[Dim + 1 + a] = u(i, a);
      water.add(g, particles.id(i), record);
    });
  }
  water.gatherToRoot(*particles.comm());
  bed.gatherToRoot(*particles.comm());

  constexpr int width = Dim + 2;  // eta, depth, bed, U (Dim - 1)
  std::vector<double> flat(static_cast<std::size_t>(numGauges) * width, 0.0);
  if (particles.comm()->getRank() == 0)
    for (int g = 0; g < numGauges; ++g) {
      const auto& gauge = gauges_[g];
      double* out = &flat[static_cast<std::size_t>(g) * width];
      double bottom = -std::numeric_limits<double>::infinity();
      for (int k = bed.begin(g); k < bed.end(g); ++k) bottom = std::max(bottom, bed.values(k)[0] + 0.5 * dx_);
      if (bed.begin(g) == bed.end(g)) bottom = gauge.bottom;
      out[2] = bottom;
      const int begin = water.begin(g), end = water.end(g);
      const double level = waterLevelOnLine<Dim>(water, begin, end, gauge.horizontal, bottom, gauge.top, kernel);
      if (std::isnan(level) || !(level > bottom)) {
        out[0] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      out[0] = level - stillLevel_;
      out[1] = level - bottom;
      // Trapezoidal rule on samples every h/4 from the bed, the last at the level.
      const double step = 0.25 * kernel.smoothingLength();
      const long long intervals = std::max(1LL, static_cast<long long>(std::ceil((level - bottom) / step)));
      const double h = (level - bottom) / static_cast<double>(intervals);
      for (long long k = 0; k <= intervals; ++k) {
        const double z = k == intervals ? level : bottom + static_cast<double>(k) * h;
        const auto uz = velocityOnLine<Dim>(water, begin, end, gauge.horizontal, z, kernel);
        const double w = (k == 0 || k == intervals) ? 0.5 : 1.0;
        for (int a = 0; a < Dim - 1; ++a) out[3 + a] += w * uz[a] * h / (level - bottom);
      }
    }
  broadcastFromRoot(*particles.comm(), flat);
  std::vector<TsunamiReading<Dim>> readings(numGauges);
  for (int g = 0; g < numGauges; ++g) {
    const double* v = &flat[static_cast<std::size_t>(g) * width];
    readings[g].eta = v[0];
    readings[g].depth = v[1];
    readings[g].bed = v[2];
    for (int a = 0; a < Dim - 1; ++a) readings[g].velocity[a] = v[3 + a];
  }
  return readings;
}

template struct TsunamiGauge<2>;
template struct TsunamiGauge<3>;
NAMI_INSTANTIATE_FOR_DIMENSIONS(TsunamiGauges)

}  // namespace nami
