#pragma once
// SPH smoothing kernels W(r, h) with compact support, normalised so that
// their integral over R^Dim is 1. Evaluated inline: they sit in every
// neighbour loop.
//
//   cubic spline   Monaghan & Lattanzio (1985), support 2h
//   Wendland C2    Wendland (1995), Dehnen & Aly (2012) form, support 2h
//   quintic spline Morris, Fox & Zhu (1997), support 3h
#include <string>
#include <vector>

namespace nami {

enum class KernelType { CubicSpline, WendlandC2, QuinticSpline };

/// Names used in the input ("Cubic Spline", "Wendland C2", "Quintic Spline").
const std::vector<std::string>& kernelTypeNames();
KernelType kernelTypeFromName(const std::string& name);
const std::string& kernelTypeName(KernelType type);

template <int Dim>
class Kernel {
 public:
  Kernel(KernelType type, double smoothingLength);

  KernelType type() const { return type_; }
  double smoothingLength() const { return h_; }
  /// Radius beyond which W and its gradient vanish.
  double support() const { return supportRatio_ * h_; }

  /// W(r, h).
  double value(double r) const { return sigma_ * shape(r * invH_); }

  /// F(r) = (dW/dr) / r, so that grad_i W(x_i - x_j) = (x_i - x_j) F(|x_i - x_j|).
  /// Finite at r = 0 (its limit), zero beyond the support.
  double gradientFactor(double r) const { return gradientSigma_ * shapeDerivativeOverQ(r * invH_); }

 private:
  double shape(double q) const
  {
    switch (type_) {
      case KernelType::CubicSpline:
        if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
        if (q < 2.0) return 0.25 * cube(2.0 - q);
        return 0.0;
      case KernelType::WendlandC2:
        if (q < 2.0) return square(square(1.0 - 0.5 * q)) * (2.0 * q + 1.0);
        return 0.0;
      case KernelType::QuinticSpline: {
        double w = 0.0;
        if (q < 3.0) w += fifth(3.0 - q);
        if (q < 2.0) w -= 6.0 * fifth(2.0 - q);
        if (q < 1.0) w += 15.0 * fifth(1.0 - q);
        return w;
      }
    }
    return 0.0;
  }

  // (d shape / dq) / q, continuous at q = 0.
  double shapeDerivativeOverQ(double q) const
  {
    switch (type_) {
      case KernelType::CubicSpline:
        if (q < 1.0) return -3.0 + 2.25 * q;
        if (q < 2.0) return -0.75 * square(2.0 - q) / q;
        return 0.0;
      case KernelType::WendlandC2:
        if (q < 2.0) return -5.0 * cube(1.0 - 0.5 * q);
        return 0.0;
      case KernelType::QuinticSpline: {
        if (q <= 0.0) return -120.0;
        double d = 0.0;
        if (q < 3.0) d -= 5.0 * square(square(3.0 - q));
        if (q < 2.0) d += 30.0 * square(square(2.0 - q));
        if (q < 1.0) d -= 75.0 * square(square(1.0 - q));
        return d / q;
      }
    }
    return 0.0;
  }

  static double square(double x) { return x * x; }
  static double cube(double x) { return x * x * x; }
  static double fifth(double x) { return square(square(x)) * x; }

  KernelType type_;
  double h_;
  double invH_;
  double sigma_;          // normalisation sigma_Dim / h^Dim
  double gradientSigma_;  // the gradient factor's prefactor sigma_ / h^2, formed as (sigma_ invH_) invH_
  double supportRatio_;
};

/// sum_k dx^Dim W(|x_k|) over the points x_k of an infinite square (cubic)
/// lattice of spacing dx through the origin: the summation density of a
/// lattice particle in units of m / dx^Dim. Not exactly 1 (1.0105 for
/// Wendland C2 at h = 1.3 dx in 2D), so scenes scale particle masses by it
/// to make the rest state have exactly the reference density.
template <int Dim>
double latticeSum(const Kernel<Dim>& kernel, double dx);

/// sum_k dx^Dim (-x_k,0^2) F(|x_k|) / latticeSum over the same lattice: what
/// the SPH gradient sum_j V_j (f_j - f_i) grad_i W_ij returns for f = x_0 on a
/// lattice of particles at the reference density. 1 for the exact kernel
/// integral; 0.992 for Wendland C2 at h = 1.5 dx in 2D, 0.964 at 1.3 dx.
template <int Dim>
double latticeGradientMoment(const Kernel<Dim>& kernel, double dx);

/// The same moment with the Laplacian's weight |x_k|^2 / (|x_k|^2 + eta2):
/// what the Morris Laplacian sum_j V_j 2 F_ij r_ij^2/(r_ij^2 + eta2) (f_i - f_j)
/// returns for f = x_0^2 / 2 on the lattice (operators/KernelCorrection.hpp).
template <int Dim>
double latticeLaplacianMoment(const Kernel<Dim>& kernel, double dx, double eta2);

}  // namespace nami
