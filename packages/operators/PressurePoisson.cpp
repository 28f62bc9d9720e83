#include "operators/PressurePoisson.hpp"

#include <Teuchos_CommHelpers.hpp>

#include "core/ReproducibleMean.hpp"
#include "operators/ParticleVolume.hpp"

namespace nami {

template <int Dim>
PressurePoisson<Dim>::PressurePoisson(const PressurePoissonSettings<Dim>& settings, const Kernel<Dim>& kernel)
    : settings_(settings),
      kernel_(kernel),
      twoOverRho0_(2.0 / settings.referenceDensity),
      eta2_(settings.etaSquaredFactor * kernel.smoothingLength() * kernel.smoothingLength()),
      surfaceDensity_(settings.surfaceDensityRatio * settings.referenceDensity)
{
}

// Flattened: the fluid rows' pair visit is large and the list has two
// storages to call it from, so without it GCC keeps the visit out of line, a
// call per pair with its sums in memory (a third of the rows' time).
template <int Dim>
[[gnu::flatten]] void PressurePoisson<Dim>::prepare(ParticleSet<Dim>& particles, const NeighborList<Dim>& list,
                                                    double dt, bool pressureSums, const PairGeometry<Dim>* pairs)
{
  const ParticleSet<Dim>& p = particles;
  const ConstFieldView x = p.field(fields::position);
  mass_ = p.field(fields::mass);
  kind_ = p.field(fields::kind);
  density_ = p.field(fields::density);
  marked_ = p.hasField(fields::freeSurface);
  surfaceMark_ = marked_ ? p.field(fields::freeSurface) : ConstFieldView{};
  const ConstFieldView rho = density_;
  const ConstFieldView u = p.field(fields::velocity);
  const ConstFieldView pressure = p.field(fields::pressure);
  const ScratchArray volume = particleVolumes(p);
  const double* V = volume.data();
  loop_ = std::make_unique<NeighborLoop<Dim>>(list, x, kernel_, pairs);
  pairWeight_ = LaplacianPairWeight<Dim>(p, settings_.correctedLaplacian);
  const bool correctedDivergence = settings_.correctedDivergence;
  const ConstFieldView divergenceTensor = correctedDivergence ? p.field(fields::gradientCorrection) : ConstFieldView{};
  // A moving wall's particles carry its acceleration a_b: (g - a_b) in the wall rows.
  const bool movingWalls = p.hasField(fields::wallAcceleration);
  const ConstFieldView wallAcceleration = movingWalls ? p.field(fields::wallAcceleration) : ConstFieldView{};

  const int n = particles.numOwned();
  rows_.assign(n, PressureRow::Surface);
  source_.assign(n, 0.0);
  boundaryInverseNorm_.assign(n, 0.0);
  hasPressureSums_ = pressureSums;
  coefficientSum_.assign(pressureSums ? n : 0, 0.0);
  pressureSum_.assign(pressureSums ? n : 0, 0.0);
  const double rho0 = settings_.referenceDensity;
  const double relaxation = settings_.densityRelaxation / (dt * dt);
  for (int i = 0; i < n; ++i) {
    if (kind_(i) == fluidKind) {
      if (isSurface(i)) continue;  // free surface: P = 0
      // div u*_i = sum_j V_j (u*_j - u*_i) . grad_i W_ij; wall and dummy particles hold the wall's velocity.
      // Corrected: sum_j V_j (u*_j - u*_i) . L_i grad_i W_ij = tr(L_i G_i), G_i = sum_j V_j (u*_j - u*_i) (x) grad_i
      // W_ij.
      double divergence = 0.0, sumA = 0.0, sumAP = 0.0;
      double G[Dim][Dim] = {};
      loop_->forEachPair(i, [&](int j, const double* rij, double r, double F) {
        if (correctedDivergence) {
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) G[a][b] += V[j] * (u(j, a) - u(i, a)) * rij[b] * F;
        } else {
          double dot = 0.0;
          for (int a = 0; a < Dim; ++a) dot += (u(j, a) - u(i, a)) * rij[a];
          divergence += V[j] * dot * F;
        }
        if (pressureSums) {  // the same for every row: the compiler unswitches it
          const double aij = coefficient(i, j, rij, r, F);
          sumA += aij;
          sumAP += aij * pressure(j);
        }
      });
      if (correctedDivergence) {
        double L[symmetricComponents<Dim>];
        loadPacked<Dim>(divergenceTensor, i, L);
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) divergence += L[packedIndex<Dim>(a, b)] * G[a][b];
      }
      if (pressureSums) {
        coefficientSum_[i] = sumA;
        pressureSum_[i] = sumAP;
      }
      rows_[i] = PressureRow::Fluid;
      source_[i] = rho0 / dt * divergence + relaxation * (rho0 - rho(i));  // seed eq. (13)
    } else {
      double norm = 0.0, hydrostatic = 0.0;
      Point<Dim> g = settings_.gravity;
      if (movingWalls)
        for (int a = 0; a < Dim; ++a) g[a] -= wallAcceleration(i, a);
      loop_->forEachValueAmong(i, IsFluid{kind_}, [&](int j, const double* rij, double, double W) {
        norm += W;
        double gr = 0.0;
        for (int a = 0; a < Dim; ++a) gr += g[a] * rij[a];
        hydrostatic += rho(j) * gr * W;
      });
      rows_[i] = PressureRow::Boundary;
      if (norm > 0.0) {
        boundaryInverseNorm_[i] = 1.0 / norm;
        source_[i] = hydrostatic / norm;
      }
    }
  }
  removeUnsolvableSource(particles);
}

template <int Dim>
void PressurePoisson<Dim>::release()
{
  rows_ = std::vector<PressureRow>();
  source_ = std::vector<double>();
  boundaryInverseNorm_ = std::vector<double>();
  coefficientSum_ = std::vector<double>();
  pressureSum_ = std::vector<double>();
  hasPressureSums_ = false;
  loop_.reset();
}

template <int Dim>
std::size_t PressurePoisson<Dim>::bytes() const
{
  const std::size_t values =
      source_.capacity() + boundaryInverseNorm_.capacity() + coefficientSum_.capacity() + pressureSum_.capacity();
  return rows_.capacity() * sizeof(PressureRow) + values * sizeof(double) + (loop_ ? sizeof(NeighborLoop<Dim>) : 0);
}

template <int Dim>
void PressurePoisson<Dim>::removeUnsolvableSource(const ParticleSet<Dim>& particles)
{
  int dirichlet = 0, dirichletAll = 0;
  for (PressureRow r : rows_) dirichlet += r != PressureRow::Fluid;
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, dirichlet, Teuchos::outArg(dirichletAll));
  hasDirichletRows_ = dirichletAll > 0;
  if (hasDirichletRows_) return;
  // Every row is a fluid row: sum_i m_i B_i = 0 is the condition for a solution.
  std::vector<double> masses(rows_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i) masses[i] = mass_(static_cast<int>(i));
  const double mean = reproducibleWeightedMean(*particles.comm(), source_, masses);
  for (double& b : source_) b -= mean;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(PressurePoisson)

}  // namespace nami
