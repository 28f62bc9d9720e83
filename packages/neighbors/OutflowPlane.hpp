#pragma once
// An outflow plane: a fluid particle on its far side (side * (x_axis -
// position) > 0) leaves the run. ParticleDomain deletes such particles at its
// next rebuild, which it asks for as soon as one has crossed, and counts them
// apart from those that left the domain box. Wall and dummy particles beyond
// the plane stay: a tank's far wall may stand behind it.
namespace nami {

struct OutflowPlane {
  int axis = 0;
  double position = 0.0;
  int side = 1;  ///< +1: particles above the position are deleted; -1: below

  bool beyond(double coordinate) const { return side * (coordinate - position) > 0.0; }
};

}  // namespace nami
