#pragma once
// The one loop every SPH operator is written in: for owned particle i, each
// neighbour j strictly inside the kernel support, with r_ij = x_i - x_j, its
// length, and F = (dW/dr)/r so that grad_i W_ij = r_ij F. Across a periodic
// face r_ij is the nearest image (core/PeriodicBox.hpp), chosen once per row.
//
//   forEachPair(i, [&](int j, const double* rij, double r, double F) { ... });
//   forEachPairAmong(i, [&](int j) { return kind(j) == fluid; }, visit);  // tests j before any geometry
#include <cmath>

#include "core/FieldView.hpp"
#include "core/Kernel.hpp"
#include "neighbors/NeighborList.hpp"

namespace nami {

template <int Dim>
class NeighborLoop {
 public:
  NeighborLoop(const NeighborList<Dim>& list, ConstFieldView position, const Kernel<Dim>& kernel)
      : list_(list),
        box_(list.box()),
        periodic_(box_.any()),
        x_(position),
        kernel_(kernel),
        support2_(kernel.support() * kernel.support())
  {
  }

  const Kernel<Dim>& kernel() const { return kernel_; }

  template <class Visit>
  void forEachPair(int i, Visit&& visit) const
  {
    forEachPairAmong(i, EveryNeighbour{}, visit);
  }

  /// Like forEachPair, for the neighbours j with select(j) only; select runs
  /// before the distance, so rows whose neighbours are mostly skipped (a dummy
  /// particle among walls) cost little more than reading their indices.
  template <class Select, class Visit>
  void forEachPairAmong(int i, Select&& select, Visit&& visit) const
  {
    forEachNearby(i, select, [&](int j, const double* rij, double r) { visit(j, rij, r, kernel_.gradientFactor(r)); });
  }

  /// Like forEachPair, also passing W_ij.
  template <class Visit>
  void forEachPairWithValue(int i, Visit&& visit) const
  {
    forEachPair(i, [&](int j, const double* rij, double r, double F) { visit(j, rij, r, F, kernel_.value(r)); });
  }

  /// visit(j, r_ij, r, W_ij) for the neighbours j with select(j), without the gradient.
  template <class Select, class Visit>
  void forEachValueAmong(int i, Select&& select, Visit&& visit) const
  {
    forEachNearby(i, select, [&](int j, const double* rij, double r) { visit(j, rij, r, kernel_.value(r)); });
  }

 private:
  struct EveryNeighbour {
    constexpr bool operator()(int) const { return true; }
  };

  /// visit(j, r_ij, r) for each selected neighbour strictly inside the support.
  template <class Select, class Visit>
  void forEachNearby(int i, Select& select, const Visit& visit) const
  {
    // withDisplacement's choice, made once for the loop rather than per row.
    if (periodic_)
      forEachNearbyWith(i, NearestImage<Dim>{&box_}, select, visit);
    else
      forEachNearbyWith(i, OpenDisplacement{}, select, visit);
  }

  template <class Displacement, class Select, class Visit>
  void forEachNearbyWith(int i, Displacement displacement, Select& select, const Visit& visit) const
  {
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = x_(i, a);
    list_.forEachNeighbor(i, [&](int j) {
      if (!select(j)) return;
      double rij[Dim];
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        rij[a] = displacement(a, xi[a] - x_(j, a));
        r2 += rij[a] * rij[a];
      }
      if (r2 >= support2_) return;
      visit(j, static_cast<const double*>(rij), std::sqrt(r2));
    });
  }

  const NeighborList<Dim>& list_;
  PeriodicBox<Dim> box_;
  bool periodic_;
  ConstFieldView x_;
  const Kernel<Dim>& kernel_;
  double support2_;
};

}  // namespace nami
