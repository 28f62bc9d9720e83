#include "schemes/ProjectionScheme.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>

#include "input/ParameterSpec.hpp"
#include "operators/PressureGradient.hpp"

namespace nami {

void declareProjectionParameters(Teuchos::ParameterList& scheme)
{
  if (scheme.isParameter("Density Relaxation")) return;
  addNumber(scheme, "Density Relaxation", 0.0005, 0.0, 1.0,
            "alpha of the PPE source, seed eq. (9): weight of the density-invariance term (rho0 - rho)/dt^2");
  addNumber(scheme, "Eta Squared Factor", 0.01, 1e-8, 1.0,
            "eta^2 = factor * h^2 keeps the denominators of eq. (10) and of the viscosity away from zero");
  addNumber(scheme, "Surface Density Ratio", 0.95, 0.0, 1.0,
            "beta: a fluid particle with summation density below beta * rho0 is on the free surface (P = 0)");
  addEnum(scheme, "Free Surface Detector", "Density", {"Density", "Position Divergence"},
          "Which fluid particles are on the free surface (P = 0): Density: summation density below Surface "
          "Density Ratio * rho0; Position Divergence: the SPH divergence of position below Surface Divergence "
          "Ratio * Dim (E.-S. Lee et al. 2008), which disorder inside the fluid does not reach "
          "(operators/FreeSurface.hpp, doc/theory.md)");
  addNumber(scheme, "Surface Divergence Ratio", 0.75, 0.05, 1.0,
            "Free Surface Detector = Position Divergence: a fluid particle with div r below this times Dim is "
            "on the free surface (div r is Dim in the fluid's interior, about Dim/2 on a flat surface)");
  auto& correction = addSublist(
      scheme, "Kernel Correction",
      "ISPH and EISPH: kernel-gradient correction (Bonet & Lok 1999): the tensor L_i = M_i^-1, M_i = "
      "sum_j V_j (x_j - x_i) (x) grad_i W_ij, makes the SPH gradient and divergence exact for linear fields on "
      "any arrangement; the Laplacian takes its own tensor and is then exact for quadratic fields on the "
      "lattice (operators/KernelCorrection.hpp, doc/theory.md)");
  addBool(correction, "Gradient", false,
          "The corrector's pressure gradient L_i sum_j V_j (P_j - P_i) grad_i W_ij / rho_i instead of the "
          "symmetric, momentum-conserving form");
  addBool(correction, "Divergence", false, "div u* of the PPE source (eq. 13) with L_i");
  addBool(correction, "Laplacian", false,
          "The PPE coefficients (eq. 12) and the viscous term with r_ij . Lbar_ij r_ij for r_ij^2, Lbar_ij the "
          "pair's mean Laplacian tensor (the PPE matrix stays symmetric)");
  addNumber(correction, "Smallest Eigenvalue", 0.5, 0.05, 1.0,
            "The eigenvalues of M_i are held at or above this times their lattice value before inversion, so "
            "that a particle with an almost empty support (splash) is not corrected without bound; a particle "
            "at a flat free surface has about 0.5");
  addBool(scheme, "Clamp Negative Pressure", true,
          "Set negative fluid pressures to 0 (avoids tensile instability at the free surface)");
}

template <int Dim>
ProjectionSettings<Dim> projectionSettings(const SchemeSetup<Dim>& setup)
{
  const Teuchos::ParameterList& schemeList = setup.input.sublist("Scheme");
  const Teuchos::ParameterList& physics = setup.input.sublist("Physics");
  ProjectionSettings<Dim> ps;
  ps.poisson.referenceDensity = setup.referenceDensity;
  ps.poisson.densityRelaxation = schemeList.get<double>("Density Relaxation");
  ps.poisson.etaSquaredFactor = schemeList.get<double>("Eta Squared Factor");
  ps.poisson.surfaceDensityRatio = setup.freeSurface ? schemeList.get<double>("Surface Density Ratio") : 0.0;
  ps.poisson.gravity = setup.gravity;
  ps.kinematicViscosity = physics.get<double>("Kinematic Viscosity");
  if (physics.get<std::string>("Turbulence Model") == "Smagorinsky")
    ps.smagorinskyConstant = physics.get<double>("Smagorinsky Constant");
  if (physics.get<std::string>("Particle Shifting") == "Fickian") {
    ps.shifting.coefficient = physics.get<double>("Shifting Coefficient");
    ps.shifting.speed =
        physics.get<std::string>("Shifting Speed") == "Particle" ? ShiftingSpeed::Particle : ShiftingSpeed::Fastest;
    ps.shifting.nearSurface = physics.get<std::string>("Shifting Near Surface") == "Tangential"
                                  ? NearSurfaceShift::Tangential
                                  : NearSurfaceShift::None;
  }
  const Teuchos::ParameterList& contact = setup.input.sublist("Boundaries").sublist("Wall Contact");
  ps.wallContact.distance = contact.get<double>("Distance") * setup.particleSpacing;
  ps.wallContact.restitution = contact.get<double>("Restitution");
  ps.particleSpacing = setup.particleSpacing;
  ps.gradientScale = 1.0 / latticeGradientMoment(setup.kernel, setup.particleSpacing);
  if (setup.freeSurface && schemeList.get<std::string>("Free Surface Detector") == "Position Divergence")
    ps.surfaceDivergenceRatio = schemeList.get<double>("Surface Divergence Ratio");
  const Teuchos::ParameterList& correction = schemeList.sublist("Kernel Correction");
  ps.kernelCorrection.gradient = correction.get<bool>("Gradient");
  ps.kernelCorrection.divergence = correction.get<bool>("Divergence");
  ps.kernelCorrection.laplacian = correction.get<bool>("Laplacian");
  ps.kernelCorrection.smallestEigenvalue = correction.get<double>("Smallest Eigenvalue");
  ps.poisson.correctedDivergence = ps.kernelCorrection.divergence;
  ps.poisson.correctedLaplacian = ps.kernelCorrection.laplacian;
  const Teuchos::ParameterList& neighbors = setup.input.sublist("Neighbors");
  ps.pairGeometry = pairGeometryFromName(neighbors.get<std::string>("Pair Geometry"), Dim);
  return ps;
}

namespace {
int sweepsOf(const Teuchos::ParameterList& schemeList)
{
  return schemeList.isType<int>("Sweeps") ? schemeList.get<int>("Sweeps") : 1;
}
}  // namespace

template <int Dim>
ProjectionScheme<Dim>::ProjectionScheme(std::string name, const SchemeSetup<Dim>& setup,
                                        std::unique_ptr<PressureSolver<Dim>> solver)
    : name_(std::move(name)),
      sweeps_(sweepsOf(setup.input.sublist("Scheme"))),
      step_(setup.particles, setup.domain, setup.kernel, projectionSettings(setup), std::move(solver))
{
}

template <int Dim>
SummaryEntries ProjectionScheme<Dim>::summary() const
{
  const auto& comm = *step_.particles().comm();
  const ShiftReport& shifts = step_.shiftTotals();
  double largestShift = 0.0;
  long capped = 0;
  const long mineCapped = shifts.capped;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, shifts.largest, Teuchos::outArg(largestShift));
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, mineCapped, Teuchos::outArg(capped));
  long contacts = 0;
  const long mineContacts = step_.wallContacts();
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, mineContacts, Teuchos::outArg(contacts));
  const KernelCorrectionReport& correction = step_.kernelCorrectionTotals();
  const long mine[2] = {correction.fluidRows, correction.floored};
  long all[2] = {};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, mine, all);
  const long corrected = all[0], floored = all[1];
  const auto& settings = step_.settings();
  const KernelCorrectionSettings& kc = settings.kernelCorrection;
  std::string correctionNames;
  for (const auto& [on, name] : {std::pair{kc.gradient, "gradient"}, std::pair{kc.divergence, "divergence"},
                                 std::pair{kc.laplacian, "laplacian"}})
    if (on) correctionNames += (correctionNames.empty() ? "" : ", ") + std::string(name);
  if (correctionNames.empty()) correctionNames = "none";
  return {{"density relaxation", settings.poisson.densityRelaxation},
          {"sweeps", static_cast<long>(sweeps_)},
          {"shifting coefficient", settings.shifting.coefficient},
          {"largest shift / dx", largestShift / settings.particleSpacing},
          {"capped shifts", capped},
          {"wall contact distance / dx", settings.wallContact.distance / settings.particleSpacing},
          {"surface divergence ratio (0: the density detector)", settings.surfaceDivergenceRatio},
          {"wall contacts (fluid particle-steps)", contacts},
          {"kernel correction", correctionNames},
          {"kernel correction floored (fluid particle-steps)", floored},
          {"kernel correction fluid particle-steps", corrected}};
}

template ProjectionSettings<2> projectionSettings<2>(const SchemeSetup<2>&);
template ProjectionSettings<3> projectionSettings<3>(const SchemeSetup<3>&);
NAMI_INSTANTIATE_FOR_DIMENSIONS(ProjectionScheme)

}  // namespace nami
