#include "operators/PressurePoisson.hpp"

namespace nami {

template <int Dim>
PressurePoisson<Dim>::PressurePoisson(const PressurePoissonSettings<Dim>& settings, const Kernel<Dim>& kernel)
    : settings_(settings),
      kernel_(kernel),
      twoOverRho0_(2.0 / settings.referenceDensity),
      eta2_(settings.etaSquaredFactor * kernel.smoothingLength() * kernel.smoothingLength())
{
}

template <int Dim>
void PressurePoisson<Dim>::prepare(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, double dt)
{
  const ParticleSet<Dim>& p = particles;
  const ConstFieldView x = p.field(fields::position);
  mass_ = p.field(fields::mass);
  kind_ = p.field(fields::kind);
  const ConstFieldView rho = p.field(fields::density);
  const ConstFieldView u = p.field(fields::velocity);
  loop_ = std::make_unique<NeighborLoop<Dim>>(list, x, kernel_);

  const int n = particles.numOwned();
  rows_.assign(n, PressureRow::Surface);
  source_.assign(n, 0.0);
  boundaryInverseNorm_.assign(n, 0.0);
  const double rho0 = settings_.referenceDensity;
  const double surfaceDensity = settings_.surfaceDensityRatio * rho0;
  const double relaxation = settings_.densityRelaxation / (dt * dt);
  for (int i = 0; i < n; ++i) {
    if (kind_(i) == fluidKind) {
      if (rho(i) < surfaceDensity) continue;  // free surface: P = 0
      // div u*_i = sum_j V_j (u*_j - u*_i) . grad_i W_ij; boundary velocity is 0.
      double divergence = 0.0;
      loop_->forEachPair(i, [&](int j, const double* rij, double, double F) {
        const double vj = mass_(j) / rho(j);
        double dot = 0.0;
        for (int a = 0; a < Dim; ++a) dot += (u(j, a) - u(i, a)) * rij[a];
        divergence += vj * dot * F;
      });
      rows_[i] = PressureRow::Fluid;
      source_[i] = rho0 / dt * divergence + relaxation * (rho0 - rho(i));  // seed eq. (13)
    } else {
      double norm = 0.0, hydrostatic = 0.0;
      loop_->forEachPairWithValue(i, [&](int j, const double* rij, double, double, double W) {
        if (kind_(j) != fluidKind) return;
        norm += W;
        double gr = 0.0;
        for (int a = 0; a < Dim; ++a) gr += settings_.gravity[a] * rij[a];
        hydrostatic += rho(j) * gr * W;
      });
      rows_[i] = PressureRow::Boundary;
      if (norm > 0.0) {
        boundaryInverseNorm_[i] = 1.0 / norm;
        source_[i] = hydrostatic / norm;
      }
    }
  }
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(PressurePoisson)

}  // namespace nami
