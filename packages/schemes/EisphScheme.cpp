#include "schemes/EisphScheme.hpp"

#include <cmath>

#include <Teuchos_ParameterList.hpp>

#include "input/ParameterSpec.hpp"
#include "schemes/EisphSolver.hpp"
#include "schemes/ProjectionScheme.hpp"
#include "schemes/SchemeRegistry.hpp"

namespace nami {

double eisphDensityRelaxationLimit(double smoothingLength, double depth)
{
  const double q = M_PI * smoothingLength / (2.0 * depth);
  return q * q / 4.0;
}

namespace {
template <int Dim>
std::unique_ptr<Scheme<Dim>> makeEisph(const SchemeSetup<Dim>& setup)
{
  const Teuchos::ParameterList& list = setup.input.sublist("Scheme");
  return std::make_unique<ProjectionScheme<Dim>>(
      "EISPH", setup,
      std::make_unique<EisphSolver<Dim>>(list.get<int>("Sweeps"), list.get<bool>("Clamp Negative Pressure")));
}

SchemeEntry eisphEntry()
{
  SchemeEntry e;
  e.name = "EISPH";
  e.description = "fully explicit pressure, seed eq. (14)";
  e.declareParameters = [](Teuchos::ParameterList& scheme) {
    declareProjectionParameters(scheme);
    addInteger(scheme, "Sweeps", 1, 1, 1000, "EISPH: explicit sweeps of eq. (14) per step (research knob)");
  };
  e.make2 = makeEisph<2>;
  e.make3 = makeEisph<3>;
  e.traits.stableCflNumber = eisphStableCflNumber;
  e.traits.densityRelaxationLimit = eisphDensityRelaxationLimit;
  e.traits.storesPairGeometry = true;
  return e;
}

const SchemeRegistration registration(eisphEntry());
}  // namespace

}  // namespace nami
