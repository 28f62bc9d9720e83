#pragma once
// What the probes of one kind collect from the owned particles near them,
// brought to rank 0 in a fixed order. A probe's value is a sum over
// particles, and a floating-point sum depends on its order; summing each
// rank's share and reducing would make the result depend on the partition.
// Sorting every contribution by (probe, particle ID) on one rank instead
// makes it identical to the bit at any rank count.
#include <vector>

#include "core/Dimension.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

class ProbeContributions {
 public:
  /// Each record carries `width` doubles.
  explicit ProbeContributions(int width);

  int width() const { return width_; }
  /// Adds one particle's record for one probe (values: `width` doubles).
  void add(int probe, GlobalId id, const double* values);

  /// Collective over comm: afterwards rank 0 holds every rank's records sorted
  /// by (probe, id), and the other ranks hold none.
  void gatherToRoot(const Teuchos::Comm<int>& comm);

  int size() const { return static_cast<int>(ids_.size()); }
  int probe(int k) const { return probes_[k]; }
  GlobalId id(int k) const { return ids_[k]; }
  const double* values(int k) const { return values_.data() + static_cast<std::size_t>(k) * width_; }
  /// Records [begin, end) of one probe, once sorted.
  int begin(int probe) const;
  int end(int probe) const { return begin(probe + 1); }

 private:
  int width_;
  std::vector<int> probes_;
  std::vector<GlobalId> ids_;
  std::vector<double> values_;
};

/// Copies rank 0's values to every rank of comm (collective).
void broadcastFromRoot(const Teuchos::Comm<int>& comm, std::vector<double>& values);

}  // namespace nami
