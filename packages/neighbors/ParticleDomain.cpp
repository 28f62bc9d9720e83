#include "neighbors/ParticleDomain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>

#include "core/FreedMemory.hpp"
#include "core/RawMpi.hpp"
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
  // The old rows and reference positions mean nothing once particles move:
  // freed first, they do not add to the migration's peak memory.
  list_.release();
  positionsAtRebuild_ = std::vector<double>();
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

namespace {
// The two largest of the squared displacements in and inout, into inout:
// commutative and associative, so MPI_Allreduce gives every rank the
// largest two over all ranks, the same at any rank count.
void largestTwo(void* in, void* inout, int* count, MPI_Datatype*)
{
  const double* a = static_cast<const double*>(in);
  double* b = static_cast<double*>(inout);
  for (int k = 0; k < *count; ++k, a += 2, b += 2) {
    const double first = std::max(a[0], b[0]);
    const double second = std::max(std::min(a[0], b[0]), std::max(a[1], b[1]));
    b[0] = first;
    b[1] = second;
  }
}

struct LargestTwoReduction {
  MPI_Datatype pair;
  MPI_Op op;
  LargestTwoReduction()
  {
    MPI_Type_contiguous(2, MPI_DOUBLE, &pair);
    MPI_Type_commit(&pair);
    MPI_Op_create(&largestTwo, 1, &op);
  }
};
}  // namespace

template <int Dim>
bool ParticleDomain<Dim>::needsRebuild() const
{
  if (settings_.skin <= 0.0 || positionsAtRebuild_.size() != static_cast<std::size_t>(particles_.numOwned()) * Dim)
    return true;
  const ConstFieldView x = particles_.field(fields::position);
  // A pair's distance changed by at most the sum of its two particles'
  // displacements, so the list (radius support + skin) still holds every
  // pair inside the support while the two largest displacements add up to
  // no more than the skin.
  constexpr double forced = std::numeric_limits<double>::infinity();
  double largest[2] = {0.0, 0.0};  // squared
  if (settings_.outflow) {
    const ConstFieldView kind = particles_.field(fields::kind);
    const OutflowPlane& plane = *settings_.outflow;
    for (int i = 0; i < particles_.numOwned(); ++i)
      if (kind(i) == static_cast<double>(ParticleKind::Fluid) && plane.beyond(x(i, plane.axis))) largest[0] = forced;
  }
  for (int i = 0; i < particles_.numOwned() && largest[0] != forced; ++i) {
    double d2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      const double d = x(i, a) - positionsAtRebuild_[i * Dim + a];
      d2 += d * d;
    }
    if (!(d2 == d2)) {  // NaN positions force a rebuild, which removes them
      largest[0] = forced;
    } else if (d2 > largest[1]) {
      largest[1] = std::min(d2, largest[0]);
      largest[0] = std::max(d2, largest[0]);
    }
  }
  static const LargestTwoReduction reduction;
  double all[2] = {0.0, 0.0};
  MPI_Allreduce(largest, all, 1, reduction.pair, reduction.op, rawMpiComm(*particles_.comm()));
  return !(std::sqrt(all[0]) + std::sqrt(all[1]) <= settings_.skin);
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
