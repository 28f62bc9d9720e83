#include "operators/KernelCorrection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "operators/ParticleVolume.hpp"

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);

/// Eigenvalues and unit eigenvectors (columns of Q) of a symmetric matrix A
/// by cyclic Jacobi rotations; A is overwritten.
template <int Dim>
void symmetricEigen(double (&A)[Dim][Dim], double (&Q)[Dim][Dim], double (&lambda)[Dim])
{
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) Q[a][b] = a == b ? 1.0 : 0.0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (int a = 0; a < Dim; ++a) {
      diag += A[a][a] * A[a][a];
      for (int b = a + 1; b < Dim; ++b) off += A[a][b] * A[a][b];
    }
    if (off <= 1e-30 * diag || off == 0.0) break;
    for (int p = 0; p < Dim; ++p)
      for (int q = p + 1; q < Dim; ++q) {
        if (A[p][q] == 0.0) continue;
        // The rotation in the (p, q) plane that zeroes A[p][q].
        const double theta = (A[q][q] - A[p][p]) / (2.0 * A[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < Dim; ++k) {
          const double akp = A[k][p], akq = A[k][q];
          A[k][p] = c * akp - s * akq;
          A[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < Dim; ++k) {
          const double apk = A[p][k], aqk = A[q][k];
          A[p][k] = c * apk - s * aqk;
          A[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < Dim; ++k) {
          const double qkp = Q[k][p], qkq = Q[k][q];
          Q[k][p] = c * qkp - s * qkq;
          Q[k][q] = s * qkp + c * qkq;
        }
      }
  }
  for (int a = 0; a < Dim; ++a) lambda[a] = A[a][a];
}
}  // namespace

template <int Dim>
bool invertWithEigenvalueFloor(const double* M, double floor, double* inverse)
{
  double A[Dim][Dim], Q[Dim][Dim], lambda[Dim];
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) A[a][b] = M[packedIndex<Dim>(a, b)];
  symmetricEigen<Dim>(A, Q, lambda);
  bool held = false;
  double inv[Dim];
  for (int k = 0; k < Dim; ++k) {
    held = held || lambda[k] < floor;
    inv[k] = 1.0 / std::max(lambda[k], floor);
  }
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) {
      double sum = 0.0;
      for (int k = 0; k < Dim; ++k) sum += Q[a][k] * inv[k] * Q[b][k];
      inverse[packedIndex<Dim>(a, b)] = sum;
    }
  return held;
}

template <int Dim>
KernelCorrectionReport computeKernelCorrection(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop,
                                               const KernelCorrectionSettings& settings, double eta2,
                                               double gradientMoment, double laplacianMoment)
{
  constexpr int size = symmetricComponents<Dim>;
  const bool gradient = settings.gradient || settings.divergence, laplacian = settings.laplacian;
  if (gradient) particles.addField(fields::gradientCorrection, size);
  if (laplacian) particles.addField(fields::laplacianCorrection, size);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ScratchArray volume = particleVolumes(std::as_const(particles));
  const FieldView gradientTensor = gradient ? particles.field(fields::gradientCorrection) : FieldView{};
  const FieldView laplacianTensor = laplacian ? particles.field(fields::laplacianCorrection) : FieldView{};
  const auto store = [](FieldView field, int i, const double* L) {
    for (int c = 0; c < size; ++c) field(i, c) = L[c];
  };
  const auto latticeValue = [](double moment, double* L) {
    for (int a = 0; a < Dim; ++a)
      for (int b = a; b < Dim; ++b) L[packedIndex<Dim>(a, b)] = a == b ? 1.0 / moment : 0.0;
  };
  double gradientLattice[size], laplacianLattice[size];
  latticeValue(gradientMoment, gradientLattice);
  latticeValue(laplacianMoment, laplacianLattice);
  KernelCorrectionReport report;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluidKind) {
      if (gradient) store(gradientTensor, i, gradientLattice);
      if (laplacian) store(laplacianTensor, i, laplacianLattice);
      continue;
    }
    double M[size] = {}, Mlap[size] = {};
    loop.forEachPair(i, [&](int j, const double* rij, double r, double F) {
      const double w = -volume[j] * F, wlap = w * r * r / (r * r + eta2);
      for (int a = 0; a < Dim; ++a)
        for (int b = a; b < Dim; ++b) {
          const double rr = rij[a] * rij[b];
          M[packedIndex<Dim>(a, b)] += w * rr;
          Mlap[packedIndex<Dim>(a, b)] += wlap * rr;
        }
    });
    ++report.fluidRows;
    bool held = false;
    double L[size];
    if (gradient) {
      held = invertWithEigenvalueFloor<Dim>(M, settings.smallestEigenvalue * gradientMoment, L) || held;
      store(gradientTensor, i, L);
    }
    if (laplacian) {
      held = invertWithEigenvalueFloor<Dim>(Mlap, settings.smallestEigenvalue * laplacianMoment, L) || held;
      store(laplacianTensor, i, L);
    }
    report.floored += held;
  }
  return report;
}

template bool invertWithEigenvalueFloor<2>(const double*, double, double*);
template bool invertWithEigenvalueFloor<3>(const double*, double, double*);
template KernelCorrectionReport computeKernelCorrection<2>(ParticleSet<2>&, const NeighborLoop<2>&,
                                                           const KernelCorrectionSettings&, double, double, double);
template KernelCorrectionReport computeKernelCorrection<3>(ParticleSet<3>&, const NeighborLoop<3>&,
                                                           const KernelCorrectionSettings&, double, double, double);

}  // namespace nami
