// WCSPH as a registered scheme (schemes/SchemeRegistry.hpp): its parameters
// in the Scheme sublist, its traits and its factory. The defaults are those
// of the DualSPHysics dam break Nami is compared with
// (verification/cases/dam_break_lobovsky): c0 = 20 sqrt(g H), CFL 0.2,
// Fourtakas delta = 0.1, artificial viscosity alpha = 0.01, Verlet with an
// Euler step every 40, particles excluded outside 700-1300 kg/m^3 (RhopOut).
#include <cmath>

#include <Teuchos_ParameterList.hpp>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"
#include "schemes/SchemeRegistry.hpp"
#include "wcsph/WcsphScheme.hpp"

namespace nami {

namespace {
void declareWcsphParameters(Teuchos::ParameterList& scheme)
{
  addNumber(scheme, "Sound Speed Factor", 20.0, 1.0, 1000.0,
            "WCSPH: c0 = factor * sqrt(|g| H), H the reference height (Probes/Reference Height, else the initial "
            "fluid height); 10-20 keeps density variations near 1 % (Monaghan 1994)");
  addNumber(scheme, "Acoustic CFL Number", 0.2, 1e-3, 1.0,
            "WCSPH: dt <= number * min(sqrt(h / |a|max), h / (c0 + |u|max)) (DualSPHysics' rule)");
  addNumber(scheme, "Density Diffusion", 0.1, 0.0, 1.0,
            "WCSPH: delta of the delta-SPH density diffusion with Fourtakas et al.'s (2019) hydrostatic correction");
  addNumber(scheme, "Artificial Viscosity", 0.01, 0.0, 1.0,
            "WCSPH: alpha of Monaghan's (1992) artificial viscosity, beside Physics/Kinematic Viscosity");
  Teuchos::Array<double> limits(2);
  limits[0] = 0.7;
  limits[1] = 1.3;
  addPoint(scheme, "Density Limits", limits, 2,
           "WCSPH: a fluid particle whose density leaves [lower, upper] rho0 is excluded from the run and counted "
           "('particles excluded by density' in the summary), as DualSPHysics' RhopOut (700-1300 kg/m^3 for water); "
           "{0, 0} keeps every particle");
  addInteger(scheme, "Verlet Euler Interval", 40, 1, 100000,
             "WCSPH: every this many Verlet steps an Euler step (and the first step), as DualSPHysics' VerletSteps");
}

template <int Dim>
std::unique_ptr<Scheme<Dim>> makeWcsph(const SchemeSetup<Dim>& setup)
{
  const Teuchos::ParameterList& scheme = setup.input.sublist("Scheme");
  const Teuchos::ParameterList& physics = setup.input.sublist("Physics");
  std::vector<std::string> problems;
  if (physics.get<std::string>("Turbulence Model") != "None")
    problems.push_back("parameter 'Nami/Physics/Turbulence Model' = '" + physics.get<std::string>("Turbulence Model") +
                       "' is not available with Scheme/Name = WCSPH; accepted: 'None'");
  if (physics.get<std::string>("Particle Shifting") != "None")
    problems.push_back("parameter 'Nami/Physics/Particle Shifting' = '" +
                       physics.get<std::string>("Particle Shifting") +
                       "' is not available with Scheme/Name = WCSPH; accepted: 'None'");
  double g = 0.0;
  for (int a = 0; a < Dim; ++a) g += setup.gravity[a] * setup.gravity[a];
  g = std::sqrt(g);
  if (g * setup.referenceHeight <= 0.0)
    problems.push_back("Scheme/Name = WCSPH sets c0 from sqrt(|g| H), which is 0 here (Physics/Gravity " +
                       std::to_string(g) + " m/s^2, reference height " + std::to_string(setup.referenceHeight) +
                       " m); accepted: a run with gravity and a fluid height");
  const auto limits = scheme.get<Teuchos::Array<double>>("Density Limits");
  if (!(limits[0] == 0.0 && limits[1] == 0.0) && !(limits[0] >= 0.0 && limits[0] < 1.0 && limits[1] > 1.0))
    problems.push_back("parameter 'Nami/Scheme/Density Limits' = {" + numberText(limits[0]) + ", " +
                       numberText(limits[1]) + "}; accepted: {lower, upper} with 0 <= lower < 1 < upper, or {0, 0}");
  if (!problems.empty()) throw InputError(problems);
  WcsphSettings settings;
  settings.state.referenceDensity = setup.referenceDensity;
  settings.state.soundSpeed = scheme.get<double>("Sound Speed Factor") * std::sqrt(g * setup.referenceHeight);
  settings.cflNumber = scheme.get<double>("Acoustic CFL Number");
  settings.densityDiffusion = scheme.get<double>("Density Diffusion");
  settings.artificialViscosity = scheme.get<double>("Artificial Viscosity");
  settings.eulerInterval = scheme.get<int>("Verlet Euler Interval");
  settings.densityLower = limits[0];
  settings.densityUpper = limits[1];
  settings.kinematicViscosity = physics.get<double>("Kinematic Viscosity");
  return std::make_unique<WcsphScheme<Dim>>(setup, settings);
}

SchemeEntry wcsphEntry()
{
  SchemeEntry e;
  e.name = "WCSPH";
  e.description =
      "weakly compressible SPH (Tait equation, delta-SPH density diffusion, Verlet), as DualSPHysics; "
      "wcsph/WcsphScheme.hpp";
  e.declareParameters = declareWcsphParameters;
  e.make2 = makeWcsph<2>;
  e.make3 = makeWcsph<3>;
  // The advective Time/CFL Number never binds: the acoustic limit is at
  // least c0 / U >= 10 times smaller. Its own stability map is to come.
  e.traits.stableCflNumber = 1.0;
  // The previous step's velocity and density, the rates: 2 (Dim + 1) doubles in 3D.
  e.traits.bytesPerParticle = [](const Teuchos::ParameterList&, double) { return 8.0 * 8.0; };
  return e;
}

const SchemeRegistration registration(wcsphEntry());
}  // namespace

}  // namespace nami
