#include "scene/TerrainLattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <Teuchos_CommHelpers.hpp>

#include "core/AgreedError.hpp"
#include "core/RawMpi.hpp"
#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"
#include "scene/TerrainBed.hpp"
#include "scene/TerrainBuildings.hpp"
#include "scene/TerrainStructures.hpp"

namespace nami {

namespace {
const std::string path = "Nami/Scene/Terrain/";

// The first level k with SWL + (k + 1/2) dx >= z: the nodes from it up lie at or above z.
int firstLevelAbove(double z, double stillWater, double dx)
{
  return static_cast<int>(std::ceil((z - stillWater) / dx - 0.5 - 1e-9));
}

// A neighbour column at horizontal offset (di, dj) in spacings, and the
// levels below a node above the bed that lie within L of it: floor(sqrt(L^2 - r^2)).
struct Neighbour {
  int di = 0, dj = 0;
  int depth = 0;
};

std::vector<Neighbour> neighbourhood(int dim, int layers)
{
  std::vector<Neighbour> n;
  const int reachJ = dim == 3 ? layers : 0;
  for (int dj = -reachJ; dj <= reachJ; ++dj)
    for (int di = -layers; di <= layers; ++di) {
      const int r2 = di * di + dj * dj;
      if (r2 > layers * layers) continue;
      n.push_back({di, dj, static_cast<int>(std::floor(std::sqrt(static_cast<double>(layers * layers - r2)) + 1e-9))});
    }
  return n;
}

// Every rank's (index, id) pairs on every rank, by index (ids hold no line break).
std::vector<std::pair<long long, std::string>> allBuildingIds(
    const Teuchos::Comm<int>& comm, const std::vector<std::pair<long long, std::string>>& mine)
{
  std::string text;
  for (const auto& [index, id] : mine) text += std::to_string(index) + " " + id + "\n";
  const MPI_Comm raw = rawMpiComm(comm);
  int size = 1, length = static_cast<int>(text.size());
  MPI_Comm_size(raw, &size);
  std::vector<int> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size) + 1, 0);
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, raw);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + lengths[r];
  std::string all(static_cast<std::size_t>(offsets[size]), '\0');
  MPI_Allgatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, raw);
  std::vector<std::pair<long long, std::string>> ids;
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t space = all.find(' ', at), end = all.find('\n', at);
    ids.emplace_back(std::stoll(all.substr(at, space - at)), all.substr(space + 1, end - space - 1));
    at = end + 1;
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}
}  // namespace

template <int Dim>
Point<Dim - 1> TerrainLattice<Dim>::centre(long long c) const
{
  Point<Dim - 1> h{};
  for (int a = 0; a + 1 < Dim; ++a) {
    const long long i = c % shape_[a];
    c /= shape_[a];
    h[a] = footLower_[a] + (static_cast<double>(i - layers_) + 0.5) * dx_;
  }
  return h;
}

template <int Dim>
TerrainLattice<Dim>::TerrainLattice(const Teuchos::Comm<int>& comm, const TerrainSettings<Dim>& settings, double dx,
                                    int layers, const SurfaceElevation<Dim>& surface)
    : dx_(dx), stillWater_(settings.stillWaterLevel), layers_(layers)
{
  TerrainBed<Dim> bed(settings);
  footLower_ = bed.lower();
  footUpper_ = bed.upper();
  std::array<long long, Dim - 1> inner{};
  long long total = 1;
  for (int a = 0; a + 1 < Dim; ++a) {
    inner[a] = static_cast<long long>(std::floor((footUpper_[a] - footLower_[a]) / dx + 1e-9));
    if (inner[a] < 1)
      throw InputError("parameters '" + path + "Crop Lower' and '" + path + "Crop Upper': the footprint is " +
                       numberText(footUpper_[a] - footLower_[a]) + " wide on axis " + std::to_string(a) +
                       ", less than one 'Nami/Scene/Particle Spacing' (" + numberText(dx) +
                       "); accepted: a footprint at least one spacing wide");
    shape_[a] = inner[a] + 2 * layers;
    total *= shape_[a];
  }
  const long long rank = comm.getRank(), size = comm.getSize();
  column0_ = total * rank / size;
  column1_ = total * (rank + 1) / size;
  const long long rowStride = Dim == 3 ? shape_[0] : 1;
  const long long reach = static_cast<long long>(layers) * (rowStride + (Dim == 3 ? 1 : 0));
  const long long halo0 = std::max(0LL, column0_ - reach), halo1 = std::min(total, column1_ + reach);
  const int wallLevel = firstLevelAbove(settings.wallTop, stillWater_, dx);
  const auto around = neighbourhood(Dim, layers);

  // The index of column c along each axis, and whether it lies in the footprint.
  auto indexOf = [&](long long c, std::array<long long, Dim - 1>& i) {
    bool in = true;
    for (int a = 0; a + 1 < Dim; ++a) {
      i[a] = c % shape_[a];
      c /= shape_[a];
      in = in && i[a] >= layers && i[a] < layers + inner[a];
    }
    return in;
  };

  std::string error;
  double lowestBed = HUGE_VAL;
  std::vector<long long> structureKept(settings.structureFiles.size(), 0);  // solid nodes of each, this rank
  int lowLevel = std::numeric_limits<int>::max(), topLevel = std::numeric_limits<int>::min();
  try {
    std::vector<int> kb, kg;  // k_b of the halo columns [halo0, halo1), and the ground's (without buildings)
    std::vector<int> ob;      // o_c of the halo columns: the lowest open level (k_b without structures)
    // With structures: the halo columns' runs inside them, column c's from runStart[c - halo0] on.
    std::vector<StructureRun> runs;
    std::vector<std::size_t> runStart;
    std::unique_ptr<TerrainBuildings> buildings;
    if (column0_ < column1_) {
      Point<Dim - 1> lo = centre(halo0), hi = centre(halo1 - 1);
      if (Dim == 3) {  // the halo spans whole rows
        lo[0] = centre(0)[0];
        hi[0] = centre(shape_[0] - 1)[0];
      }
      if constexpr (Dim == 3) {
        if (!settings.buildingsFile.empty()) {
          LatticeColumns grid;
          grid.first = centre(0);
          grid.dx = dx;
          grid.nx = shape_[0];
          grid.ny = shape_[1];
          grid.i0 = grid.j0 = layers;
          grid.i1 = layers + inner[0];
          grid.j1 = layers + inner[1];
          buildings = std::make_unique<TerrainBuildings>(settings, grid, halo0, halo1);
          Point<2> blo{}, bhi{};
          if (buildings->bounds(blo, bhi))  // the bed under whole buildings, for their bases
            for (int a = 0; a < 2; ++a) {
              lo[a] = std::min(lo[a], blo[a]);
              hi[a] = std::max(hi[a], bhi[a]);
            }
        }
      }
      bed.load(lo, hi);
      if constexpr (Dim == 3)
        if (buildings) buildings->standOn([&bed](const Point<2>& h) { return bed.elevation(h); });
      kb.resize(static_cast<std::size_t>(halo1 - halo0));
      kg.resize(kb.size());
      std::array<long long, Dim - 1> i{};
      for (long long c = halo0; c < halo1; ++c) {
        const bool in = indexOf(c, i);
        int& k = kb[static_cast<std::size_t>(c - halo0)];
        if (!in && settings.sideWalls) {
          k = kg[static_cast<std::size_t>(c - halo0)] = wallLevel;
          continue;
        }
        const Point<Dim - 1> h = centre(c);
        const double b = bed.elevation(h);  // beyond the footprint: at the nearest footprint point
        k = kg[static_cast<std::size_t>(c - halo0)] = firstLevelAbove(b, stillWater_, dx);
        if (in && buildings && buildings->buildingAt(c) >= 0)
          k = std::max(k, firstLevelAbove(buildings->roofAt(c), stillWater_, dx));
        if (in && c >= column0_ && c < column1_) lowestBed = std::min(lowestBed, b);
      }
      ob = kb;
      if constexpr (Dim == 3) {
        if (!settings.structureFiles.empty()) {
          const double swl = stillWater_;
          const TerrainStructures structures(settings, lo, hi, dx,
                                             [swl, dx](double z) { return firstLevelAbove(z, swl, dx); });
          structureFiles_ = static_cast<long long>(structures.count());
          runStart.assign(kb.size() + 1, 0);
          for (long long c = halo0; c < halo1; ++c) {
            const auto hc = static_cast<std::size_t>(c - halo0);
            if (indexOf(c, i))
              for (StructureRun r : structures.runs(centre(c))) {
                r.k0 = std::max(r.k0, kb[hc]);  // below the bed is the bed's
                if (r.k1 <= r.k0) continue;
                if (r.k0 <= ob[hc] && ob[hc] < r.k1) ob[hc] = r.k1;
                runs.push_back(r);
              }
            runStart[hc + 1] = runs.size();
          }
        }
      }
    }
    // The initial surface: the function given, or the Initial Surface File's window over this rank's columns.
    SurfaceElevation<Dim> eta = surface;
    std::shared_ptr<TerrainBed<Dim>> surfaceRaster;
    if (!settings.surfaceFile.empty() && column0_ < column1_) {
      TerrainSettings<Dim> s = settings;
      s.file = s.surfaceFile;
      s.verticalFactor = std::abs(settings.verticalFactor);
      s.offset[Dim - 1] = -stillWater_;  // z = SWL + Vertical Scale value
      surfaceRaster = std::make_shared<TerrainBed<Dim>>(s, "Initial Surface File");
      Point<Dim - 1> lo = centre(column0_), hi = centre(column1_ - 1);
      if (Dim == 3) {
        lo[0] = centre(0)[0];
        hi[0] = centre(shape_[0] - 1)[0];
      }
      surfaceRaster->load(lo, hi);
      eta = [surfaceRaster](const Point<Dim - 1>& h) { return surfaceRaster->elevation(h); };
    }
    cols_.resize(static_cast<std::size_t>(column1_ - column0_));
    const long long buildingFeatures = buildings ? static_cast<long long>(buildings->features()) : 0;
    std::array<long long, Dim - 1> i{};
    // The halo column at offset n from the column c of index i, if it lies on the lattice.
    auto neighbourOf = [&](long long c, const Neighbour& n, std::size_t& at) {
      const long long ni = i[0] + n.di, nj = (Dim == 3 ? i[Dim - 2] : 0) + n.dj;
      if (ni < 0 || ni >= shape_[0] || nj < 0 || (Dim == 3 && nj >= shape_[Dim - 2])) return false;
      at = static_cast<std::size_t>(c + n.di + n.dj * rowStride - halo0);
      return true;
    };
    // Whether halo column `at` has an open level in [from, to]: above its bed, outside its runs.
    auto openWithin = [&](std::size_t at, int from, int to) {
      from = std::max(from, kb[at]);
      for (std::size_t r = runStart[at]; r < runStart[at + 1] && from <= to; ++r) {
        if (runs[r].k1 <= from) continue;
        if (runs[r].k0 > from) return true;
        from = runs[r].k1;
      }
      return from <= to;
    };
    for (long long c = column0_; c < column1_; ++c) {
      const bool in = indexOf(c, i);
      Column& col = cols_[static_cast<std::size_t>(c - column0_)];
      col.bed = kb[static_cast<std::size_t>(c - halo0)];
      col.ground = kg[static_cast<std::size_t>(c - halo0)];
      if (buildings && col.bed > col.ground) col.building = static_cast<int>(buildings->buildingAt(c));
      const auto hc = static_cast<std::size_t>(c - halo0);
      col.low = col.bed;
      col.wallFrom = ob[hc] == col.bed ? col.bed - 1 : col.bed;  // under an open node, or a structure's
      for (const Neighbour& n : around) {
        std::size_t at = 0;
        if (!neighbourOf(c, n, at)) continue;
        const int nb = ob[at];
        col.low = std::min(col.low, nb - n.depth);
        if (std::abs(n.di) + std::abs(n.dj) == 1) col.wallFrom = std::min(col.wallFrom, nb);
      }
      col.wallFrom = std::max(col.wallFrom, col.low);
      col.surface = col.bed;
      if (in) col.surface = std::max(col.bed, firstLevelAbove(eta(centre(c)), stillWater_, dx));
      local_.dummy += std::max(0, std::min(col.wallFrom, col.bed) - col.low);
      local_.wall += std::max(0, col.bed - col.wallFrom);
      local_.fluid += col.surface - col.bed;
      lowLevel = std::min(lowLevel, col.low);
      topLevel = std::max(topLevel, std::max(col.surface, std::max(col.bed, col.low)));
      if (runStart.empty()) continue;
      // The structure nodes: inside ones within L of an open node; Wall next to one.
      runStart_.push_back(structureRuns_.size());
      nodeStart_.push_back(structureNodes_.size());
      for (std::size_t r = runStart[hc]; r < runStart[hc + 1]; ++r) {
        structureRuns_.push_back({runs[r].k0, runs[r].k1});
        const int tag = static_cast<int>(buildingFeatures + runs[r].structure);
        for (int k = runs[r].k0; k < runs[r].k1; ++k) {
          if (k < col.surface) --local_.fluid;
          bool wall = openWithin(hc, k - 1, k - 1) || openWithin(hc, k + 1, k + 1), solid = wall;
          for (const Neighbour& n : around) {
            std::size_t at = 0;
            if (!neighbourOf(c, n, at)) continue;
            if (std::abs(n.di) + std::abs(n.dj) == 1 && openWithin(at, k, k)) wall = solid = true;
            if (!solid && openWithin(at, k - n.depth, k + n.depth)) solid = true;
            if (wall) break;
          }
          if (!solid) continue;
          structureNodes_.push_back({k, wall ? ParticleKind::Wall : ParticleKind::Dummy, tag});
          (wall ? local_.wall : local_.dummy) += 1;
          ++structureKept[static_cast<std::size_t>(runs[r].structure)];
          topLevel = std::max(topLevel, k + 1);
        }
      }
    }
    if (!runStart.empty()) {
      runStart_.push_back(structureRuns_.size());
      nodeStart_.push_back(structureNodes_.size());
    }
    if (buildings) {
      buildingFeatures_ = static_cast<long long>(buildings->features());
      buildingsStanding_ = buildings->firstColumnsIn(column0_, column1_);
      buildingIds_ = buildings->idsOfFirstColumnsIn(column0_, column1_);
    }
  } catch (const InputError& e) {
    error = e.what();
  }
  error = agreedError(comm, error);
  if (!error.empty()) throw InputError(error);
  long long standing = buildingsStanding_, features = buildingFeatures_;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 1, &standing, &buildingsStanding_);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 1, &features, &buildingFeatures_);
  long long files = structureFiles_;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 1, &files, &structureFiles_);
  if (!structureKept.empty()) {
    std::vector<long long> kept(structureKept.size(), 0);
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(kept.size()), structureKept.data(), kept.data());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (kept[k] == 0) continue;
      ++structuresStanding_;
      if (comm.getRank() == 0)
        buildingIds_.emplace_back(buildingFeatures_ + static_cast<long long>(k), settings.structureNames[k]);
    }
  }
  if (hasTaggedSolids()) buildingIds_ = allBuildingIds(comm, buildingIds_);

  GlobalId mine[3] = {local_.fluid, local_.wall, local_.dummy}, all[3] = {0, 0, 0}, upTo = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, mine, all);
  global_ = {all[0], all[1], all[2]};
  const GlobalId count = local_.total();
  Teuchos::scan(comm, Teuchos::REDUCE_SUM, 1, &count, &upTo);
  firstId_ = upTo - count;
  double lowest = HUGE_VAL;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 1, &lowestBed, &lowest);
  if (global_.fluid == 0)
    throw InputError("parameter '" + path + "Still Water Level' = " + numberText(stillWater_) +
                     " leaves no lattice node of the footprint under water (its lowest bed lies at " +
                     numberText(lowest) + ", local elevation); accepted: a level at least half a " +
                     "'Nami/Scene/Particle Spacing' above some of the bed");
  int levels[2] = {-lowLevel, topLevel}, globalLevels[2] = {0, 0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 2, levels, globalLevels);
  for (int a = 0; a + 1 < Dim; ++a) {
    lower_[a] = footLower_[a] - layers * dx;
    upper_[a] = footLower_[a] + static_cast<double>(inner[a] + layers) * dx;
  }
  lower_[Dim - 1] = stillWater_ - globalLevels[0] * dx;
  upper_[Dim - 1] = stillWater_ + globalLevels[1] * dx;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(TerrainLattice)

}  // namespace nami
