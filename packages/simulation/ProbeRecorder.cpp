#include "simulation/ProbeRecorder.hpp"

#include <cmath>
#include <limits>

#include "input/InputValidation.hpp"
#include "probes/BuildingForces.hpp"
#include "probes/PressureProbes.hpp"
#include "probes/ProbeSeries.hpp"
#include "probes/RunUp.hpp"
#include "probes/TsunamiGauges.hpp"
#include "probes/WaterLevelGauges.hpp"

namespace nami {

namespace {
const std::string sensorsPath = "Nami/Probes/Pressure Sensors";
const std::string gaugesPath = "Nami/Probes/Water Level Gauges";
const std::string runUpPath = "Nami/Probes/Run-up";
const std::string tsunamiPath = "Nami/Probes/Tsunami Gauges";

void requireLength(std::size_t given, std::size_t expected, const std::string& path, const std::string& what)
{
  if (given != expected)
    throw InputError("parameter '" + path + "' has " + std::to_string(given) +
                     " numbers; accepted: " + std::to_string(expected) + " (" + what + ")");
}

// Column names: SI first, then the non-dimensional value.
std::vector<std::string> columns(const std::vector<std::string>& names, const std::string& si,
                                 const std::string& scaled)
{
  std::vector<std::string> c{"t*sqrt(g/H)"};
  for (const auto& n : names) c.push_back(n + "[" + si + "]");
  for (const auto& n : names) c.push_back(n + "[" + scaled + "]");
  return c;
}
}  // namespace

template <int Dim>
std::unique_ptr<PressureProbes<Dim>> pressureProbesFromParameters(const Teuchos::ParameterList& probesList, double dx)
{
  const auto& s = probesList.sublist("Pressure Sensors");
  const auto names = s.get<Teuchos::Array<std::string>>("Names");
  if (names.empty()) return nullptr;
  const auto positions = s.get<Teuchos::Array<double>>("Positions");
  const auto normals = s.get<Teuchos::Array<double>>("Normals");
  const std::string per = std::to_string(Dim) + " per sensor name";
  requireLength(positions.size(), names.size() * Dim, sensorsPath + "/Positions", per);
  requireLength(normals.size(), names.size() * Dim, sensorsPath + "/Normals", per);
  std::vector<PressureSensor<Dim>> sensors(names.size());
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    sensors[k].name = names[k];
    for (int a = 0; a < Dim; ++a) {
      sensors[k].position[a] = positions[k * Dim + a];
      sensors[k].normal[a] = normals[k * Dim + a];
    }
    sensors[k].offset = s.get<double>("Offset") * dx;
  }
  try {
    return std::make_unique<PressureProbes<Dim>>(sensors);
  } catch (const std::invalid_argument& e) {
    throw InputError(sensorsPath + ": " + e.what());
  }
}

// The vertical lines of a gauge sublist (Names, Positions, Bottom, Top), as
// both kinds of gauge take them; empty when no gauge is named.
template <int Dim, class Gauge>
std::vector<Gauge> gaugeLines(const Teuchos::ParameterList& g, const std::string& path)
{
  const auto names = g.get<Teuchos::Array<std::string>>("Names");
  if (names.empty()) return {};
  const auto positions = g.get<Teuchos::Array<double>>("Positions");
  requireLength(positions.size(), names.size() * (Dim - 1), path + "/Positions",
                std::to_string(Dim - 1) + " per gauge name");
  std::vector<Gauge> gauges(names.size());
  for (std::size_t k = 0; k < gauges.size(); ++k) {
    gauges[k].name = names[k];
    for (int a = 0; a < Dim - 1; ++a) gauges[k].horizontal[a] = positions[k * (Dim - 1) + a];
    gauges[k].bottom = g.get<double>("Bottom");
    gauges[k].top = g.get<double>("Top");
  }
  return gauges;
}

template <int Dim>
std::unique_ptr<WaterLevelGauges<Dim>> waterLevelGaugesFromParameters(const Teuchos::ParameterList& probesList)
{
  const auto gauges = gaugeLines<Dim, WaterLevelGauge<Dim>>(probesList.sublist("Water Level Gauges"), gaugesPath);
  if (gauges.empty()) return nullptr;
  try {
    return std::make_unique<WaterLevelGauges<Dim>>(gauges);
  } catch (const std::invalid_argument& e) {
    throw InputError(gaugesPath + ": " + e.what());
  }
}

template <int Dim>
std::unique_ptr<TsunamiGauges<Dim>> tsunamiGaugesFromParameters(const Teuchos::ParameterList& probesList, double dx)
{
  const auto& g = probesList.sublist("Tsunami Gauges");
  const auto gauges = gaugeLines<Dim, TsunamiGauge<Dim>>(g, tsunamiPath);
  if (gauges.empty()) return nullptr;
  try {
    return std::make_unique<TsunamiGauges<Dim>>(gauges, g.get<double>("Still Water Level"), dx);
  } catch (const std::invalid_argument& e) {
    throw InputError(tsunamiPath + ": " + e.what());
  }
}

template <int Dim>
std::unique_ptr<RunUp<Dim>> runUpFromParameters(const Teuchos::ParameterList& probesList, double dx)
{
  const auto& r = probesList.sublist("Run-up");
  if (!r.get<bool>("Enabled")) return nullptr;
  const auto names = r.get<Teuchos::Array<std::string>>("Transect Names");
  const auto points = r.get<Teuchos::Array<double>>("Transect Points");
  if (Dim == 2 && (!names.empty() || !points.empty()))
    throw InputError("parameters '" + runUpPath +
                     "/Transect Names' and 'Transect Points' are for 3D runs; a 2D run "
                     "measures along axis 0; accepted: empty");
  if (Dim == 3 && names.empty())
    throw InputError("parameter '" + runUpPath + "/Transect Names' is empty; accepted in 3D: at least one transect");
  requireLength(points.size(), names.size() * 4, runUpPath + "/Transect Points", "x0, y0, x1, y1 per transect name");
  std::vector<RunUpTransect<Dim>> transects;
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    RunUpTransect<Dim> t;
    t.name = names[k];
    for (int a = 0; a < Dim - 1; ++a) {
      t.start[a] = points[4 * k + a];
      t.end[a] = points[4 * k + 2 + a];
    }
    t.halfWidth = r.get<double>("Half Width");
    transects.push_back(t);
  }
  try {
    return std::make_unique<RunUp<Dim>>(transects, dx);
  } catch (const std::invalid_argument& e) {
    throw InputError(runUpPath + ": " + e.what());
  }
}

template <int Dim>
ProbeRecorder<Dim>::ProbeRecorder(const Teuchos::ParameterList& probesList, double dx, double rho0, double gravity,
                                  double referenceHeight, const BuildingForceSetup& buildings)
    : pressure_(pressureProbesFromParameters<Dim>(probesList, dx)),
      levels_(waterLevelGaugesFromParameters<Dim>(probesList)),
      tsunami_(tsunamiGaugesFromParameters<Dim>(probesList, dx)),
      runUp_(runUpFromParameters<Dim>(probesList, dx)),
      pressureScale_(rho0 * gravity * referenceHeight),
      timeScale_(std::sqrt(gravity / referenceHeight)),
      height_(referenceHeight),
      interval_(probesList.get<double>("Sample Interval"))
{
  if (!buildings.buildings.empty() && probesList.sublist("Building Forces").get<bool>("Enabled")) {
    buildingSetup_ = buildings;
    BuildingTags<Dim> tags = BuildingTags<Dim>::field();
    if (!buildings.boxLower.empty()) {
      Point<Dim> lower, upper;
      for (int a = 0; a < Dim; ++a) {
        lower[a] = buildings.boxLower[a];
        upper[a] = buildings.boxUpper[a];
      }
      tags = BuildingTags<Dim>::box(lower, upper, buildings.boxMargin);
    }
    forces_ = std::make_unique<BuildingForces<Dim>>(static_cast<int>(buildings.indices), buildings.gradientScale,
                                                    buildings.nu, buildings.eta2, buildings.forceUnit, tags);
    peakForce_.assign(buildings.buildings.size(), 0.0);
    peakTime_.assign(buildings.buildings.size(), 0.0);
  }
}

template <int Dim>
ProbeRecorder<Dim>::~ProbeRecorder() = default;

template <int Dim>
void ProbeRecorder<Dim>::open(const std::string& directory, const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                              double restartTime)
{
  auto start = [&](const std::string& file, const std::vector<std::string>& cols) {
    const std::string path = directory + "/" + file;
    return std::make_unique<ProbeSeries>(restartTime >= 0.0
                                             ? ProbeSeries::resume(path, cols, interval_, restartTime, comm)
                                             : ProbeSeries(path, cols, interval_, comm));
  };
  if (pressure_) pressureSeries_ = start("pressure_sensors.csv", columns(pressure_->names(), "Pa", "p/(rho*g*H)"));
  if (levels_) levelSeries_ = start("water_levels.csv", columns(levels_->names(), "m", "h/H"));
  if (tsunami_) {
    std::vector<std::string> cols{"t*sqrt(g/H)"};
    for (const auto& n : tsunami_->names()) {
      for (const char* c : {" eta[m]", " depth[m]", " bed[m]"}) cols.push_back(n + c);
      for (int a = 0; a < Dim - 1; ++a) cols.push_back(n + " " + "UV"[a] + "[m/s]");
      cols.push_back(n + " M[m^3/s^2]");
    }
    tsunamiSeries_ = start("tsunami_gauges.csv", cols);
  }
  if (runUp_) {
    std::vector<std::string> cols{"t*sqrt(g/H)"};
    for (const auto& n : runUp_->names()) {
      cols.push_back(n + " run-up[m]");
      cols.push_back(n + " shoreline[m]");
    }
    runUpSeries_ = start("runup.csv", cols);
    runUpMaxima_.assign(runUp_->names().size(), -std::numeric_limits<double>::infinity());
  }
  if (forces_) {
    std::vector<std::string> cols{"t*sqrt(g/H)"};
    const char* axes = Dim == 3 ? "xyz" : "xz";
    for (const auto& [index, id] : buildingSetup_.buildings) {
      for (int a = 0; a < Dim; ++a) cols.push_back(id + " F" + axes[a] + "[N]");
      for (int a = 0; a < Dim; ++a) cols.push_back(id + " viscous F" + axes[a] + "[N]");
      for (int a = 0; a < 3; ++a) cols.push_back(id + " M" + "xyz"[a] + "[N m]");
    }
    forceSeries_ = start("building_forces.csv", cols);
  }
}

template <int Dim>
std::vector<std::string> ProbeRecorder<Dim>::files() const
{
  std::vector<std::string> f;
  if (pressure_) f.push_back("pressure_sensors.csv");
  if (levels_) f.push_back("water_levels.csv");
  if (tsunami_) f.push_back("tsunami_gauges.csv");
  if (runUp_) f.push_back("runup.csv");
  if (forces_) f.push_back("building_forces.csv");
  return f;
}

template <int Dim>
std::vector<std::pair<std::string, double>> ProbeRecorder<Dim>::runUpMaxima() const
{
  std::vector<std::pair<std::string, double>> out;
  if (!runUp_) return out;
  const auto names = runUp_->names();
  for (std::size_t t = 0; t < names.size(); ++t)
    out.emplace_back(Dim == 2 ? std::string("max run-up") : "max run-up " + names[t], runUpMaxima_[t]);
  return out;
}

template <int Dim>
std::vector<std::pair<std::string, double>> ProbeRecorder<Dim>::buildingForcePeaks() const
{
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t b = 0; b < peakForce_.size(); ++b) {
    const std::string name = "building " + buildingSetup_.buildings[b].second;
    out.emplace_back(name + ": peak horizontal force", peakForce_[b]);
    out.emplace_back(name + ": peak at t", peakTime_[b]);
  }
  return out;
}

template <int Dim>
void ProbeRecorder<Dim>::sample(const ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                const Kernel<Dim>& kernel, double time)
{
  auto record = [&](ProbeSeries& series, const std::vector<double>& si, double scale) {
    std::vector<double> row{time * timeScale_};
    row.insert(row.end(), si.begin(), si.end());
    for (double v : si) row.push_back(v / scale);
    series.record(time, row);
  };
  if (pressure_ && pressureSeries_->due(time))
    record(*pressureSeries_, pressure_->measure(particles, kernel), pressureScale_);
  if (levels_ && levelSeries_->due(time)) record(*levelSeries_, levels_->measure(particles, kernel), height_);
  if (tsunami_ && tsunamiSeries_->due(time)) {
    std::vector<double> row{time * timeScale_};
    for (const auto& r : tsunami_->measure(particles, kernel)) {
      row.insert(row.end(), {r.eta, r.depth, r.bed});
      row.insert(row.end(), r.velocity.begin(), r.velocity.end());
      double u2 = 0.0;  // the momentum flux h |U|^2 (per unit width, per unit density)
      for (double u : r.velocity) u2 += u * u;
      row.push_back(r.depth * u2);
    }
    tsunamiSeries_->record(time, row);
  }
  if (runUp_ && runUpSeries_->due(time)) {
    domain.updateGhosts({fields::position});
    std::vector<double> row{time * timeScale_};
    const auto readings = runUp_->measure(particles, domain.neighbors());
    for (std::size_t t = 0; t < readings.size(); ++t) {
      row.push_back(readings[t].elevation);
      row.push_back(readings[t].shoreline);
      if (readings[t].elevation > runUpMaxima_[t]) runUpMaxima_[t] = readings[t].elevation;
    }
    runUpSeries_->record(time, row);
  }
  if (forces_ && forceSeries_->due(time)) {
    domain.updateGhosts({fields::position, fields::velocity, fields::pressure, fields::density});
    const auto all = forces_->measure(particles, domain.neighbors(), kernel);
    std::vector<double> row{time * timeScale_};
    for (std::size_t b = 0; b < buildingSetup_.buildings.size(); ++b) {
      const BuildingForce<Dim>& f = all[static_cast<std::size_t>(buildingSetup_.buildings[b].first)];
      for (int a = 0; a < Dim; ++a) row.push_back(f.pressure[a] + f.viscous[a]);
      row.insert(row.end(), f.viscous.begin(), f.viscous.end());
      row.insert(row.end(), f.moment.begin(), f.moment.end());
      double horizontal = 0.0;
      for (int a = 0; a + 1 < Dim; ++a) horizontal += std::pow(f.pressure[a] + f.viscous[a], 2);
      if (std::sqrt(horizontal) > peakForce_[b]) {
        peakForce_[b] = std::sqrt(horizontal);
        peakTime_[b] = time;
      }
    }
    forceSeries_->record(time, row);
  }
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(ProbeRecorder)
template std::unique_ptr<PressureProbes<2>> pressureProbesFromParameters<2>(const Teuchos::ParameterList&, double);
template std::unique_ptr<PressureProbes<3>> pressureProbesFromParameters<3>(const Teuchos::ParameterList&, double);
template std::unique_ptr<TsunamiGauges<2>> tsunamiGaugesFromParameters<2>(const Teuchos::ParameterList&, double);
template std::unique_ptr<TsunamiGauges<3>> tsunamiGaugesFromParameters<3>(const Teuchos::ParameterList&, double);
template std::unique_ptr<RunUp<2>> runUpFromParameters<2>(const Teuchos::ParameterList&, double);
template std::unique_ptr<RunUp<3>> runUpFromParameters<3>(const Teuchos::ParameterList&, double);
template std::unique_ptr<WaterLevelGauges<2>> waterLevelGaugesFromParameters<2>(const Teuchos::ParameterList&);
template std::unique_ptr<WaterLevelGauges<3>> waterLevelGaugesFromParameters<3>(const Teuchos::ParameterList&);

}  // namespace nami
