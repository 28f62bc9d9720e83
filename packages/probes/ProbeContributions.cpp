#include "probes/ProbeContributions.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <mpi.h>

#include "core/RawMpi.hpp"

namespace nami {

namespace {
// Displacements for MPI_Gatherv, checked against int overflow (MPI counts are ints).
std::vector<int> displacements(const std::vector<int>& counts)
{
  std::vector<int> displs(counts.size(), 0);
  long long offset = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    if (offset > std::numeric_limits<int>::max()) throw std::overflow_error("probes: too many records to gather");
    displs[r] = static_cast<int>(offset);
    offset += counts[r];
  }
  if (offset > std::numeric_limits<int>::max()) throw std::overflow_error("probes: too many records to gather");
  return displs;
}

std::vector<int> scaled(const std::vector<int>& counts, int factor)
{
  std::vector<int> out(counts.size());
  for (std::size_t r = 0; r < counts.size(); ++r) {
    const long long n = static_cast<long long>(counts[r]) * factor;
    if (n > std::numeric_limits<int>::max()) throw std::overflow_error("probes: too many records to gather");
    out[r] = static_cast<int>(n);
  }
  return out;
}
}  // namespace

ProbeContributions::ProbeContributions(int width) : width_(width)
{
  if (width < 1) throw std::invalid_argument("ProbeContributions: a record needs at least one value");
}

void ProbeContributions::add(int probe, GlobalId id, const double* values)
{
  probes_.push_back(probe);
  ids_.push_back(id);
  values_.insert(values_.end(), values, values + width_);
}

void ProbeContributions::gatherToRoot(const Teuchos::Comm<int>& comm)
{
  const MPI_Comm raw = rawMpiComm(comm);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(raw, &rank);
  MPI_Comm_size(raw, &ranks);

  int mine = size();
  std::vector<int> counts(rank == 0 ? ranks : 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, raw);

  std::vector<int> probes, valueCounts, displs, valueDispls;
  std::vector<GlobalId> ids;
  std::vector<double> values;
  if (rank == 0) {
    displs = displacements(counts);
    valueCounts = scaled(counts, width_);
    valueDispls = displacements(valueCounts);
    const long long total = std::accumulate(counts.begin(), counts.end(), 0LL);
    probes.resize(total);
    ids.resize(total);
    values.resize(static_cast<std::size_t>(total) * width_);
  }
  MPI_Gatherv(probes_.data(), mine, MPI_INT, probes.data(), counts.data(), displs.data(), MPI_INT, 0, raw);
  MPI_Gatherv(ids_.data(), mine, MPI_LONG_LONG, ids.data(), counts.data(), displs.data(), MPI_LONG_LONG, 0, raw);
  MPI_Gatherv(values_.data(), mine * width_, MPI_DOUBLE, values.data(), valueCounts.data(), valueDispls.data(),
              MPI_DOUBLE, 0, raw);

  // Sorted through a permutation, since a record's values travel with its key.
  std::vector<int> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return probes[a] != probes[b] ? probes[a] < probes[b] : ids[a] < ids[b]; });
  probes_.resize(order.size());
  ids_.resize(order.size());
  values_.resize(order.size() * width_);
  for (std::size_t k = 0; k < order.size(); ++k) {
    probes_[k] = probes[order[k]];
    ids_[k] = ids[order[k]];
    std::copy_n(values.data() + static_cast<std::size_t>(order[k]) * width_, width_, values_.data() + k * width_);
  }
}

int ProbeContributions::begin(int probe) const
{
  return static_cast<int>(std::lower_bound(probes_.begin(), probes_.end(), probe) - probes_.begin());
}

void broadcastFromRoot(const Teuchos::Comm<int>& comm, std::vector<double>& values)
{
  MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, rawMpiComm(comm));
}

}  // namespace nami
