#pragma once
// The one loop every SPH operator is written in: for owned particle i, each
// neighbour j strictly inside the kernel support, with r_ij = x_i - x_j, its
// length, and F = (dW/dr)/r so that grad_i W_ij = r_ij F. Across a periodic
// face r_ij is the nearest image (core/PeriodicBox.hpp), chosen once per row.
//
//   forEachPair(i, [&](int j, const double* rij, double r, double F) { ... });
//   forEachPairAmong(i, [&](int j) { return kind(j) == fluid; }, visit);  // tests j before any geometry
//
// Given a current PairGeometry (operators/PairGeometry.hpp) the loop reads
// the stored r_ij, r and F of the row's pairs instead of forming them from
// the list: the same values, in the same order. A wall or dummy row there
// holds its fluid neighbours only: it serves a FluidNeighbours selection,
// and any other is formed from the list.
#include <cmath>
#include <type_traits>

#include "core/FieldView.hpp"
#include "core/Kernel.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/PairGeometry.hpp"

namespace nami {

template <int Dim>
class NeighborLoop {
 public:
  NeighborLoop(const NeighborList<Dim>& list, ConstFieldView position, const Kernel<Dim>& kernel,
               const PairGeometry<Dim>* pairs = nullptr)
      : list_(list),
        pairs_(pairs),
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
    if (storedRow<Select>(i)) {
      pairs_->forEachPair(i, [&](const auto& p) {
        if (select(p.j)) visit(p.j, static_cast<const double*>(p.rij), p.r, p.gradientFactor);
      });
      return;
    }
    const Kernel<Dim> kernel = kernel_;  // by value: its constants stay in registers over the row
    forEachNearby(i, select,
                  [&, kernel](int j, const double* rij, double r) { visit(j, rij, r, kernel.gradientFactor(r)); });
  }

  /// Like forEachPair, also passing W_ij.
  template <class Visit>
  void forEachPairWithValue(int i, Visit&& visit) const
  {
    const Kernel<Dim> kernel = kernel_;
    forEachPair(i, [&, kernel](int j, const double* rij, double r, double F) { visit(j, rij, r, F, kernel.value(r)); });
  }

  /// visit(j, r_ij, r, W_ij) for the neighbours j with select(j), without the gradient.
  template <class Select, class Visit>
  void forEachValueAmong(int i, Select&& select, Visit&& visit) const
  {
    const Kernel<Dim> kernel = kernel_;
    if (storedRow<Select>(i)) {
      pairs_->forEachPair(i, [&, kernel](const auto& p) {
        if (select(p.j)) visit(p.j, static_cast<const double*>(p.rij), p.r, kernel.value(p.r));
      });
      return;
    }
    forEachNearby(i, select, [&, kernel](int j, const double* rij, double r) { visit(j, rij, r, kernel.value(r)); });
  }

 private:
  bool stored() const { return pairs_ && pairs_->current(); }
  /// Whether the stored geometry serves row i for this selection: a wall or
  /// dummy row there holds its fluid neighbours only.
  template <class Select>
  bool storedRow(int i) const
  {
    return stored() && (std::is_same_v<std::decay_t<Select>, FluidNeighbours> || pairs_->holdsEveryNeighbour(i));
  }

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
  const PairGeometry<Dim>* pairs_;
  PeriodicBox<Dim> box_;
  bool periodic_;
  ConstFieldView x_;
  const Kernel<Dim>& kernel_;
  double support2_;
};

}  // namespace nami
