#pragma once
// The stability guard: limits and warnings drawn from the stability maps of
// the verification suite (doc/verification/README.md, doc/theory.md §6), so
// that a default run stays inside the region found stable and an input that
// leaves it is told so before the run starts.
//
//  - The density relaxation alpha, for a scheme whose registration gives a
//    limit depending on depth (SchemeTraits; EISPH's long-wave mode grows
//    when alpha > (pi h / 2 H)^2 / 4): with Stability/Guard = Limit (the
//    default) a larger alpha is lowered to half of it; with Warn it is kept
//    and the run warns. Above an alpha the scheme's map found unstable
//    (ISPH: 0.1) the run warns.
//  - The time step: a CFL number beyond the scheme's stable one, a fixed dt
//    or a viscous number beyond what the maps found stable gets a warning
//    (the rule itself is the user's).
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

namespace nami {

/// Limits of the guard shared by every scheme; the scheme's own are in its
/// SchemeTraits (schemes/SchemeRegistry.hpp).
struct StabilityLimits {
  static constexpr double alphaSafety = 0.5;     ///< Limit lowers alpha to this fraction of the limit
  static constexpr double viscousNumber = 0.25;  ///< explicit viscous limit (stability_viscosity)
};

struct GuardOutcome {
  double densityRelaxation = 0.0;  ///< the alpha the run uses
  std::vector<std::string> notes;  ///< what was changed or is outside the stable region, one sentence each
};

/// From the validated input (Scheme, Time and Stability sublists), for the
/// run's scheme (a registered name), smoothing length, fluid depth and
/// reference velocity.
GuardOutcome applyStabilityGuard(const Teuchos::ParameterList& input, const std::string& scheme, double smoothingLength,
                                 double depth, double referenceVelocity);

}  // namespace nami
