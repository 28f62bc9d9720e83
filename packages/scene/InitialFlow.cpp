#include "scene/InitialFlow.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"

namespace nami {

namespace {
const char* taylorGreen = "Taylor-Green";
const char* uniform = "Uniform";

bool asks(const Teuchos::ParameterList& scene, const char* name)
{
  return scene.get<std::string>(name) == taylorGreen;
}

double blockSide(const Teuchos::ParameterList& scene, int axis)
{
  const auto& block = scene.sublist("Block");
  return block.get<Teuchos::Array<double>>("Upper Corner")[axis] -
         block.get<Teuchos::Array<double>>("Lower Corner")[axis];
}
}  // namespace

void declareInitialFlowParameters(Teuchos::ParameterList& scene, int dim)
{
  addEnum(scene, "Initial Velocity", "Zero", {"Zero", uniform, taylorGreen},
          "Fluid velocity at t = 0: at rest, Uniform Velocity everywhere (a current), or the Taylor-Green vortex u = "
          "-U cos(kx) sin(ky), v = U sin(kx) "
          "cos(ky) with k = 2 pi / L on a Block square in x and y of side L (x, y from its lower corner); with "
          "Initial Pressure = Taylor-Green, p = -(rho0 U^2 / 4)(cos 2kx + cos 2ky)");
  addPoint(scene, "Uniform Velocity", Teuchos::Array<double>(dim, 0.0), dim,
           "Initial Velocity = Uniform: the fluid's velocity at t = 0 (m/s)");
  auto& tg = addSublist(scene, taylorGreen, "The Taylor-Green vortex (Initial Velocity or Pressure = Taylor-Green)");
  addNumber(tg, "Velocity Amplitude", 1.0, 1e-9, 1e9, "U (m/s)");
}

void requireInitialFlowFits(const Teuchos::ParameterList& scene)
{
  const bool velocity = asks(scene, "Initial Velocity"), pressure = asks(scene, "Initial Pressure");
  if (!velocity && !pressure) return;
  const std::string which =
      velocity ? "parameter 'Nami/Scene/Initial Velocity'" : "parameter 'Nami/Scene/Initial Pressure'";
  if (scene.get<std::string>("Type") != "Block")
    throw InputError(which + " = 'Taylor-Green' needs Scene/Type = 'Block' (the vortex fills the block), got '" +
                     scene.get<std::string>("Type") + "'");
  const double lx = blockSide(scene, 0), ly = blockSide(scene, 1);
  if (!(std::abs(lx - ly) <= 1e-9 * std::abs(lx))) {
    std::ostringstream os;
    os << which << " = 'Taylor-Green' needs a Block square in x and y (one wavenumber k = 2 pi / L); "
       << "'Nami/Scene/Block' is " << lx << " by " << ly << " m";
    throw InputError(os.str());
  }
}

template <int Dim>
void setInitialFlow(ParticleSet<Dim>& particles, const Teuchos::ParameterList& scene)
{
  if (scene.get<std::string>("Initial Velocity") == uniform) {
    const auto v = scene.get<Teuchos::Array<double>>("Uniform Velocity");
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    const FieldView u = particles.field(fields::velocity);
    for (int i = 0; i < particles.numOwned(); ++i)
      if (kind(i) == static_cast<double>(ParticleKind::Fluid))
        for (int a = 0; a < Dim; ++a) u(i, a) = v[a];
  }
  const bool velocity = asks(scene, "Initial Velocity"), pressure = asks(scene, "Initial Pressure");
  if (!velocity && !pressure) return;
  const auto lower = scene.sublist("Block").get<Teuchos::Array<double>>("Lower Corner");
  const double k = 2.0 * M_PI / blockSide(scene, 0);
  const double U = scene.sublist(taylorGreen).get<double>("Velocity Amplitude");
  const double pressureScale = -0.25 * scene.get<double>("Reference Density") * U * U;
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const FieldView u = particles.field(fields::velocity);
  const FieldView p = particles.field(fields::pressure);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    const double kx = k * (x(i, 0) - lower[0]), ky = k * (x(i, 1) - lower[1]);
    if (velocity) {
      u(i, 0) = -U * std::cos(kx) * std::sin(ky);
      u(i, 1) = U * std::sin(kx) * std::cos(ky);
    }
    if (pressure) p(i) = pressureScale * (std::cos(2.0 * kx) + std::cos(2.0 * ky));
  }
}

template void setInitialFlow<2>(ParticleSet<2>&, const Teuchos::ParameterList&);
template void setInitialFlow<3>(ParticleSet<3>&, const Teuchos::ParameterList&);

}  // namespace nami
