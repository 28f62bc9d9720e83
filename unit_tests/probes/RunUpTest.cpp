// Run-up (probes/RunUp.hpp) of still water on a synthetic beach: a slope of
// wall particles z_b = x / 2 with the lattice's fluid nodes above it and
// below the still-water level L = 0.3. The run-up is L within dx (the top
// row's tops, z + dx/2, lie at L; the reading is the highest of them that
// touches the bed) and the shoreline, where the most shoreward of the
// equally high ones stands, L / slope within dx + dx/(2 slope) (the top
// row's centres lie dx/2 below L, where the bed meets them dx/(2 slope) short
// of the shoreline, and the last column centre before that is up to dx nearer). A droplet and a pair of droplets on the
// dry slope above do not count; a swash sheet one particle thick does, up to its tip. The reading is the same to the
// bit on every rank count.
#include <cmath>
#include <vector>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "neighbors/ParticleDomain.hpp"
#include "probes/RunUp.hpp"

namespace {
using namespace nami;

constexpr double dx = 0.01, level = 0.3, slope = 0.5;

struct Node {
  std::array<double, 3> x;
  ParticleKind kind;
};

// The beach along x in [0, 1] (extruded over y in [0, 0.2] in 3D), the wall
// three nodes deep under z = slope x, fluid above it and below `level`;
// `extras` are fluid particles added on top (x, z in the middle of y).
template <int Dim>
std::vector<Node> beach(const std::vector<std::array<double, 2>>& extras)
{
  std::vector<Node> nodes;
  const int ny = Dim == 3 ? 20 : 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < 100; ++i)
      for (int k = -4; k < 100; ++k) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, z = (k + 0.5) * dx, bed = slope * x;
        const std::array<double, 3> p = Dim == 3 ? std::array<double, 3>{x, y, z} : std::array<double, 3>{x, z, 0.0};
        if (z <= bed && z > bed - 3.0 * dx)
          nodes.push_back({p, ParticleKind::Wall});
        else if (z > bed && z < level)
          nodes.push_back({p, ParticleKind::Fluid});
      }
  for (const auto& e : extras)
    nodes.push_back({Dim == 3 ? std::array<double, 3>{e[0], 0.105, e[1]} : std::array<double, 3>{e[0], e[1], 0.0},
                     ParticleKind::Fluid});
  return nodes;
}

// Rank r owns the IDs r, r + size, ...: another partition at each rank count.
template <int Dim>
std::vector<RunUpReading> measure(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const std::vector<Node>& nodes,
                                  const RunUp<Dim>& probe)
{
  std::vector<GlobalId> ids;
  for (GlobalId id = 0; id < static_cast<GlobalId>(nodes.size()); ++id)
    if (id % comm->getSize() == comm->getRank()) ids.push_back(id);
  ParticleSet<Dim> particles(comm, ids);
  const FieldView x = particles.field(fields::position);
  const FieldView kind = particles.field(fields::kind);
  for (int i = 0; i < particles.numOwned(); ++i) {
    const Node& n = nodes[particles.id(i)];
    for (int a = 0; a < Dim; ++a) x(i, a) = n.x[a];
    kind(i) = static_cast<double>(n.kind);
  }
  DomainSettings<Dim> settings;
  settings.lower.fill(-0.1);
  settings.upper.fill(1.1);
  settings.support = 3.0 * dx;
  settings.skin = 0.3 * dx;
  ParticleDomain<Dim> domain(particles, settings);
  domain.rebuild();
  return probe.measure(particles, domain.neighbors());
}

template <int Dim>
RunUp<Dim> probe()
{
  if constexpr (Dim == 2)
    return RunUp<2>({}, dx);
  else
    return RunUp<3>({RunUpTransect<3>{"middle", {0.0, 0.1}, {1.0, 0.1}, 0.05}}, dx);
}

template <int Dim>
void checkBeach(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const RunUp<Dim> runUp = probe<Dim>();
  // A droplet on the dry slope at x = 0.8 and a pair at x = 0.9, each resting one node above the bed.
  const std::vector<std::array<double, 2>> droplets{{0.805, 0.415}, {0.905, 0.465}, {0.915, 0.465}};
  const auto still = measure<Dim>(comm, beach<Dim>(droplets), runUp);
  out << Dim << "D still water with droplets: run-up " << still[0].elevation << " m (L = " << level << "), shoreline "
      << still[0].shoreline << " m (L / slope = " << level / slope << ")\n";
  TEST_COMPARE(std::abs(still[0].elevation - level), <=, dx);
  TEST_COMPARE(std::abs(still[0].shoreline - level / slope), <=, dx + 0.5 * dx / slope);

  // A swash sheet one node above the bed from the shoreline to x = 0.8: the run-up is its tip's top.
  std::vector<std::array<double, 2>> sheet;
  double tip = 0.0;
  for (int i = 60; i < 80; ++i) {
    const double x = (i + 0.5) * dx, z = (std::floor(slope * x / dx - 0.5) + 1.5) * dx;
    if (z >= level) {
      sheet.push_back({x, z});
      tip = std::max(tip, z + 0.5 * dx);
    }
  }
  const auto swash = measure<Dim>(comm, beach<Dim>(sheet), runUp);
  out << Dim << "D swash sheet to x = 0.8: run-up " << swash[0].elevation << " m (tip " << tip << " m), shoreline "
      << swash[0].shoreline << " m\n";
  TEST_COMPARE(std::abs(swash[0].elevation - tip), <=, 1e-12);

  const auto alone = measure<Dim>(comm->split(comm->getRank(), 0), beach<Dim>(droplets), runUp);
  TEST_EQUALITY(still[0].elevation, alone[0].elevation);
  TEST_EQUALITY(still[0].shoreline, alone[0].shoreline);
}
}  // namespace

TEUCHOS_UNIT_TEST(RunUp, StillWaterOnASlope2D)
{
  checkBeach<2>(out, success);
}

TEUCHOS_UNIT_TEST(RunUp, StillWaterOnASlope3D)
{
  checkBeach<3>(out, success);
}

TEUCHOS_UNIT_TEST(RunUp, TransectsNeedA3DRunAndALength)
{
  TEST_THROW(RunUp<2>({RunUpTransect<2>{"a", {0.0}, {1.0}, 0.1}}, dx), std::invalid_argument);
  TEST_THROW(RunUp<3>({}, dx), std::invalid_argument);
  TEST_THROW(RunUp<3>({RunUpTransect<3>{"a", {0.5, 0.5}, {0.5, 0.5}, 0.1}}, dx), std::invalid_argument);
}
