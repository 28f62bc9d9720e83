#include "scene/TerrainStructures.hpp"

#include <algorithm>
#include <cmath>

#include "input/InputValidation.hpp"

namespace nami {

TerrainStructures::TerrainStructures(const TerrainSettings<3>& settings, const PlanePoint& lower,
                                     const PlanePoint& upper, double dx, std::function<int(double)> levelAbove)
    : levelAbove_(std::move(levelAbove))
{
  const double up = std::abs(settings.verticalFactor);  // elevations as a Roof Property's
  for (const std::string& file : settings.structureFiles) {
    TriangleMesh mesh;
    try {
      mesh = readTriangleMesh(file, settings.structureFormat);
    } catch (const MeshError& e) {
      throw InputError("parameter 'Nami/Scene/Terrain/Structures/Files': " + std::string(e.what()));
    }
    for (SpacePoint& p : mesh.vertices) {
      p[0] -= settings.offset[0];
      p[1] -= settings.offset[1];
      p[2] = up * p[2] - settings.offset[2];
    }
    sections_.emplace_back(mesh, lower, upper, dx);
  }
}

std::vector<StructureRun> TerrainStructures::runs(const PlanePoint& h) const
{
  std::vector<StructureRun> all;
  for (std::size_t s = 0; s < sections_.size(); ++s)
    for (const auto& [enter, leave] : sections_[s].inside(h[0], h[1])) {
      const StructureRun r{levelAbove_(enter), levelAbove_(leave), static_cast<int>(s)};
      if (r.k1 > r.k0) all.push_back(r);
    }
  if (all.size() < 2) return all;
  // Overlaps: paint the levels from the last structure to the first, then read the runs back.
  int lo = all[0].k0, hi = all[0].k1;
  for (const auto& r : all) {
    lo = std::min(lo, r.k0);
    hi = std::max(hi, r.k1);
  }
  std::vector<int> owner(static_cast<std::size_t>(hi - lo), -1);
  for (auto r = all.rbegin(); r != all.rend(); ++r)
    std::fill(owner.begin() + (r->k0 - lo), owner.begin() + (r->k1 - lo), r->structure);
  std::vector<StructureRun> runs;
  for (int k = lo; k < hi; ++k) {
    const int s = owner[static_cast<std::size_t>(k - lo)];
    if (s < 0) continue;
    if (!runs.empty() && runs.back().k1 == k && runs.back().structure == s)
      ++runs.back().k1;
    else
      runs.push_back({k, k + 1, s});
  }
  return runs;
}

}  // namespace nami
