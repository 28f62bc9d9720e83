#pragma once
// The per-step scratch of the pair passes (volumes m_j / rho_j, a velocity
// change, P_j / rho_j^2), its storage kept between steps.
//
// Each pass used to allocate its arrays and free them at its end, several
// times a step. At 1e6 3D particles those are 4-12 MB a rank: where glibc
// maps them, or after a trim hands their pages back, every step faults all
// of their pages in again, which on the development VM cost a third of the
// step (doc/performance.md). A ScratchArray borrows its storage from a pool
// that keeps what is given back, so a step faults nothing in; the pool is
// emptied at each neighbour rebuild (ParticleDomain::rebuild), before the
// migration, so that it never adds to the migration's peak memory, and it
// is refilled by the first step after. One process-wide pool, as an
// allocator is: Nami's ranks are single-threaded.
#include <cstddef>
#include <vector>

namespace nami {

class ScratchArray {
 public:
  /// n values, not initialised.
  explicit ScratchArray(std::size_t n);
  /// n values, each `value`.
  ScratchArray(std::size_t n, double value);
  ~ScratchArray();
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  ScratchArray(ScratchArray&& other) noexcept;
  ScratchArray& operator=(ScratchArray&&) = delete;

  double* data() { return storage_.data(); }
  const double* data() const { return storage_.data(); }
  double& operator[](std::size_t k) { return storage_[k]; }
  const double& operator[](std::size_t k) const { return storage_[k]; }
  std::size_t size() const { return size_; }

 private:
  std::vector<double> storage_;  // at least size_ values; the rest is room for later borrowers
  std::size_t size_ = 0;
};

/// Frees the storage the pool keeps (arrays borrowed now are kept by their holders).
void releaseScratchPool();
/// Bytes the pool keeps for arrays not borrowed now.
std::size_t scratchPoolBytes();

}  // namespace nami
