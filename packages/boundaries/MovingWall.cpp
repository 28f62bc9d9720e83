#include "boundaries/MovingWall.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include <Teuchos_CommHelpers.hpp>

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
}  // namespace

template <int Dim>
MovingWall<Dim>::MovingWall(MovingWallSettings<Dim> settings) : settings_(std::move(settings))
{
}

template <int Dim>
GlobalId MovingWall<Dim>::mark(ParticleSet<Dim>& particles) const
{
  particles.addField(fields::movingWall);
  particles.addField(fields::restPosition, Dim);
  particles.addField(fields::wallAcceleration, Dim);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const FieldView moving = particles.field(fields::movingWall);
  const FieldView rest = particles.field(fields::restPosition);
  GlobalId mine = 0, all = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    bool inside = kind(i) != fluidKind;
    for (int a = 0; a < Dim && inside; ++a) inside = x(i, a) >= settings_.lower[a] && x(i, a) <= settings_.upper[a];
    moving(i) = inside ? 1.0 : 0.0;
    for (int a = 0; a < Dim; ++a) rest(i, a) = x(i, a);
    mine += inside;
  }
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(all));
  return all;
}

template <int Dim>
std::pair<Point<Dim>, Point<Dim>> MovingWall<Dim>::sweptBox(const ParticleSet<Dim>& particles) const
{
  const ConstFieldView moving = particles.field(fields::movingWall);
  const ConstFieldView rest = particles.field(fields::restPosition);
  const auto [least, largest] = settings_.motion->range();
  // Per axis: -min and max, so that one MAX reduction gives both.
  double mine[2 * Dim], all[2 * Dim];
  for (int a = 0; a < 2 * Dim; ++a) mine[a] = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (moving(i) == 0.0) continue;
    for (int a = 0; a < Dim; ++a) {
      const double e = settings_.direction[a];
      const double lo = rest(i, a) + std::min(least * e, largest * e);
      const double hi = rest(i, a) + std::max(least * e, largest * e);
      mine[a] = std::max(mine[a], -lo);
      mine[Dim + a] = std::max(mine[Dim + a], hi);
    }
  }
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_MAX, 2 * Dim, mine, all);
  std::pair<Point<Dim>, Point<Dim>> box;
  for (int a = 0; a < Dim; ++a) {
    box.first[a] = -all[a];
    box.second[a] = all[Dim + a];
  }
  return box;
}

namespace {
template <int Dim>
void setWallVelocity(ParticleSet<Dim>& particles, const Point<Dim>& direction, double v, double dv)
{
  const ConstFieldView moving = std::as_const(particles).field(fields::movingWall);
  const FieldView u = particles.field(fields::velocity);
  const FieldView acceleration = particles.field(fields::wallAcceleration);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (moving(i) == 0.0) continue;
    for (int a = 0; a < Dim; ++a) {
      u(i, a) = v * direction[a];
      acceleration(i, a) = dv * direction[a];
    }
  }
}
}  // namespace

template <int Dim>
void MovingWall<Dim>::setStepKinematics(ParticleSet<Dim>& particles, double t0, double t1) const
{
  const WallMotion& m = *settings_.motion;
  setWallVelocity<Dim>(particles, settings_.direction, (m.displacement(t1) - m.displacement(t0)) / (t1 - t0),
                       m.acceleration(0.5 * (t0 + t1)));
}

template <int Dim>
void MovingWall<Dim>::setKinematics(ParticleSet<Dim>& particles, double t) const
{
  setWallVelocity<Dim>(particles, settings_.direction, settings_.motion->velocity(t),
                       settings_.motion->acceleration(t));
}

template <int Dim>
void MovingWall<Dim>::moveTo(ParticleSet<Dim>& particles, double t) const
{
  const ConstFieldView moving = std::as_const(particles).field(fields::movingWall);
  const ConstFieldView rest = std::as_const(particles).field(fields::restPosition);
  const FieldView x = particles.field(fields::position);
  const double X = settings_.motion->displacement(t);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (moving(i) == 0.0) continue;
    for (int a = 0; a < Dim; ++a) x(i, a) = rest(i, a) + X * settings_.direction[a];
  }
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(MovingWall)

}  // namespace nami
