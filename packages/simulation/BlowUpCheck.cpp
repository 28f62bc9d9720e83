#include "simulation/BlowUpCheck.hpp"

#include <cmath>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>

namespace nami {

template <int Dim>
BlowUp checkForBlowUp(const ParticleSet<Dim>& particles, const BlowUpBounds& bounds)
{
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView u = particles.field(fields::velocity);
  const ConstFieldView p = particles.field(fields::pressure);
  const ConstFieldView rho = particles.field(fields::density);
  const ConstFieldView kind = particles.field(fields::kind);
  // Severity: 3 non-finite, 2 too fast, 1 too dense; ties go to the larger excess.
  int severity = 0;
  double excess = 0.0;
  int worst = -1;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    double speed2 = 0.0;
    bool finite = std::isfinite(p(i)) && std::isfinite(rho(i));
    for (int a = 0; a < Dim; ++a) {
      finite = finite && std::isfinite(x(i, a)) && std::isfinite(u(i, a));
      speed2 += u(i, a) * u(i, a);
    }
    int s = 0;
    double e = 0.0;
    if (!finite) {
      s = 3;
    } else if (speed2 > bounds.maxSpeed * bounds.maxSpeed) {
      s = 2;
      e = std::sqrt(speed2) / bounds.maxSpeed;
    } else if (rho(i) > bounds.maxDensity) {
      s = 1;
      e = rho(i) / bounds.maxDensity;
    }
    if (s > severity || (s == severity && s > 0 && e > excess)) {
      severity = s;
      excess = e;
      worst = i;
    }
  }
  const auto& comm = *particles.comm();
  // The global worst: highest severity, then largest excess, then lowest rank.
  const double key = severity > 0 ? severity * 1e6 + std::min(excess, 1e5) : 0.0;
  double best = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, key, Teuchos::outArg(best));
  BlowUp result;
  if (best == 0.0) return result;
  const int candidate = (key == best) ? comm.getRank() : comm.getSize();
  int owner = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, candidate, Teuchos::outArg(owner));
  std::string message;
  GlobalId id = -1;
  if (comm.getRank() == owner) {
    std::ostringstream os;
    os.precision(6);
    const int i = worst;
    id = particles.id(i);
    double speed2 = 0.0;
    for (int a = 0; a < Dim; ++a) speed2 += u(i, a) * u(i, a);
    if (severity == 3)
      os << "non-finite value";
    else if (severity == 2)
      os << "speed " << std::sqrt(speed2) << " m/s above the bound " << bounds.maxSpeed;
    else
      os << "density " << rho(i) << " kg/m^3 above the bound " << bounds.maxDensity;
    os << " at (";
    for (int a = 0; a < Dim; ++a) os << (a ? ", " : "") << x(i, a);
    os << "), pressure " << p(i) << " Pa";
    message = os.str();
  }
  Teuchos::broadcast(comm, owner, Teuchos::outArg(id));
  int length = static_cast<int>(message.size());
  Teuchos::broadcast(comm, owner, Teuchos::outArg(length));
  message.resize(length);
  if (length > 0) Teuchos::broadcast(comm, owner, length, &message[0]);
  result.found = true;
  result.id = id;
  result.reason = message;
  return result;
}

template BlowUp checkForBlowUp<2>(const ParticleSet<2>&, const BlowUpBounds&);
template BlowUp checkForBlowUp<3>(const ParticleSet<3>&, const BlowUpBounds&);

}  // namespace nami
