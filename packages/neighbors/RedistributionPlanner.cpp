#include "neighbors/RedistributionPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Teuchos_Comm.hpp>

#include "core/RawMpi.hpp"

namespace nami {

namespace {
// One particle sent to one rank: its new owner decides whether the receiver
// stores it as owned (owner == receiver) or as a ghost.
struct Record {
  GlobalId id;
  std::uint64_t cellKey;
  int owner;
  int source;
};

// Sends outgoing[r] to rank r for every r but this one (its own records
// stay where they are, most of them) and returns what the others sent here.
// Counted in records (an MPI type of sizeof(Record) bytes), so that a rank
// may send and receive up to 2^31 - 1 of them; more is an error, not a
// wrapped count.
std::vector<Record> exchangeRecords(std::vector<std::vector<Record>>& outgoing, int me, MPI_Comm comm)
{
  const int size = static_cast<int>(outgoing.size());
  const auto checked = [](long long n) {
    if (n > std::numeric_limits<int>::max())
      throw std::overflow_error("rebuild plan: more than 2^31 - 1 particle records to exchange on one rank");
    return static_cast<int>(n);
  };
  std::vector<int> sendCounts(size), recvCounts(size), sendOffsets(size + 1, 0), recvOffsets(size + 1, 0);
  for (int r = 0; r < size; ++r) sendCounts[r] = r == me ? 0 : checked(static_cast<long long>(outgoing[r].size()));
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) {
    sendOffsets[r + 1] = checked(static_cast<long long>(sendOffsets[r]) + sendCounts[r]);
    recvOffsets[r + 1] = checked(static_cast<long long>(recvOffsets[r]) + recvCounts[r]);
  }
  std::vector<Record> send(sendOffsets[size]);
  for (int r = 0; r < size; ++r)
    if (r != me) {
      std::copy(outgoing[r].begin(), outgoing[r].end(), send.begin() + sendOffsets[r]);
      outgoing[r] = std::vector<Record>();
    }
  std::vector<Record> received(recvOffsets[size]);
  MPI_Datatype recordType;
  MPI_Type_contiguous(static_cast<int>(sizeof(Record)), MPI_BYTE, &recordType);
  MPI_Type_commit(&recordType);
  MPI_Alltoallv(send.data(), sendCounts.data(), sendOffsets.data(), recordType, received.data(), recvCounts.data(),
                recvOffsets.data(), recordType, comm);
  MPI_Type_free(&recordType);
  return received;
}
}  // namespace

template <int Dim>
RedistributionResult<Dim> planRedistribution(const ParticleSet<Dim>& particles, const CellGrid<Dim>& grid,
                                             const CellOwnership<Dim>& cellOwner,
                                             const std::optional<OutflowPlane>& outflow,
                                             const std::vector<GlobalId>& discard)
{
  const auto& comm = *particles.comm();
  const int me = comm.getRank();
  const int size = comm.getSize();
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);

  RedistributionResult<Dim> result;
  std::vector<std::vector<Record>> outgoing(size);
  // The records this rank keeps: those it owns next, and the ghosts it
  // holds next. Most particles stay: room for them all, so that the largest
  // list is not grown by doubling.
  std::vector<Record> owned, ghosts;
  owned.reserve(static_cast<std::size_t>(particles.numOwned()) + particles.numOwned() / 16);
  // Owned particles are stored by cell since the last rebuild, and most are
  // still in the cell they were in: a cell's key, owner and ghost ranks are
  // found once for the run of particles in it.
  typename CellGrid<Dim>::Index lastCell{};
  bool haveCell = false;
  std::uint64_t key = 0;
  int owner = -1;
  std::vector<int> ghostRanks;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (!discard.empty() && std::binary_search(discard.begin(), discard.end(), particles.id(i))) {
      ++result.discardedLocal;
      continue;
    }
    Point<Dim> p;
    for (int a = 0; a < Dim; ++a) p[a] = x(i, a);
    if (!grid.contains(p)) {  // also catches NaN coordinates
      ++result.removedLocal;
      result.removedIds.push_back(particles.id(i));
      continue;
    }
    if (outflow && kind(i) == static_cast<double>(ParticleKind::Fluid) && outflow->beyond(p[outflow->axis])) {
      ++result.deletedLocal;
      result.deletedIds.push_back(particles.id(i));
      continue;
    }
    const auto cell = grid.cellOf(p);
    if (!haveCell || cell != lastCell) {
      haveCell = true;
      lastCell = cell;
      key = grid.mortonKey(cell);
      owner = cellOwner.ownerOf(cell);
      ghostRanks.clear();
      grid.forEachNeighborCell(cell, [&](const auto& n) {
        const int r = cellOwner.ownerOf(n);
        if (r != owner && std::find(ghostRanks.begin(), ghostRanks.end(), r) == ghostRanks.end())
          ghostRanks.push_back(r);
      });
    }
    const Record record{particles.id(i), key, owner, me};
    (owner == me ? owned : outgoing[owner]).push_back(record);
    for (int r : ghostRanks) (r == me ? ghosts : outgoing[r]).push_back(record);
  }

  for (const Record& r : exchangeRecords(outgoing, me, rawMpiComm(comm))) (r.owner == me ? owned : ghosts).push_back(r);
  outgoing.clear();
  std::sort(owned.begin(), owned.end(), [](const Record& a, const Record& b) {
    return a.cellKey != b.cellKey ? a.cellKey < b.cellKey : a.id < b.id;
  });
  std::sort(ghosts.begin(), ghosts.end(),
            [](const Record& a, const Record& b) { return a.owner != b.owner ? a.owner < b.owner : a.id < b.id; });

  Redistribution& plan = result.plan;
  plan.owned.reserve(owned.size());
  plan.ownedSource.reserve(owned.size());
  plan.ghosts.reserve(ghosts.size());
  plan.ghostOwner.reserve(ghosts.size());
  plan.ghostSource.reserve(ghosts.size());
  for (const Record& r : owned) {
    plan.owned.push_back(r.id);
    plan.ownedSource.push_back(r.source);
  }
  for (const Record& r : ghosts) {
    plan.ghosts.push_back(r.id);
    plan.ghostOwner.push_back(r.owner);
    plan.ghostSource.push_back(r.source);
  }
  return result;
}

template RedistributionResult<2> planRedistribution<2>(const ParticleSet<2>&, const CellGrid<2>&,
                                                       const CellOwnership<2>&, const std::optional<OutflowPlane>&,
                                                       const std::vector<GlobalId>&);
template RedistributionResult<3> planRedistribution<3>(const ParticleSet<3>&, const CellGrid<3>&,
                                                       const CellOwnership<3>&, const std::optional<OutflowPlane>&,
                                                       const std::vector<GlobalId>&);

}  // namespace nami
