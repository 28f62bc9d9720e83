#include "neighbors/ParticleDomain.hpp"

#include <algorithm>
#include <cmath>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>

#include "core/FreedMemory.hpp"
#include "core/ScratchArray.hpp"
#include "neighbors/RedistributionPlanner.hpp"

namespace nami {

template <int Dim>
ParticleDomain<Dim>::ParticleDomain(ParticleSet<Dim>& particles, const DomainSettings<Dim>& settings)
    : particles_(particles),
      settings_(settings),
      grid_(settings.lower, settings.upper, settings.support + settings.skin, settings.periodic)
{
}

template <int Dim>
void ParticleDomain<Dim>::repartition()
{
  Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: repartition"));
  // This rank's work by cell. Owned particles are sorted by cell after a
  // rebuild, so merging neighbours in the list leaves about one load a cell.
  std::vector<CellLoad<Dim>> loads;
  const ConstFieldView x = particles_.field(fields::position);
  const ConstFieldView kind = particles_.field(fields::kind);
  for (int i = 0; i < particles_.numOwned(); ++i) {
    Point<Dim> p;
    for (int a = 0; a < Dim; ++a) p[a] = x(i, a);
    if (!grid_.contains(p)) continue;
    const auto cell = grid_.cellOf(p);
    if (loads.empty() || loads.back().cell != cell) loads.push_back({cell, 0.0});
    loads.back().work += work(i, kind);
  }
  owner_ = partitionCells(settings_.method, grid_, loads, particles_.comm());
  ++counters_.repartitions;
}

template <int Dim>
void ParticleDomain<Dim>::wrapPositions()
{
  const PeriodicBox<Dim>& box = grid_.periodicBox();
  if (!box.any()) return;
  const FieldView x = particles_.field(fields::position);
  GlobalId wrapped = 0, wrappedAll = 0;
  for (int i = 0; i < particles_.numOwned(); ++i) {
    bool moved = false;
    for (int a = 0; a < Dim; ++a) {
      const double w = box.wrapped(a, x(i, a));
      moved = moved || (w != x(i, a) && !std::isnan(w));
      x(i, a) = w;
    }
    wrapped += moved;
  }
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_SUM, wrapped, Teuchos::outArg(wrappedAll));
  counters_.wrapped += wrappedAll;
}

template <int Dim>
void ParticleDomain<Dim>::migrate(const std::vector<GlobalId>& discard)
{
  auto result = [&] {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: rebuild: plan"));
    return planRedistribution(particles_, grid_, owner_, settings_.outflow, discard);
  }();
  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: rebuild: migrate + ghosts"));
    particles_.redistribute(result.plan);
  }
  releaseFreedMemory();
  lastRemoved_.insert(lastRemoved_.end(), result.removedIds.begin(), result.removedIds.end());
  lastDeleted_.insert(lastDeleted_.end(), result.deletedIds.begin(), result.deletedIds.end());
  const GlobalId mine[3] = {result.removedLocal, result.deletedLocal, result.discardedLocal};
  GlobalId all[3] = {0, 0, 0};
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_SUM, 3, mine, all);
  counters_.removed += all[0];
  counters_.deleted += all[1];
  counters_.discarded += all[2];
}

template <int Dim>
void ParticleDomain<Dim>::rebuild(std::vector<GlobalId> discard)
{
  wrapPositions();
  lastRemoved_.clear();
  lastDeleted_.clear();
  const bool first = owner_.empty();
  if (first) repartition();
  discard.insert(discard.end(), pending_.begin(), pending_.end());
  pending_.clear();
  std::sort(discard.begin(), discard.end());
  // The old rows and reference positions mean nothing once particles move,
  // and the passes' scratch is sized by the old counts: freed first, they do
  // not add to the migration's peak memory.
  list_.release();
  positionsAtRebuild_ = std::vector<double>();
  releaseScratchPool();
  migrate(discard);
  if (particles_.comm()->getSize() > 1) {
    // Hysteresis: against the balance the last partition reached, so that a
    // partition that cannot come within the threshold (cells too coarse for
    // the ranks) is not redone at every rebuild.
    const double now = imbalance();
    if (first) {
      achieved_ = now;
    } else if (now > settings_.imbalanceThreshold * std::max(1.0, achieved_)) {
      repartition();
      migrate();
      achieved_ = imbalance();
    }
  }
  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: rebuild: neighbour list"));
    list_.build(particles_, grid_, settings_.support + settings_.skin, settings_.neighborStorage);
  }
  releaseFreedMemory();

  const ConstFieldView x = particles_.field(fields::position);
  positionsAtRebuild_.resize(static_cast<std::size_t>(particles_.numOwned()) * Dim);
  for (int i = 0; i < particles_.numOwned(); ++i)
    for (int a = 0; a < Dim; ++a) positionsAtRebuild_[i * Dim + a] = x(i, a);
  ++counters_.rebuilds;
}

template <int Dim>
bool ParticleDomain<Dim>::needsRebuild() const
{
  if (settings_.skin <= 0.0 || positionsAtRebuild_.size() != static_cast<std::size_t>(particles_.numOwned()) * Dim)
    return true;
  const ConstFieldView x = particles_.field(fields::position);
  const double limit2 = 0.25 * settings_.skin * settings_.skin;
  int moved = 0;
  if (settings_.outflow) {
    const ConstFieldView kind = particles_.field(fields::kind);
    const OutflowPlane& plane = *settings_.outflow;
    for (int i = 0; i < particles_.numOwned() && !moved; ++i)
      moved = kind(i) == static_cast<double>(ParticleKind::Fluid) && plane.beyond(x(i, plane.axis));
  }
  for (int i = 0; i < particles_.numOwned() && !moved; ++i) {
    double d2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      const double d = x(i, a) - positionsAtRebuild_[i * Dim + a];
      d2 += d * d;
    }
    moved = !(d2 <= limit2);  // NaN positions force a rebuild, which removes them
  }
  int any = 0;
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_MAX, moved, Teuchos::outArg(any));
  return any != 0;
}

template <int Dim>
double ParticleDomain<Dim>::work(int i, ConstFieldView kind) const
{
  return kind(i) == static_cast<double>(ParticleKind::Fluid) ? 1.0 : settings_.boundaryWeight;
}

template <int Dim>
double ParticleDomain<Dim>::imbalance() const
{
  const ConstFieldView kind = particles_.field(fields::kind);
  double mine = 0.0;
  for (int i = 0; i < particles_.numOwned(); ++i) mine += work(i, kind);
  double largest = 0.0, total = 0.0;
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_MAX, mine, Teuchos::outArg(largest));
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(total));
  if (total == 0.0) return 1.0;
  return largest * particles_.comm()->getSize() / total;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(ParticleDomain)

}  // namespace nami
