// The probe locator (probes/ProbeLocator.hpp) against the brute force: every
// probe whose closed box holds a point is offered for it, in increasing order
// and once; far probes are not (it prunes). Points are drawn at random and
// on the boxes' faces and corners, where a cell boundary and round-off meet.
#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "probes/ProbeLocator.hpp"

namespace {
using namespace nami;

template <int Axes>
bool holds(const typename ProbeLocator<Axes>::Box& b, const double* x)
{
  for (int a = 0; a < Axes; ++a)
    if (x[a] < b.lower[a] || x[a] > b.upper[a]) return false;
  return true;
}

template <int Axes>
void checkAgainstBruteForce(Teuchos::FancyOStream& out, bool& success)
{
  std::mt19937_64 random(Axes);
  std::uniform_real_distribution<double> where(-3.0, 7.0), size(0.01, 0.6);
  const double cell = 0.25;
  std::vector<typename ProbeLocator<Axes>::Box> boxes;
  for (int k = 0; k < 400; ++k) {
    typename ProbeLocator<Axes>::Box b{k / 2, {}, {}};  // two boxes per probe
    for (int a = 0; a < Axes; ++a) {
      b.lower[a] = where(random);
      b.upper[a] = b.lower[a] + size(random);
    }
    boxes.push_back(b);
  }
  // One probe exactly on cell boundaries, one a single point.
  typename ProbeLocator<Axes>::Box onGrid{200, {}, {}}, point{201, {}, {}};
  for (int a = 0; a < Axes; ++a) {
    onGrid.lower[a] = 2 * cell;
    onGrid.upper[a] = 3 * cell;
    point.lower[a] = point.upper[a] = 1.1;
  }
  boxes.push_back(onGrid);
  boxes.push_back(point);
  const ProbeLocator<Axes> locator(boxes, cell);

  std::vector<std::array<double, Axes>> points;
  for (int k = 0; k < 20000; ++k) {
    std::array<double, Axes> x{};
    for (int a = 0; a < Axes; ++a) x[a] = where(random);
    points.push_back(x);
  }
  for (const auto& b : boxes)  // every corner of every box
    for (int corner = 0; corner < (1 << Axes); ++corner) {
      std::array<double, Axes> x{};
      for (int a = 0; a < Axes; ++a) x[a] = (corner >> a) & 1 ? b.upper[a] : b.lower[a];
      points.push_back(x);
    }

  long long missed = 0, offered = 0, held = 0, unordered = 0;
  for (const auto& x : points) {
    std::set<int> expected;
    for (const auto& b : boxes)
      if (holds<Axes>(b, x.data())) expected.insert(b.probe);
    std::vector<int> got;
    locator.forEachCandidate(x.data(), [&](int probe) { got.push_back(probe); });
    for (std::size_t k = 1; k < got.size(); ++k) unordered += got[k] <= got[k - 1];
    for (int probe : expected) missed += std::find(got.begin(), got.end(), probe) == got.end();
    offered += static_cast<long long>(got.size());
    held += static_cast<long long>(expected.size());
  }
  out << Axes << " axes: " << points.size() << " points, " << held << " (point, probe) pairs held, " << offered
      << " offered, " << locator.size() << " cells\n";
  TEST_EQUALITY(missed, 0);
  TEST_EQUALITY(unordered, 0);
  TEST_ASSERT(held > 100);
  // Pruning: a point is offered only the probes of its own cell, a few
  // times those whose boxes hold it (boxes 0.01-0.6 wide on 0.25 cells).
  TEST_ASSERT(offered < 8 * held);
}

TEUCHOS_UNIT_TEST(ProbeLocator, OffersEveryProbeThatHoldsThePoint1D)
{
  checkAgainstBruteForce<1>(out, success);
}
TEUCHOS_UNIT_TEST(ProbeLocator, OffersEveryProbeThatHoldsThePoint2D)
{
  checkAgainstBruteForce<2>(out, success);
}
TEUCHOS_UNIT_TEST(ProbeLocator, OffersEveryProbeThatHoldsThePoint3D)
{
  checkAgainstBruteForce<3>(out, success);
}

TEUCHOS_UNIT_TEST(ProbeLocator, AroundCentres)
{
  // Gauges at UTM-sized coordinates with a 0.05 m reach: a particle just
  // inside a gauge's square is offered it, one a cell away is offered none.
  const std::vector<std::array<double, 2>> centres{{512000.125, 3712000.375}, {512003.0, 3712001.0}};
  const ProbeLocator<2> locator = locatorAround<2>(centres, 0.05);
  std::vector<int> got;
  const double inside[2] = {512000.125 + 0.05, 3712000.375 - 0.05};
  locator.forEachCandidate(inside, [&](int p) { got.push_back(p); });
  TEST_EQUALITY(got.size(), 1u);
  TEST_EQUALITY(got.empty() ? -1 : got[0], 0);
  got.clear();
  const double away[2] = {512000.125 + 0.2, 3712000.375};
  locator.forEachCandidate(away, [&](int p) { got.push_back(p); });
  TEST_EQUALITY(got.size(), 0u);
}

TEUCHOS_UNIT_TEST(ProbeLocator, RefusesBadInput)
{
  using Box = ProbeLocator<2>::Box;
  TEST_THROW(ProbeLocator<2>({Box{0, {0.0, 0.0}, {1.0, 1.0}}}, 0.0), std::invalid_argument);
  TEST_THROW(ProbeLocator<2>({Box{0, {1.0, 0.0}, {0.0, 1.0}}}, 0.1), std::invalid_argument);
  // A box over more cells than allowed: the caller must widen the cells.
  TEST_THROW(ProbeLocator<2>({Box{0, {0.0, 0.0}, {100.0, 100.0}}}, 0.01, 1000), std::invalid_argument);
}

}  // namespace
