#pragma once
// Fickian particle shifting (Xu, Stansby & Laurence 2009; Lind, Xu, Stansby &
// Rogers 2012, JCP 231, eqs. 21-24). After the particles moved, each owned
// fluid particle i is displaced against the gradient of the particle
// concentration,
//
//   dr_i = -D grad C_i,   D = A h U dt,
//   grad C_i = sum_j (m_j / rho0) (1 + R (W_ij / W(dx))^n) grad_i W_ij,   R = 0.2, n = 4,
//
// over every neighbour (walls and dummies too, so that a fluid particle is
// not pushed into a wall). The volume is m_j / rho0, as in Lind's ISPH, whose
// density is rho0: with the summation density's m_j / rho_j the low density
// of the rows under a free surface (a truncated support, not a compression)
// would read as a concentration and push the rows below them inward. The
// bracket is Lind's tensile-instability term (after Monaghan 2000): it
// strengthens the push apart of close pairs. On a uniform lattice grad C_i = 0
// by symmetry: a lattice is not shifted; nor is a uniformly strained one.
//
// The speed U (ShiftingSpeed): Fastest (default) takes the fastest fluid
// particle's speed of this step for every particle (Xu et al.'s alpha = U_max
// dt), so D is one number per step; Particle takes each particle's own |u_i|
// (Skillen, Lind, Stansby & Rogers 2013, CMAME 265, eq. 13, who found A = 1-6
// insensitive), which makes the shift per distance travelled the same at any
// speed but vanishes at a stagnation point. In the Taylor-Green vortex the
// particles pile up exactly there (the inflow axis compresses the lattice as
// exp(-k U t)): with Particle and A = 2 both schemes blow up at dx = 1/50
// (density 1.5 rho0 at the stagnation point (1/4, 3/4), t = 0.74 s EISPH,
// 0.50 s ISPH), with Fastest no run does (verification/cases/taylor_green/
// case.py). Either way D <= A CFL h^2 under the CFL rule.
//
// Cap: |dr_i| <= 0.2 dx (shortened along its own direction), so that a
// particle about to collide with another does not jump past a neighbour in
// one step. In the Taylor-Green runs it shortened 4, 2 and 0 particle shifts of
// a whole run at dx = 1/25, 1/50, 1/100; in the 2D dam break about 1000 by
// t = 0.8 s.
//
// Free surface. A fluid particle on the PPE's surface rows (rho_i < beta
// rho0, or marked by the position-divergence detector; PressurePoisson.hpp)
// is not shifted: its concentration gradient is the missing half of its
// support and would push it out of the fluid. A fluid particle with a surface
// particle in its support (near-surface) is, with NearSurfaceShift::None (the
// default), not shifted either: only particles with a full support move.
// With Tangential it is shifted along the surface, dr_i -> (I - n n) dr_i
// (Lind 2012: no shift along the surface normal at the surface), with the
// outward normal taken as the direction from i to the surface particles it
// sees,
//   n_i ~ sum_{j surface} (x_j - x_i) W_ij,
// rather than from grad C_i itself (whose normal part is what is removed);
// without a usable normal a near-surface particle is not shifted. Along a
// thin film or a shoreline, where every particle is near the surface, the
// concentration falls towards the film's tip, and the tangential shift moves
// the water there: on the NTHMP 4 beach the still shoreline crept 0.2 m up
// the dry slope before the wave came and the run-up doubled
// (verification/findings.md). Deeper inside nothing is restricted. Tested:
// on a lattice block with free surfaces no particle farther than two supports
// from a corner moves under Tangential, though the unrestricted shift would
// push the second row outward; nearer a corner, where the surface turns,
// particles move along it; under None no surface or near-surface particle of
// a perturbed block moves, and the interior ones do
// (unit_tests/operators/ParticleShiftingTest.cpp).
// A disordered arrangement also has interior particles below beta rho0, which
// the PPE takes for surface as well; they are not shifted either (on a 50 x 50
// block perturbed by 0.2 dx: 467 particles, 2.4 times the outer row).
// In a closed periodic box beta = 0 and no particle is a surface particle.
//
// Fields carried to the new positions (Lind 2012): velocity and pressure get
// the first-order Taylor term,
//   phi_i += dr_i . (grad phi)_i,   (grad phi)_i = g sum_j V_j (phi_j - phi_i) grad_i W_ij,
// V_j = m_j / rho_j, the difference gradient of the eddy viscosity
// (EddyViscosity.hpp) with its lattice normalisation g = 1 /
// latticeGradientMoment, as in the corrector: exact for a linear field on the
// lattice, off by the disorder elsewhere and low by the missing share of a
// truncated support. On a block perturbed by 0.1 dx it leaves 3-6 % of a
// linear field's change |G| |dr| inside the fluid, 11-20 % near the surface
// (unit test). Not the renormalised gradient [sum_j V_j (phi_j - phi_i)
// grad_i W_ij] M_i^-1, M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (Bonet &
// Lok 1999), exact for a linear field on any arrangement: with it the 2D dam
// break with shifting blows up at the impact on the far wall in both schemes
// (verification/findings.md). The first-order term is a forward-Euler step
// with a central difference, which amplifies grid-scale noise where a large
// shift (the cap binds there) meets the steep gradients of an impact.
// Walls take part with their velocity (0) and their extrapolated pressure.
// The pressure matters for EISPH, which starts each step from the last one;
// for ISPH it is the initial guess, and in both it keeps the written pressure
// paired with the written positions. Boundary and surface particles keep
// their fields; density is recomputed at the next step. Every shift and
// gradient comes from the unshifted state; all are applied afterwards.
//
// All sums run over the neighbour list in its own order and the fastest speed
// is a max reduction, so the shift is the same to the bit at any rank count.
#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

/// Which speed U sets D = A h U dt.
enum class ShiftingSpeed { Fastest, Particle };

/// What a near-surface particle (a surface particle in its support) gets.
enum class NearSurfaceShift { Tangential, None };

/// What an input chooses.
struct ShiftingSettings {
  double coefficient = 0.0;                               ///< A; 0 = no shifting
  ShiftingSpeed speed = ShiftingSpeed::Fastest;           ///< U
  NearSurfaceShift nearSurface = NearSurfaceShift::None;  ///< the shift of a near-surface particle
};

/// Everything one shift needs.
struct FickianShiftParameters : ShiftingSettings {
  double spacing = 0.0;              ///< dx: the cap and W(dx) of the tensile term
  double referenceDensity = 1000.0;  ///< rho0: the volume m_j / rho0 of the concentration
  double surfaceDensity = 0.0;       ///< beta rho0: a fluid particle below it is on the free surface; 0 = none
  double gradientScale = 1.0;        ///< g = 1 / latticeGradientMoment, the normalisation of the Taylor gradients
  double maxShiftRatio = 0.2;        ///< |dr| <= maxShiftRatio dx
};

/// What one shift did on this rank.
struct ShiftReport {
  double speed = 0.0;    ///< Fastest: the U of D (all ranks); Particle: the largest |u_i| here (m/s)
  double largest = 0.0;  ///< largest |dr| (m)
  int shifted = 0;       ///< particles moved (non-zero dr)
  int capped = 0;        ///< particles whose shift the cap shortened
  int tangential = 0;    ///< near-surface particles shifted along the surface only
};

/// Accumulates one shift's report into a run's: largest and speed as maxima, counts summed.
void accumulate(ShiftReport& totals, const ShiftReport& shift);

/// Collective: shifts the owned fluid particles and carries velocity and
/// pressure (if the field exists) to their new positions. Needs position,
/// mass, kind, density, velocity and pressure on ghosts, and a neighbour list
/// valid at the current positions; leaves the ghosts stale (the next ghost
/// refresh or rebuild sees the total displacement since the last rebuild).
template <int Dim>
ShiftReport applyFickianShift(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop,
                              const FickianShiftParameters& parameters, double dt);

}  // namespace nami
