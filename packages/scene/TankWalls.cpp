#include "scene/TankWalls.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

namespace {
// A slab along `axis` from `inner` outwards (direction +1 or -1), split into
// the first layer (Wall) and the rest (Dummy).
template <int Dim>
void appendSlab(std::vector<LatticeBox<Dim>>& boxes, Point<Dim> lo, Point<Dim> hi, int axis, double inner,
                int direction, int layers, double dx)
{
  auto place = [&](double from, double to, ParticleKind kind) {
    lo[axis] = std::min(from, to);
    hi[axis] = std::max(from, to);
    boxes.emplace_back(lo, hi, dx, kind);
  };
  place(inner, inner + direction * dx, ParticleKind::Wall);
  if (layers > 1) place(inner + direction * dx, inner + direction * layers * dx, ParticleKind::Dummy);
}
}  // namespace

template <int Dim>
void appendTankWalls(std::vector<LatticeBox<Dim>>& boxes, const Point<Dim>& lower, const Point<Dim>& upper, int layers,
                     double dx)
{
  constexpr int up = Dim - 1;
  const double t = layers * dx;
  Point<Dim> lo = lower, hi = upper;
  for (int a = 0; a < up; ++a) {
    lo[a] = lower[a] - t;
    hi[a] = upper[a] + t;
  }
  appendSlab<Dim>(boxes, lo, hi, up, lower[up], -1, layers, dx);  // floor, under the whole footprint
  for (int a = 0; a < up; ++a) {
    // Side walls from the floor to the rim; along earlier axes they stop at
    // the inner box so that corners belong to exactly one wall.
    Point<Dim> slo = lower, shi = upper;
    for (int b = a + 1; b < up; ++b) {
      slo[b] = lower[b] - t;
      shi[b] = upper[b] + t;
    }
    appendSlab<Dim>(boxes, slo, shi, a, lower[a], -1, layers, dx);
    appendSlab<Dim>(boxes, slo, shi, a, upper[a], +1, layers, dx);
  }
}

template <int Dim>
void appendSolidBox(std::vector<LatticeBox<Dim>>& boxes, const Point<Dim>& lower, const Point<Dim>& requestedUpper,
                    double dx)
{
  // A Dummy core inside a one-particle Wall shell. The extent is snapped to a
  // whole number of spacings so that shell and core tile without overlap.
  Point<Dim> upper = lower;
  for (int a = 0; a < Dim; ++a) upper[a] += std::max(1.0, std::round((requestedUpper[a] - lower[a]) / dx)) * dx;
  Point<Dim> innerLo = lower, innerHi = upper;
  bool hasInside = true;
  for (int a = 0; a < Dim; ++a) {
    innerLo[a] += dx;
    innerHi[a] -= dx;
    hasInside = hasInside && innerHi[a] - innerLo[a] >= 0.5 * dx;
  }
  if (!hasInside) {
    boxes.emplace_back(lower, upper, dx, ParticleKind::Wall);
    return;
  }
  boxes.emplace_back(innerLo, innerHi, dx, ParticleKind::Dummy);
  // The shell: two slabs per axis, each spanning the inner range of earlier axes.
  for (int a = 0; a < Dim; ++a) {
    Point<Dim> lo = lower, hi = upper;
    for (int b = 0; b < a; ++b) {
      lo[b] = innerLo[b];
      hi[b] = innerHi[b];
    }
    Point<Dim> l1 = lo, h1 = hi, l2 = lo, h2 = hi;
    h1[a] = lower[a] + dx;
    l2[a] = upper[a] - dx;
    boxes.emplace_back(l1, h1, dx, ParticleKind::Wall);
    boxes.emplace_back(l2, h2, dx, ParticleKind::Wall);
  }
}

template void appendTankWalls<2>(std::vector<LatticeBox<2>>&, const Point<2>&, const Point<2>&, int, double);
template void appendTankWalls<3>(std::vector<LatticeBox<3>>&, const Point<3>&, const Point<3>&, int, double);
template void appendSolidBox<2>(std::vector<LatticeBox<2>>&, const Point<2>&, const Point<2>&, double);
template void appendSolidBox<3>(std::vector<LatticeBox<3>>&, const Point<3>&, const Point<3>&, double);

}  // namespace nami
