#include "simulation/StabilityGuard.hpp"

#include <cmath>
#include <sstream>

#include "schemes/SchemeRegistry.hpp"

namespace nami {

GuardOutcome applyStabilityGuard(const Teuchos::ParameterList& input, const std::string& scheme, double smoothingLength,
                                 double depth, double referenceVelocity)
{
  const auto& schemeList = input.sublist("Scheme");
  const auto& timeList = input.sublist("Time");
  const std::string mode = input.sublist("Stability").get<std::string>("Guard");
  const SchemeTraits& traits = schemeRegistry().find(scheme).traits;
  GuardOutcome out;
  out.densityRelaxation = schemeList.get<double>("Density Relaxation");
  if (mode == "Off") return out;
  const bool limit = mode == "Limit";

  if (traits.densityRelaxationLimit && depth > 0.0) {
    const double alphaMax = traits.densityRelaxationLimit(smoothingLength, depth);
    if (out.densityRelaxation > alphaMax) {
      std::ostringstream os;
      os << "'Nami/Scheme/Density Relaxation' = " << out.densityRelaxation << " exceeds " << scheme << "'s limit "
         << alphaMax << " for the fluid depth H = " << depth << " m (h = " << smoothingLength << " m)";
      if (limit) {
        out.densityRelaxation = StabilityLimits::alphaSafety * alphaMax;
        os << "; lowered to " << out.densityRelaxation << " (Stability/Guard = Limit; 'Warn' keeps it)";
      } else {
        os << "; a slowly growing long-wave mode is expected (Stability/Guard = Warn)";
      }
      out.notes.push_back(os.str());
    }
  }
  if (out.densityRelaxation > traits.stableDensityRelaxation) {
    std::ostringstream os;
    os << "'Nami/Scheme/Density Relaxation' = " << out.densityRelaxation << " is above "
       << traits.stableDensityRelaxation << ", the largest " << scheme << " alpha found stable (verification case "
       << "stability_alpha)";
    out.notes.push_back(os.str());
  }
  const double cfl = timeList.get<double>("CFL Number");
  const double cflMax = traits.stableCflNumber;
  const double fixed = timeList.get<double>("Fixed Time Step");
  if (fixed > 0.0) {
    const double dtMax = referenceVelocity > 0.0 ? cflMax * smoothingLength / referenceVelocity : 0.0;
    if (dtMax > 0.0 && fixed > dtMax) {
      std::ostringstream os;
      os << "'Nami/Time/Fixed Time Step' = " << fixed << " s is above " << dtMax << " s, the largest " << scheme
         << " CFL number found stable (" << cflMax << ") at the reference velocity " << referenceVelocity << " m/s";
      out.notes.push_back(os.str());
    }
  } else if (cfl > cflMax) {
    std::ostringstream os;
    os << "'Nami/Time/CFL Number' = " << cfl << " is above " << cflMax << ", the largest found stable for " << scheme
       << " (verification case stability_cfl)";
    out.notes.push_back(os.str());
  }
  const double viscous = timeList.get<double>("Viscous Number");
  if (viscous > StabilityLimits::viscousNumber) {
    std::ostringstream os;
    os << "'Nami/Time/Viscous Number' = " << viscous << " is above " << StabilityLimits::viscousNumber
       << ", the explicit viscous limit found stable (verification case stability_viscosity)";
    out.notes.push_back(os.str());
  }
  return out;
}

}  // namespace nami
