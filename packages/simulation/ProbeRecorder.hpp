#pragma once
// The probes a deck asks for (Probes sublist), sampled at a fixed rate and
// written as CSV series in SI units and in the non-dimensional units of the
// experiments: t sqrt(g/H), p/(rho g H), h/H.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"

namespace nami {

class ProbeSeries;
template <int Dim>
class PressureProbes;
template <int Dim>
class WaterLevelGauges;
template <int Dim>
class RunUp;
template <int Dim>
class TsunamiGauges;
template <int Dim>
class BuildingForces;

/// The pressure sensors of a validated "Probes" sublist (normals normalised),
/// or null when it names none. Throws InputError for Positions or Normals of
/// the wrong length, a zero normal or a negative offset.
template <int Dim>
std::unique_ptr<PressureProbes<Dim>> pressureProbesFromParameters(const Teuchos::ParameterList& probesList, double dx);

/// The water-level gauges of a validated "Probes" sublist, or null when it
/// names none. Throws InputError for Positions of the wrong length or Top <= Bottom.
template <int Dim>
std::unique_ptr<WaterLevelGauges<Dim>> waterLevelGaugesFromParameters(const Teuchos::ParameterList& probesList);

/// The tsunami gauges of a validated "Probes" sublist, or null when it names
/// none. Throws InputError for Positions of the wrong length or Top <= Bottom.
template <int Dim>
std::unique_ptr<TsunamiGauges<Dim>> tsunamiGaugesFromParameters(const Teuchos::ParameterList& probesList, double dx);

/// The run-up probe of a validated "Probes" sublist, or null when not
/// Enabled. Throws InputError for transects in 2D, none in 3D, Transect
/// Points of the wrong length or a transect of zero length.
template <int Dim>
std::unique_ptr<RunUp<Dim>> runUpFromParameters(const Teuchos::ParameterList& probesList, double dx);

/// What the building forces need from the run (BuildingForces.hpp): the
/// standing buildings' indices and ids, and the scheme's pair constants.
struct BuildingForceSetup {
  std::vector<std::pair<long long, std::string>> buildings;  ///< by index; none: no forces
  long long indices = 0;                                     ///< building indices in the file (features)
  /// A Tank's obstacle (building 1) by its box, grown by `boxMargin`
  /// (BuildingTags::box); empty: fields::building tags the buildings.
  std::vector<double> boxLower, boxUpper;
  double boxMargin = 0.0;
  double gradientScale = 1.0, nu = 0.0, eta2 = 0.0, forceUnit = 1.0;
};

template <int Dim>
class ProbeRecorder {
 public:
  /// Reads and checks the probes; throws InputError for inconsistent sensor
  /// or gauge lists. Writes nothing.
  ProbeRecorder(const Teuchos::ParameterList& probesList, double dx, double rho0, double gravity,
                double referenceHeight, const BuildingForceSetup& buildings = {});
  ~ProbeRecorder();

  /// Starts the CSV series in `directory` or, for a restarted run
  /// (restartTime >= 0), continues the existing files.
  void open(const std::string& directory, const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
            double restartTime = -1.0);

  bool empty() const { return !pressure_ && !levels_ && !tsunami_ && !runUp_; }
  /// Samples when a sample is due at `time` (collective). The run-up refreshes
  /// the ghosts' positions of `domain` (the particles' domain) first.
  void sample(const ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const Kernel<Dim>& kernel, double time);
  std::vector<std::string> files() const;
  /// "max run-up" (2D) or "max run-up <transect>" (3D) with the highest
  /// run-up sampled so far (m); empty without the run-up probe.
  std::vector<std::pair<std::string, double>> runUpMaxima() const;
  /// Per building: "building <id>: peak horizontal force" (N) and "... at t" (s),
  /// over this run's samples; empty without building forces.
  std::vector<std::pair<std::string, double>> buildingForcePeaks() const;

 private:
  std::unique_ptr<PressureProbes<Dim>> pressure_;
  std::unique_ptr<WaterLevelGauges<Dim>> levels_;
  std::unique_ptr<ProbeSeries> pressureSeries_;
  std::unique_ptr<ProbeSeries> levelSeries_;
  std::unique_ptr<TsunamiGauges<Dim>> tsunami_;
  std::unique_ptr<ProbeSeries> tsunamiSeries_;
  std::unique_ptr<RunUp<Dim>> runUp_;
  std::unique_ptr<ProbeSeries> runUpSeries_;
  std::vector<double> runUpMaxima_;
  BuildingForceSetup buildingSetup_;
  std::unique_ptr<BuildingForces<Dim>> forces_;
  std::unique_ptr<ProbeSeries> forceSeries_;
  std::vector<double> peakForce_, peakTime_;
  double pressureScale_;  // rho g H
  double timeScale_;      // sqrt(g / H)
  double height_;         // H
  double interval_;
};

}  // namespace nami
