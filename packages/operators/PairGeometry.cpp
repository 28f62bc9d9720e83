#include "operators/PairGeometry.hpp"

#include "core/Dimension.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

template <int Dim>
void PairGeometry<Dim>::compute(const NeighborList<Dim>& list, ConstFieldView x, const Kernel<Dim>& kernel,
                                ConstFieldView kind)
{
  const NeighborLoop<Dim> loop(list, x, kernel);  // no geometry of its own: it forms the values
  const int n = list.numRows();
  offsets_.resize(static_cast<std::size_t>(n) + 1);
  // The candidates bound the pairs inside the support; the storage only grows
  // between rebuilds, so that a step does not allocate or clear it.
  if (pairs_.size() < list.numPairs()) pairs_.resize(list.numPairs());
  Pair* out = pairs_.data();
  std::size_t k = 0;
  offsets_[0] = 0;
  const auto keep = [&](int j, const double* rij, double r, double F) {
    Pair& p = out[k++];
    for (int a = 0; a < Dim; ++a) p.rij[a] = rij[a];
    p.r = r;
    p.gradientFactor = F;
    p.j = j;
  };
  const bool kinds = kind.data != nullptr;
  fluidOnly_.assign(kinds ? static_cast<std::size_t>(n) : 0, 0);
  anyFluidOnly_ = false;
  const FluidNeighbours fluid{kind};
  for (int i = 0; i < n; ++i) {
    if (kinds && !fluid(i)) {
      fluidOnly_[i] = 1;
      anyFluidOnly_ = true;
      loop.forEachPairAmong(i, fluid, keep);
    } else {
      loop.forEachPair(i, keep);
    }
    offsets_[static_cast<std::size_t>(i) + 1] = k;
  }
  numPairs_ = k;
  current_ = true;
}

template <int Dim>
void PairGeometry<Dim>::release()
{
  offsets_ = std::vector<std::size_t>{0};
  pairs_ = std::vector<Pair>();
  fluidOnly_ = std::vector<char>();
  anyFluidOnly_ = false;
  numPairs_ = 0;
  current_ = false;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(PairGeometry)

}  // namespace nami
