#pragma once
// The walls of an open-topped rectangular tank as lattice boxes: the floor
// and the side walls, `layers` particles thick, wrapped around the inner box
// [lower, upper]. The layer touching the fluid is of kind Wall, the deeper
// ones Dummy; the vertical axis is the last one.
#include <vector>

#include "scene/LatticeBox.hpp"

namespace nami {

template <int Dim>
void appendTankWalls(std::vector<LatticeBox<Dim>>& boxes, const Point<Dim>& lower, const Point<Dim>& upper, int layers,
                     double dx);

/// A solid box (an obstacle standing in the flow): its outer layer of kind
/// Wall, its inside Dummy.
template <int Dim>
void appendSolidBox(std::vector<LatticeBox<Dim>>& boxes, const Point<Dim>& lower, const Point<Dim>& upper, double dx);

}  // namespace nami
