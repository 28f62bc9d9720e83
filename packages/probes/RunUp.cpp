#include "probes/RunUp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Teuchos_Comm.hpp>

#include "probes/ProbeContributions.hpp"

namespace nami {

namespace {
constexpr double contactRadius = 1.5;  // in dx
constexpr double clusterRadius = 2.5;  // in dx
constexpr int clusterNeighbours = 2;

// Whether reading (e, s) beats (e0, s0): higher, or as high and farther along the transect (shoreward).
bool higher(double e, double s, double e0, double s0)
{
  return e > e0 || (e == e0 && s > s0);
}

// The position along a 3D transect (distance from its start) of a horizontal
// point, or NaN when the point lies farther than the half-width from the segment.
template <int Dim>
double alongTransect(const RunUpTransect<Dim>& t, const double* x)
{
  if constexpr (Dim == 2) {
    return x[0];
  } else {
    const double ex = t.end[0] - t.start[0], ey = t.end[1] - t.start[1];
    const double length = std::sqrt(ex * ex + ey * ey);
    const double px = x[0] - t.start[0], py = x[1] - t.start[1];
    const double along = (px * ex + py * ey) / length;
    const double clamped = std::min(std::max(along, 0.0), length);
    const double dx = px - clamped * ex / length, dy = py - clamped * ey / length;
    if (dx * dx + dy * dy > t.halfWidth * t.halfWidth) return std::numeric_limits<double>::quiet_NaN();
    return along;
  }
}
}  // namespace

template <int Dim>
RunUp<Dim>::RunUp(std::vector<RunUpTransect<Dim>> transects, double dx) : transects_(std::move(transects)), dx_(dx)
{
  if constexpr (Dim == 2) {
    if (!transects_.empty()) throw std::invalid_argument("run-up: transects are for 3D runs; a 2D run has one");
    transects_.push_back(RunUpTransect<Dim>{"shore", {}, {}, 0.0});
  } else {
    if (transects_.empty()) throw std::invalid_argument("run-up: a 3D run needs at least one transect");
    for (const auto& t : transects_) {
      const double ex = t.end[0] - t.start[0], ey = t.end[1] - t.start[1];
      if (!(ex * ex + ey * ey > 0.0) || !(t.halfWidth > 0.0))
        throw std::invalid_argument("run-up transect \"" + t.name +
                                    "\": needs two distinct end points and a "
                                    "half-width > 0");
    }
    // Each transect's strip, cut into pieces no longer than a cell, as boxes
    // on cells twice the widest half-width (a piece covers at most 3 x 3).
    double widest = 0.0;
    for (const auto& t : transects_) widest = std::max(widest, t.halfWidth);
    const double cell = 2.0 * widest;
    std::vector<typename ProbeLocator<Dim - 1>::Box> boxes;
    for (int k = 0; k < static_cast<int>(transects_.size()); ++k) {
      const auto& t = transects_[k];
      const double length = std::hypot(t.end[0] - t.start[0], t.end[1] - t.start[1]);
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / cell)));
      for (int p = 0; p < pieces; ++p) {
        typename ProbeLocator<Dim - 1>::Box b{k, {}, {}};
        for (int a = 0; a < 2; ++a) {
          const double from = t.start[a] + (t.end[a] - t.start[a]) * p / pieces;
          const double to = p + 1 == pieces ? t.end[a] : t.start[a] + (t.end[a] - t.start[a]) * (p + 1) / pieces;
          b.lower[a] = std::min(from, to) - t.halfWidth;
          b.upper[a] = std::max(from, to) + t.halfWidth;
        }
        boxes.push_back(b);
      }
    }
    locator_ = std::make_unique<const ProbeLocator<Dim - 1>>(boxes, cell);
  }
}

template <int Dim>
std::vector<std::string> RunUp<Dim>::names() const
{
  std::vector<std::string> out;
  for (const auto& t : transects_) out.push_back(t.name);
  return out;
}

template <int Dim>
std::vector<RunUpReading> RunUp<Dim>::measure(const ParticleSet<Dim>& particles,
                                              const NeighborList<Dim>& neighbors) const
{
  if (neighbors.radius() < clusterRadius * dx_)
    throw std::logic_error("run-up: the neighbour list's radius is below 2.5 particle spacings");
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);
  constexpr double fluid = static_cast<double>(ParticleKind::Fluid), wall = static_cast<double>(ParticleKind::Wall);
  const double contact2 = contactRadius * contactRadius * dx_ * dx_;
  const double cluster2 = clusterRadius * clusterRadius * dx_ * dx_;
  const int numTransects = static_cast<int>(transects_.size());
  constexpr double none = -std::numeric_limits<double>::infinity();

  // This rank's best particle per transect: (elevation, shoreline) and its ID.
  std::vector<double> best(numTransects, none), where(numTransects, 0.0);
  std::vector<GlobalId> bestId(numTransects, 0);
  std::vector<std::pair<int, double>> on;  // the transects a particle lies on, and where along them
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluid) continue;
    double horizontal[Dim - 1];
    for (int a = 0; a < Dim - 1; ++a) horizontal[a] = x(i, a);
    on.clear();
    if constexpr (Dim == 2) {
      on.emplace_back(0, alongTransect<Dim>(transects_[0], horizontal));
    } else {
      locator_->forEachCandidate(horizontal, [&](int t) {
        const double along = alongTransect<Dim>(transects_[t], horizontal);
        if (!std::isnan(along)) on.emplace_back(t, along);
      });
    }
    if (on.empty()) continue;
    bool touches = false;
    int cluster = 0;
    neighbors.forEachNeighbor(i, [&](int j) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) r2 += (x(i, a) - x(j, a)) * (x(i, a) - x(j, a));
      touches = touches || (kind(j) == wall && r2 <= contact2);
      cluster += kind(j) == fluid && r2 <= cluster2;
    });
    if (!touches || cluster < clusterNeighbours) continue;
    const double elevation = x(i, Dim - 1) + 0.5 * dx_;
    for (const auto& [t, along] : on) {
      const GlobalId id = particles.id(i);
      if (higher(elevation, along, best[t], where[t]) ||
          (elevation == best[t] && along == where[t] && id < bestId[t])) {
        best[t] = elevation;
        where[t] = along;
        bestId[t] = id;
      }
    }
  }
  ProbeContributions candidates(2);
  for (int t = 0; t < numTransects; ++t)
    if (best[t] > none) {
      const double record[2] = {best[t], where[t]};
      candidates.add(t, bestId[t], record);
    }
  candidates.gatherToRoot(*particles.comm());
  std::vector<double> flat(2 * numTransects, std::numeric_limits<double>::quiet_NaN());
  if (particles.comm()->getRank() == 0)
    for (int t = 0; t < numTransects; ++t)
      for (int k = candidates.begin(t); k < candidates.end(t); ++k)  // sorted by ID: the smallest ID of a full tie wins
        if (std::isnan(flat[2 * t]) ||
            higher(candidates.values(k)[0], candidates.values(k)[1], flat[2 * t], flat[2 * t + 1])) {
          flat[2 * t] = candidates.values(k)[0];
          flat[2 * t + 1] = candidates.values(k)[1];
        }
  broadcastFromRoot(*particles.comm(), flat);
  std::vector<RunUpReading> readings(numTransects);
  for (int t = 0; t < numTransects; ++t) readings[t] = {flat[2 * t], flat[2 * t + 1]};
  return readings;
}

template struct RunUpTransect<2>;
template struct RunUpTransect<3>;
NAMI_INSTANTIATE_FOR_DIMENSIONS(RunUp)

}  // namespace nami
