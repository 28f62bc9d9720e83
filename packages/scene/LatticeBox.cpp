#include "scene/LatticeBox.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nami {

template <int Dim>
LatticeBox<Dim>::LatticeBox(const Point<Dim>& lower, const Point<Dim>& upper, double spacing, ParticleKind kind)
    : lower_(lower), spacing_(spacing), kind_(kind), count_(1)
{
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice box: spacing must be > 0");
  for (int a = 0; a < Dim; ++a) {
    const double cells = std::round((upper[a] - lower[a]) / spacing);
    if (!(cells >= 1.0))
      throw std::invalid_argument("lattice box: extent on axis " + std::to_string(a) +
                                  " holds no particle at spacing " + std::to_string(spacing));
    shape_[a] = static_cast<GlobalId>(cells);
    count_ *= shape_[a];
  }
}

template <int Dim>
Point<Dim> LatticeBox<Dim>::position(GlobalId k) const
{
  Point<Dim> x;
  for (int a = 0; a < Dim; ++a) {
    x[a] = lower_[a] + (static_cast<double>(k % shape_[a]) + 0.5) * spacing_;
    k /= shape_[a];
  }
  return x;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(LatticeBox)

}  // namespace nami
