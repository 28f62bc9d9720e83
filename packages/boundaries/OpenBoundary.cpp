#include "boundaries/OpenBoundary.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Teuchos_CommHelpers.hpp>

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
constexpr double dummyKind = static_cast<double>(ParticleKind::Dummy);
}  // namespace

template <int Dim>
OpenBoundary<Dim>::OpenBoundary(OpenBoundarySettings<Dim> settings) : settings_(std::move(settings))
{
}

template <int Dim>
void OpenBoundary<Dim>::addFields(ParticleSet<Dim>& particles)
{
  particles.addField(fields::openBoundary);
  particles.addField(fields::openBoundaryRest);
  particles.addField(fields::wallAcceleration, Dim);
  particles.addField(fields::velocity, Dim);
  particles.addField(fields::pressure);
  particles.addField(fields::density);
  particles.addField(fields::mass);
}

template <int Dim>
int OpenBoundary<Dim>::lateralColumns() const
{
  if (Dim == 2) return 1;
  return std::max(1,
                  static_cast<int>(std::lround((settings_.lateralUpper - settings_.lateralLower) / settings_.spacing)));
}

template <int Dim>
double OpenBoundary<Dim>::lateralCoordinate(int k) const
{
  return settings_.lateralLower + (k + 0.5) * settings_.spacing;
}

template <int Dim>
bool OpenBoundary<Dim>::insideLateral(const ConstFieldView& x, int i) const
{
  if (Dim == 2) return true;
  const int lateral = 1 - settings_.axis;
  return x(i, lateral) >= settings_.lateralLower && x(i, lateral) < settings_.lateralUpper;
}

template <int Dim>
long OpenBoundary<Dim>::frontLayer(double X) const
{
  // xi of layer q is side X - (q + 1/2) dx, falling with q: the guess, then
  // the exact test (the same expression as a particle's, so both agree).
  long q = std::max(0L, static_cast<long>(std::floor(settings_.side * X / settings_.spacing - 0.5)));
  while (q > 0 && xiOf(layerRest(q - 1) + X) < 0.0) --q;
  while (xiOf(layerRest(q) + X) >= 0.0) ++q;
  return q;
}

template <int Dim>
void OpenBoundary<Dim>::planSlots(long q0, long q1, long j0, long j1, double X, GlobalId& nextId, const Owns& owns,
                                  OpenBoundaryChanges<Dim>& out)
{
  if (q1 < q0 || j1 <= j0) return;
  const int columns = lateralColumns();
  const int vertical = Dim - 1;
  for (long q = q0; q <= q1; ++q)
    for (int k = 0; k < columns; ++k)
      for (long j = j0; j < j1; ++j) {
        Point<Dim> p{};
        p[settings_.axis] = layerRest(q) + X;
        if (Dim == 3) p[1 - settings_.axis] = lateralCoordinate(k);
        p[vertical] = levelHeight(j);
        const GlobalId id = nextId++;
        if (owns(p)) {
          out.create.push_back(p);
          out.createIds.push_back(id);
        }
      }
  counters_.created += (q1 - q0 + 1) * columns * (j1 - j0);
}

template <int Dim>
void OpenBoundary<Dim>::planLattice(double t, GlobalId& nextId, const Owns& owns, OpenBoundaryChanges<Dim>& out)
{
  const double X = settings_.series->displacement(t);
  const double surface = settings_.level + settings_.series->elevation(t);
  const double dx = settings_.spacing, L = settings_.thickness();
  // Layers that moved behind the buffer are gone (their particles discarded).
  while (backLayer_ >= 0 && xiOf(layerRest(backLayer_) + X) < -L - 0.5 * dx) --backLayer_;
  const long front = frontLayer(X);
  // Levels: dropped when the surface falls half a spacing below them, added
  // to the layers present when it rises above them.
  while (levels_ > 0 && levelHeight(levels_ - 1) > surface + 0.5 * dx) --levels_;
  long top = levels_;
  while (levelHeight(top) < surface) ++top;
  if (top > levels_) planSlots(std::max(front, 0L), backLayer_, levels_, top, X, nextId, owns, out);
  levels_ = top;
  // Layers entering the buffer at its back.
  if (backLayer_ < front - 1) backLayer_ = front - 1;
  while (xiOf(layerRest(backLayer_ + 1) + X) >= -L) {
    ++backLayer_;
    planSlots(backLayer_, backLayer_, 0, levels_, X, nextId, owns, out);
  }
}

template <int Dim>
OpenBoundaryChanges<Dim> OpenBoundary<Dim>::start(const ParticleSet<Dim>& particles, double t, GlobalId& nextId,
                                                  const Owns& owns)
{
  OpenBoundaryChanges<Dim> out;
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView kind = particles.field(fields::kind);
  const double L = settings_.thickness(), dx = settings_.spacing;
  GlobalId mine = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    const double xi = xiOf(x(i, settings_.axis));
    if (kind(i) == fluidKind && xi < 0.0 && xi >= -L - dx && insideLateral(x, i)) {
      out.discard.push_back(particles.id(i));
      ++mine;
    }
  }
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(counters_.sceneFluid));
  backLayer_ = frontLayer(settings_.series->displacement(t)) - 1;
  levels_ = 0;
  planLattice(t, nextId, owns, out);
  out.created = counters_.created > 0;
  out.rebuild = out.any = true;
  return out;
}

template <int Dim>
OpenBoundaryChanges<Dim> OpenBoundary<Dim>::update(ParticleSet<Dim>& particles, double t, GlobalId& nextId,
                                                   const Owns& owns)
{
  OpenBoundaryChanges<Dim> out;
  const double X = settings_.series->displacement(t);
  const double surface = settings_.level + settings_.series->elevation(t);
  const double dx = settings_.spacing, L = settings_.thickness();
  const double label = settings_.label;
  const int axis = settings_.axis, vertical = Dim - 1;
  const FieldView x = particles.field(fields::position);
  const FieldView kind = particles.field(fields::kind);
  const FieldView buffer = particles.field(fields::openBoundary);
  const FieldView rest = particles.field(fields::openBoundaryRest);
  const FieldView acceleration = particles.field(fields::wallAcceleration);
  // Water flows from the buffer into the fluid: the lattice is kept full, layer by layer.
  const bool feeding = settings_.side * settings_.series->velocity(t) > 0.0;
  GlobalId local[4] = {0, 0, 0, 0};  // handed to the fluid, taken from it, discarded, of which now
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (buffer(i) == -label) {
      x(i, axis) = rest(i) + X;  // discarded, waiting for the rebuild: it moves on with the buffer
    } else if (buffer(i) == label) {
      x(i, axis) = rest(i) + X;
      const double xi = xiOf(x(i, axis));
      if (xi >= 0.0) {
        kind(i) = fluidKind;
        buffer(i) = 0.0;
        for (int a = 0; a < Dim; ++a) acceleration(i, a) = 0.0;
        out.becameFluid.push_back(i);
        ++local[0];
      } else if (x(i, vertical) > surface + 0.5 * dx) {
        out.discard.push_back(particles.id(i));
        ++local[2];
        ++local[3];
      } else if (xi < -L - 0.5 * dx) {
        out.discardLater.push_back(particles.id(i));
        buffer(i) = -label;
        ++local[2];
      }
    } else if (kind(i) == fluidKind) {
      const double xi = xiOf(x(i, axis));
      if (xi < 0.0 && xi >= -L - 0.5 * dx && insideLateral(x, i)) {
        // It joins the buffer, and is discarded at once when above the
        // surface, or when the buffer feeds the fluid: its lattice layers are
        // there already, and the particle would sit on one of them.
        kind(i) = dummyKind;
        buffer(i) = label;
        rest(i) = x(i, axis) - X;
        ++local[1];
        if (x(i, vertical) > surface + 0.5 * dx || feeding) {
          out.discard.push_back(particles.id(i));
          ++local[2];
          ++local[3];
        }
      }
    }
  }
  GlobalId global[4] = {0, 0, 0, 0};
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, 4, local, global);
  counters_.handedToFluid += global[0];
  counters_.takenFromFluid += global[1];
  counters_.discarded += global[2];
  const GlobalId created = counters_.created;
  planLattice(t, nextId, owns, out);
  out.created = counters_.created > created;
  out.rebuild = out.created || global[3] > 0;
  out.any = out.rebuild || global[0] + global[1] + global[2] > 0;
  return out;
}

template <int Dim>
void OpenBoundary<Dim>::initialize(ParticleSet<Dim>& particles, int first, const OpenBoundaryChanges<Dim>& changes,
                                   double t) const
{
  const FieldView x = particles.field(fields::position);
  const FieldView kind = particles.field(fields::kind);
  const FieldView m = particles.field(fields::mass);
  const FieldView rho = particles.field(fields::density);
  const FieldView p = particles.field(fields::pressure);
  const FieldView u = particles.field(fields::velocity);
  const FieldView buffer = particles.field(fields::openBoundary);
  const FieldView rest = particles.field(fields::openBoundaryRest);
  const double X = settings_.series->displacement(t);
  const double eta = settings_.series->elevation(t), surface = settings_.level + eta;
  const double rho0 = settings_.referenceDensity;
  const double mass = rho0 * std::pow(settings_.spacing, Dim);
  const double rise = settings_.series->elevationRate(t) / (settings_.depth() + eta);
  const int vertical = Dim - 1;
  for (std::size_t n = 0; n < changes.create.size(); ++n) {
    const int i = first + static_cast<int>(n);
    for (int a = 0; a < Dim; ++a) x(i, a) = changes.create[n][a];
    kind(i) = dummyKind;
    m(i) = mass;
    rho(i) = rho0;
    p(i) = rho0 * settings_.gravity * std::max(0.0, surface - x(i, vertical));
    buffer(i) = settings_.label;
    rest(i) = x(i, settings_.axis) - X;
    u(i, settings_.axis) = settings_.series->velocity(t);
    u(i, vertical) = rise * (x(i, vertical) - settings_.bed);
  }
}

template <int Dim>
void OpenBoundary<Dim>::setBufferMotion(ParticleSet<Dim>& particles, double along, double alongRate, double rise,
                                        double riseRate) const
{
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView buffer = std::as_const(particles).field(fields::openBoundary);
  const FieldView u = particles.field(fields::velocity);
  const FieldView acceleration = particles.field(fields::wallAcceleration);
  const int vertical = Dim - 1;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (buffer(i) != settings_.label) continue;
    const double height = x(i, vertical) - settings_.bed;
    for (int a = 0; a < Dim; ++a) u(i, a) = acceleration(i, a) = 0.0;
    u(i, settings_.axis) = along;
    acceleration(i, settings_.axis) = alongRate;
    u(i, vertical) = rise * height;
    acceleration(i, vertical) = riseRate * height;
  }
}

template <int Dim>
void OpenBoundary<Dim>::setStepKinematics(ParticleSet<Dim>& particles, double t0, double t1) const
{
  const InflowSeries& s = *settings_.series;
  const double dt = t1 - t0, mid = 0.5 * (t0 + t1);
  const double depth = settings_.depth() + s.elevation(mid);
  setBufferMotion(particles, (s.displacement(t1) - s.displacement(t0)) / dt, s.acceleration(mid),
                  (s.elevation(t1) - s.elevation(t0)) / dt / depth, s.elevationAcceleration(mid) / depth);
}

template <int Dim>
void OpenBoundary<Dim>::setKinematics(ParticleSet<Dim>& particles, double t) const
{
  const InflowSeries& s = *settings_.series;
  const double depth = settings_.depth() + s.elevation(t);
  setBufferMotion(particles, s.velocity(t), s.acceleration(t), s.elevationRate(t) / depth,
                  s.elevationAcceleration(t) / depth);
}

template <int Dim>
GlobalId OpenBoundary<Dim>::bufferParticles(const ParticleSet<Dim>& particles) const
{
  const ConstFieldView buffer = particles.field(fields::openBoundary);
  GlobalId mine = 0, all = 0;
  for (int i = 0; i < particles.numOwned(); ++i) mine += buffer(i) == settings_.label;
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(all));
  return all;
}

template <int Dim>
std::map<std::string, double> OpenBoundary<Dim>::checkpointScalars() const
{
  return {{"back layer", static_cast<double>(backLayer_)},
          {"levels", static_cast<double>(levels_)},
          {"created", static_cast<double>(counters_.created)},
          {"handed to fluid", static_cast<double>(counters_.handedToFluid)},
          {"taken from fluid", static_cast<double>(counters_.takenFromFluid)},
          {"discarded", static_cast<double>(counters_.discarded)},
          {"scene fluid", static_cast<double>(counters_.sceneFluid)}};
}

template <int Dim>
void OpenBoundary<Dim>::restore(const std::map<std::string, double>& scalars)
{
  const auto get = [&](const char* key) { return static_cast<long>(scalars.at(key)); };
  backLayer_ = get("back layer");
  levels_ = get("levels");
  counters_.created = get("created");
  counters_.handedToFluid = get("handed to fluid");
  counters_.takenFromFluid = get("taken from fluid");
  counters_.discarded = get("discarded");
  counters_.sceneFluid = get("scene fluid");
}

template <int Dim>
void applyOpenBoundaryChanges(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                              const std::vector<std::unique_ptr<OpenBoundary<Dim>>>& boundaries,
                              const std::vector<OpenBoundaryChanges<Dim>>& changes, double t)
{
  bool any = false, created = false, rebuild = false;
  std::vector<GlobalId> ids, discard;
  for (const auto& c : changes) {
    any = any || c.any;
    created = created || c.created;
    rebuild = rebuild || c.rebuild;
    ids.insert(ids.end(), c.createIds.begin(), c.createIds.end());
    discard.insert(discard.end(), c.discard.begin(), c.discard.end());
    domain.discardAtNextRebuild(c.discardLater);
  }
  if (!any) return;
  if (!rebuild) {  // particles changed roles only: their ghosts learn it
    domain.updateGhosts({fields::kind, fields::openBoundary, fields::openBoundaryRest});
    return;
  }
  if (created) {
    int first = particles.append(ids);
    for (std::size_t b = 0; b < changes.size(); ++b) {
      boundaries[b]->initialize(particles, first, changes[b], t);
      first += static_cast<int>(changes[b].create.size());
    }
  }
  domain.rebuild(std::move(discard));
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(OpenBoundary)
template void applyOpenBoundaryChanges<2>(ParticleSet<2>&, ParticleDomain<2>&,
                                          const std::vector<std::unique_ptr<OpenBoundary<2>>>&,
                                          const std::vector<OpenBoundaryChanges<2>>&, double);
template void applyOpenBoundaryChanges<3>(ParticleSet<3>&, ParticleDomain<3>&,
                                          const std::vector<std::unique_ptr<OpenBoundary<3>>>&,
                                          const std::vector<OpenBoundaryChanges<3>>&, double);

}  // namespace nami
