#pragma once
// The stability guard: limits and warnings drawn from the stability maps of
// the verification suite (doc/verification/README.md, doc/theory.md §6), so
// that a default run stays inside the region found stable and an input that
// leaves it is told so before the run starts.
//
//  - EISPH's density relaxation: the explicit update of eq. (14) has a
//    long-wave mode in a column of depth H that grows when
//    alpha > (pi h / 2 H)^2 / 4. With Stability/Guard = Limit (the default)
//    a larger alpha is lowered to half of that; with Warn it is kept and
//    the run warns. ISPH has no such depth-dependent limit; above the alpha
//    its map found stable (0.1) it warns.
//  - The time step: a CFL number, a fixed dt or a viscous number beyond what
//    the maps found stable gets a warning (the rule itself is the user's).
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

namespace nami {

/// (pi h / 2 H)^2 / 4: EISPH's largest stable alpha for a column of depth H.
double eisphDensityRelaxationLimit(double smoothingLength, double depth);

/// Largest values the stability maps found stable (with a margin); see the
/// stability cases of verification/cases/.
struct StabilityLimits {
  static constexpr double alphaSafety = 0.5;  ///< Limit lowers alpha to this fraction of the limit
  /// Advective CFL (stability_cfl, dam break through the impact): EISPH
  /// stable at 0.2 and blew up at 0.3; ISPH stable at 0.5, blew up at 0.75.
  static constexpr double eisphCflNumber = 0.2;
  static constexpr double isphCflNumber = 0.5;
  static double cflNumber(const std::string& scheme) { return scheme == "ISPH" ? isphCflNumber : eisphCflNumber; }
  static constexpr double viscousNumber = 0.25;         ///< explicit viscous limit (stability_viscosity)
  static constexpr double isphDensityRelaxation = 0.1;  ///< ISPH's largest stable alpha (stability_alpha)
};

struct GuardOutcome {
  double densityRelaxation = 0.0;  ///< the alpha the run uses
  std::vector<std::string> notes;  ///< what was changed or is outside the stable region, one sentence each
};

/// From the validated input (Scheme, Time and Stability sublists), for the
/// run's scheme, smoothing length, fluid depth and reference velocity.
GuardOutcome applyStabilityGuard(const Teuchos::ParameterList& input, const std::string& scheme, double smoothingLength,
                                 double depth, double referenceVelocity);

}  // namespace nami
