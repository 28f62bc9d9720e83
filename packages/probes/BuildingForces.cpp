#include "probes/BuildingForces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <mpi.h>

#include "core/RawMpi.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

namespace {
constexpr double fixedScale = 16777216.0;  // 2^24 per unit

long long fixedPoint(double x)
{
  constexpr double limit = 9.0e18;
  return std::llround(std::max(-limit, std::min(limit, x * fixedScale)));
}
}  // namespace

template <int Dim>
BuildingForces<Dim>::BuildingForces(int buildings, double gradientScale, double nu, double eta2, double forceUnit,
                                    const BuildingTags<Dim>& tags)
    : buildings_(buildings), scale_(gradientScale), nu_(nu), eta2_(eta2), unit_(forceUnit), tags_(tags)
{
}

template <int Dim>
std::vector<BuildingForce<Dim>> BuildingForces<Dim>::measure(const ParticleSet<Dim>& particles,
                                                             const NeighborList<Dim>& list, const Kernel<Dim>& kernel)
{
  const MPI_Comm comm = rawMpiComm(*particles.comm());
  const std::size_t nb = static_cast<std::size_t>(buildings_);
  const ConstFieldView x = particles.field(fields::position), kind = particles.field(fields::kind);
  const typename BuildingTags<Dim>::View tag = tags_.on(particles);
  if (centres_.empty()) {  // the base centres, once: buildings stand still
    std::vector<long long> sums(nb * Dim, 0);
    std::vector<double> lowest(nb, HUGE_VAL), allLowest(nb);
    for (int i = 0; i < particles.numOwned(); ++i) {
      const int b = tag(i) - 1;
      if (b < 0) continue;
      sums[static_cast<std::size_t>(b) * Dim] += 1;
      for (int a = 0; a + 1 < Dim; ++a) sums[static_cast<std::size_t>(b) * Dim + 1 + a] += fixedPoint(x(i, a));
      lowest[static_cast<std::size_t>(b)] = std::min(lowest[static_cast<std::size_t>(b)], x(i, Dim - 1));
    }
    std::vector<long long> all(sums.size());
    MPI_Allreduce(sums.data(), all.data(), static_cast<int>(sums.size()), MPI_LONG_LONG, MPI_SUM, comm);
    MPI_Allreduce(lowest.data(), allLowest.data(), static_cast<int>(nb), MPI_DOUBLE, MPI_MIN, comm);
    centres_.assign(nb, Point<Dim>{});
    for (std::size_t b = 0; b < nb; ++b) {
      const double n = static_cast<double>(std::max(1LL, all[b * Dim]));
      for (int a = 0; a + 1 < Dim; ++a) centres_[b][a] = static_cast<double>(all[b * Dim + 1 + a]) / fixedScale / n;
      centres_[b][Dim - 1] = all[b * Dim] > 0 ? allLowest[b] : 0.0;
    }
  }

  const ConstFieldView m = particles.field(fields::mass), rho = particles.field(fields::density);
  const ConstFieldView p = particles.field(fields::pressure), u = particles.field(fields::velocity);
  const NeighborLoop<Dim> loop(list, x, kernel);
  constexpr int width = 2 * Dim + 3;  // pressure, viscous, moment
  std::vector<long long> sums(nb * width, 0);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  const double momentUnit = unit_;  // force unit times a metre
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluid) continue;
    const double qi = p(i) / (rho(i) * rho(i));
    loop.forEachPairAmong(
        i, [&](int j) { return tag(j) > 0; },
        [&](int j, const double* rij, double r, double F) {
          const std::size_t b = static_cast<std::size_t>(tag(j)) - 1;
          const double cp = m(i) * scale_ * m(j) * (qi + p(j) / (rho(j) * rho(j))) * F;
          const double cv = -m(i) * m(j) / rho(j) * 2.0 * nu_ * F * r * r / (r * r + eta2_);
          double f[3] = {0.0, 0.0, 0.0};
          long long* s = &sums[b * width];
          for (int a = 0; a < Dim; ++a) {
            const double fp = cp * rij[a], fv = cv * (u(i, a) - u(j, a));
            s[a] += fixedPoint(fp / unit_);
            s[Dim + a] += fixedPoint(fv / unit_);
            f[a] = fp + fv;
          }
          // The moment of the force on j about the base centre.
          double d[3] = {0.0, 0.0, 0.0};
          for (int a = 0; a < Dim; ++a) d[a] = x(j, a) - centres_[b][a];
          if (Dim == 3) {
            s[2 * Dim + 0] += fixedPoint((d[1] * f[2] - d[2] * f[1]) / momentUnit);
            s[2 * Dim + 1] += fixedPoint((d[2] * f[0] - d[0] * f[2]) / momentUnit);
          }
          s[2 * Dim + 2] += fixedPoint((d[0] * f[1] - d[1] * f[0]) / momentUnit);
        });
  }
  std::vector<long long> all(sums.size());
  MPI_Allreduce(sums.data(), all.data(), static_cast<int>(sums.size()), MPI_LONG_LONG, MPI_SUM, comm);
  std::vector<BuildingForce<Dim>> out(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const long long* s = &all[b * width];
    for (int a = 0; a < Dim; ++a) {
      out[b].pressure[a] = static_cast<double>(s[a]) / fixedScale * unit_;
      out[b].viscous[a] = static_cast<double>(s[Dim + a]) / fixedScale * unit_;
    }
    for (int a = 0; a < 3; ++a) out[b].moment[a] = static_cast<double>(s[2 * Dim + a]) / fixedScale * momentUnit;
  }
  return out;
}

template class BuildingForces<2>;
template class BuildingForces<3>;

}  // namespace nami
