#pragma once
// Particles on a Cartesian lattice filling an axis-aligned box: the building
// block of tanks, water columns and walls. Particle k of the box sits at
// lower + (index(k) + 1/2) * spacing, so boxes of the same spacing tile
// without overlaps or gaps.
#include "core/Dimension.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

template <int Dim>
class LatticeBox {
 public:
  /// Cells per axis are round(extent / spacing); the box must hold at least one.
  LatticeBox(const Point<Dim>& lower, const Point<Dim>& upper, double spacing, ParticleKind kind);

  GlobalId count() const { return count_; }
  ParticleKind kind() const { return kind_; }
  double spacing() const { return spacing_; }
  Point<Dim> position(GlobalId k) const;

 private:
  Point<Dim> lower_;
  std::array<GlobalId, Dim> shape_;
  double spacing_;
  ParticleKind kind_;
  GlobalId count_;
};

}  // namespace nami
