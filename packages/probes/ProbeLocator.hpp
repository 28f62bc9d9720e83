#pragma once
// Which probes a particle may reach, found without trying every probe: each
// probe's reach is given as axis-aligned boxes over the first Axes
// coordinates (the horizontal plane for a vertical gauge line, all of them
// for a point sensor), and the boxes are registered in the cells of a
// uniform grid they overlap, kept in a hash table of the occupied cells only.
// A particle is looked up in its one cell: O(1) per particle instead of
// O(probes), and nothing is sized by the domain.
//
// The locator only prunes. Every probe whose box holds x is offered (the
// boxes are widened by a round-off margin); a probe whose box does not may be
// offered too (a probe with several boxes, or two cells sharing a hash slot).
// Each probe still applies its own exact test, so the particles a probe takes,
// and with them its reading, are those of a test against every probe.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace nami {

template <int Axes>
class ProbeLocator {
 public:
  struct Box {
    int probe = 0;
    std::array<double, Axes> lower{}, upper{};
  };

  /// Cells of width `cellWidth` (> 0); a box may cover at most `maxCellsPerBox`
  /// of them (std::invalid_argument otherwise: widen the cells).
  ProbeLocator(const std::vector<Box>& boxes, double cellWidth, long long maxCellsPerBox = 1 << 16)
      : inverse_(1.0 / cellWidth)
  {
    if (!(cellWidth > 0.0)) throw std::invalid_argument("probe locator: needs a cell width > 0");
    lower_.fill(std::numeric_limits<double>::infinity());
    upper_.fill(-std::numeric_limits<double>::infinity());
    for (const Box& b : boxes) {
      std::array<long long, Axes> first{}, last{};
      long long cells = 1;
      for (int a = 0; a < Axes; ++a) {
        const double margin = 1e-9 * (std::abs(b.lower[a]) + std::abs(b.upper[a]) + cellWidth);
        const double lo = b.lower[a] - margin, hi = b.upper[a] + margin;
        if (!(lo <= hi)) throw std::invalid_argument("probe locator: a box with lower > upper");
        lower_[a] = std::min(lower_[a], lo);
        upper_[a] = std::max(upper_[a], hi);
        first[a] = cellIndex(lo);
        last[a] = cellIndex(hi);
        cells *= last[a] - first[a] + 1;
        if (cells > maxCellsPerBox)
          throw std::invalid_argument("probe locator: a probe's box covers more cells than allowed");
      }
      std::array<long long, Axes> c = first;
      for (long long k = 0; k < cells; ++k) {
        std::vector<int>& probes = table_[key(c)];
        if (probes.empty() || probes.back() != b.probe) probes.push_back(b.probe);
        for (int a = 0; a < Axes; ++a) {  // the next cell, the first axis fastest
          if (++c[a] <= last[a]) break;
          c[a] = first[a];
        }
      }
    }
    for (auto& [slot, probes] : table_) {
      std::sort(probes.begin(), probes.end());
      probes.erase(std::unique(probes.begin(), probes.end()), probes.end());
    }
  }

  /// Calls f(probe) for each probe x may reach (x: at least Axes coordinates),
  /// in increasing probe order, each at most once.
  template <class F>
  void forEachCandidate(const double* x, F&& f) const
  {
    std::array<long long, Axes> c{};
    for (int a = 0; a < Axes; ++a) {
      if (!(x[a] >= lower_[a] && x[a] <= upper_[a])) return;
      c[a] = cellIndex(x[a]);
    }
    const auto found = table_.find(key(c));
    if (found == table_.end()) return;
    for (int probe : found->second) f(probe);
  }

  /// Occupied cells (hash slots): the locator's size.
  std::size_t size() const { return table_.size(); }

 private:
  long long cellIndex(double v) const { return static_cast<long long>(std::floor(v * inverse_)); }

  // A 64-bit mix of the cell's indices; two cells that share it only offer
  // each other's probes, which their exact tests then refuse.
  static std::uint64_t key(const std::array<long long, Axes>& c)
  {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int a = 0; a < Axes; ++a) {
      h ^= static_cast<std::uint64_t>(c[a]) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 31;
    }
    return h;
  }

  double inverse_;
  std::array<double, Axes> lower_{}, upper_{};
  std::unordered_map<std::uint64_t, std::vector<int>> table_;
};

/// The locator of probes that each reach a square (cube) of half-width
/// `reach` around their centre, on cells `reach` wide (a box covers at most
/// 2^Axes of them).
template <int Axes>
ProbeLocator<Axes> locatorAround(const std::vector<std::array<double, Axes>>& centres, double reach)
{
  std::vector<typename ProbeLocator<Axes>::Box> boxes;
  for (int probe = 0; probe < static_cast<int>(centres.size()); ++probe) {
    typename ProbeLocator<Axes>::Box b{probe, {}, {}};
    for (int a = 0; a < Axes; ++a) {
      b.lower[a] = centres[probe][a] - reach;
      b.upper[a] = centres[probe][a] + reach;
    }
    boxes.push_back(b);
  }
  return ProbeLocator<Axes>(boxes, reach);
}

}  // namespace nami
