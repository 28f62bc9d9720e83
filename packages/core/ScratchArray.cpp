#include "core/ScratchArray.hpp"

#include <algorithm>
#include <utility>

#include "core/FreedMemory.hpp"

namespace nami {

namespace {
std::vector<std::vector<double>>& pool()
{
  static std::vector<std::vector<double>> kept;
  return kept;
}

// The kept array of the smallest size that holds n values; else, made
// larger, the largest one (its old storage freed first); else a new one.
// Room for a sixteenth more, as particle counts change a little at rebuilds.
std::vector<double> borrow(std::size_t n)
{
  auto& kept = pool();
  auto best = kept.end();
  for (auto it = kept.begin(); it != kept.end(); ++it)
    if (it->size() >= n && (best == kept.end() || it->size() < best->size())) best = it;
  if (best == kept.end() && !kept.empty())
    best = std::max_element(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  std::vector<double> out;
  if (best != kept.end()) {
    out = std::move(*best);
    kept.erase(best);
  }
  if (out.size() < n) {
    out = std::vector<double>();
    out.reserve(n + n / 16);
    adviseHugePages(out.data(), out.capacity() * sizeof(double));
    out.resize(n + n / 16);
  }
  return out;
}
}  // namespace

ScratchArray::ScratchArray(std::size_t n) : storage_(borrow(n)), size_(n) {}

ScratchArray::ScratchArray(std::size_t n, double value) : ScratchArray(n)
{
  std::fill(storage_.begin(), storage_.begin() + static_cast<std::ptrdiff_t>(n), value);
}

ScratchArray::ScratchArray(ScratchArray&& other) noexcept
    : storage_(std::move(other.storage_)), size_(std::exchange(other.size_, 0))
{
}

ScratchArray::~ScratchArray()
{
  if (!storage_.empty()) pool().push_back(std::move(storage_));
}

void releaseScratchPool()
{
  pool() = std::vector<std::vector<double>>();
}

std::size_t scratchPoolBytes()
{
  std::size_t bytes = 0;
  for (const auto& a : pool()) bytes += a.capacity() * sizeof(double);
  return bytes;
}

}  // namespace nami
