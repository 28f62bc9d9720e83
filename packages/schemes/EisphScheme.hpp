#pragma once
// EISPH as a registered scheme (SchemeRegistry.hpp): the projection step
// with EisphSolver, its Sweeps parameter, and what its stability map found.
namespace nami {

/// (pi h / 2 H)^2 / 4: the largest density relaxation alpha for which the
/// explicit update of eq. (14) keeps the long-wave mode of a fluid column of
/// depth H from growing (doc/theory.md §6, verification case stability_alpha).
double eisphDensityRelaxationLimit(double smoothingLength, double depth);

/// Advective CFL number found stable on every map: stability_cfl (the dam
/// break) stable at 0.2, blew up at 0.3; stability_tsunami (the breaking
/// solitary wave) stable at 0.15, energy created at 0.2.
inline constexpr double eisphStableCflNumber = 0.15;

}  // namespace nami
