#pragma once
// The projection schemes of the seed (EISPH, ISPH and any other way of
// solving the same pressure Poisson rows): a ProjectionStep with the
// PressureSolver that makes the scheme. A package that brings a new solver
// for the rows registers a SchemeEntry whose factory returns
//   std::make_unique<ProjectionScheme<Dim>>("MyName", setup, std::make_unique<MySolver<Dim>>(...));
// and declares the shared parameters with declareProjectionParameters.
#include <memory>
#include <string>

#include "schemes/ProjectionStep.hpp"
#include "schemes/Scheme.hpp"

namespace nami {

/// The parameters every projection scheme reads from the Scheme sublist
/// (Density Relaxation, Eta Squared Factor, Surface Density Ratio, Clamp
/// Negative Pressure); declared once however many schemes call it.
void declareProjectionParameters(Teuchos::ParameterList& schemeList);

/// The step's settings from a setup: the Scheme sublist's rows, and the
/// Physics sublist's viscosity, turbulence model and shifting.
template <int Dim>
ProjectionSettings<Dim> projectionSettings(const SchemeSetup<Dim>& setup);

template <int Dim>
class ProjectionScheme : public Scheme<Dim> {
 public:
  ProjectionScheme(std::string name, const SchemeSetup<Dim>& setup, std::unique_ptr<PressureSolver<Dim>> solver);

  std::string name() const override { return name_; }
  void initialize() override { step_.initialize(); }
  void resume(const SchemeScalars&) override { step_.resume(); }
  StepReport advance(double dt) override { return step_.advance(dt); }
  double largestEddyViscosity() const override { return step_.largestEddyViscosity(); }
  std::size_t bytes() const override { return step_.pressureBytes() + step_.pairGeometryBytes(); }
  /// density relaxation, sweeps, shifting coefficient, largest shift / dx, capped shifts.
  SummaryEntries summary() const override;

  ProjectionStep<Dim>& step() { return step_; }

 private:
  std::string name_;
  int sweeps_;
  ProjectionStep<Dim> step_;
};

}  // namespace nami
