#pragma once
// The probes a deck asks for (Probes sublist), sampled at a fixed rate and
// written as CSV series in SI units and in the non-dimensional units of the
// experiments: t sqrt(g/H), p/(rho g H), h/H.
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

class ProbeSeries;
template <int Dim>
class PressureProbes;
template <int Dim>
class WaterLevelGauges;

/// The pressure sensors of a validated "Probes" sublist (normals normalised),
/// or null when it names none. Throws InputError for Positions or Normals of
/// the wrong length, a zero normal or a negative offset.
template <int Dim>
std::unique_ptr<PressureProbes<Dim>> pressureProbesFromParameters(const Teuchos::ParameterList& probesList, double dx);

/// The water-level gauges of a validated "Probes" sublist, or null when it
/// names none. Throws InputError for Positions of the wrong length or Top <= Bottom.
template <int Dim>
std::unique_ptr<WaterLevelGauges<Dim>> waterLevelGaugesFromParameters(const Teuchos::ParameterList& probesList);

template <int Dim>
class ProbeRecorder {
 public:
  /// Reads and checks the probes; throws InputError for inconsistent sensor
  /// or gauge lists. Writes nothing.
  ProbeRecorder(const Teuchos::ParameterList& probesList, double dx, double rho0, double gravity,
                double referenceHeight);
  ~ProbeRecorder();

  /// Starts the CSV series in `directory` or, for a restarted run
  /// (restartTime >= 0), continues the existing files.
  void open(const std::string& directory, const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
            double restartTime = -1.0);

  bool empty() const { return !pressure_ && !levels_; }
  /// Samples when a sample is due at `time` (collective).
  void sample(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel, double time);
  std::vector<std::string> files() const;

 private:
  std::unique_ptr<PressureProbes<Dim>> pressure_;
  std::unique_ptr<WaterLevelGauges<Dim>> levels_;
  std::unique_ptr<ProbeSeries> pressureSeries_;
  std::unique_ptr<ProbeSeries> levelSeries_;
  double pressureScale_;  // rho g H
  double timeScale_;      // sqrt(g / H)
  double height_;         // H
  double interval_;
};

}  // namespace nami
