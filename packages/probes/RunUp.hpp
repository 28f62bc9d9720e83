#pragma once
// Run-up: the highest elevation that water in contact with the bed reaches,
// and where (the shoreline), as a tsunami run-up survey measures it. The
// vertical axis is the last one.
//
// A fluid particle i counts when it is *wet on the bed*:
//   - bed contact: a wall particle lies within 1.5 dx of it (at rest, fluid
//     next to a wall has its nearest wall particles at dx and, diagonally, at
//     sqrt(2) dx < 1.5 dx);
//   - not a splashed droplet: at least 2 other fluid particles lie within
//     2.5 dx. The tip of a swash sheet one particle thick still has its two
//     neighbours behind it (at dx and 2 dx); a lone droplet, or a pair, on the
//     bed has fewer and does not count.
// Its elevation is the top of its volume, z_i + dx/2: for still water the
// top row of particles lies dx/2 below the surface, so on a beach the
// reading is the still-water level within dx. The run-up of a transect is the
// highest elevation of its wet-on-bed particles; the shoreline is where that
// particle stands: its x in 2D (one transect, the whole domain), in 3D its
// distance from the transect's start along it, for the particles within the
// transect's half-width of the segment (horizontal distance). Of equally high
// particles the one farthest along the transect wins (in 2D: the largest x),
// then the smaller ID. NaN when no particle counts.
//
// The counts are integers over the neighbour list (whose rows do not depend
// on the rank count) and the result is a maximum, so the reading is
// identical to the bit at any rank count. Needs current ghost positions and
// a list of radius >= 2.5 dx; periodic axes are not taken into account.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"
#include "probes/ProbeLocator.hpp"

namespace nami {

template <int Dim>
struct RunUpTransect {
  std::string name;
  std::array<double, Dim - 1> start{};  ///< 3D: horizontal end points of the segment, from the sea to the shore
  std::array<double, Dim - 1> end{};
  double halfWidth = 0.0;
};

struct RunUpReading {
  double elevation = 0.0;  ///< m
  double shoreline = 0.0;  ///< m: 2D x, 3D distance along the transect
};

template <int Dim>
class RunUp {
 public:
  /// 2D: no transects (the whole domain is one, named "shore"); 3D: at least
  /// one, each of positive length and half-width. Throws std::invalid_argument otherwise.
  RunUp(std::vector<RunUpTransect<Dim>> transects, double dx);

  std::vector<std::string> names() const;
  /// One reading per transect, the same on every rank (collective).
  std::vector<RunUpReading> measure(const ParticleSet<Dim>& particles, const NeighborList<Dim>& neighbors) const;

 private:
  std::vector<RunUpTransect<Dim>> transects_;
  double dx_;
  std::unique_ptr<const ProbeLocator<Dim - 1>> locator_;  ///< 3D: the transects' strips
};

}  // namespace nami
