#include "schemes/SchemeParameters.hpp"

#include "input/ParameterSpec.hpp"
#include "schemes/EisphSolver.hpp"
#include "schemes/IsphSolver.hpp"

namespace nami {

void declareSchemeParameters(Teuchos::ParameterList& valid)
{
  auto& scheme = addSublist(valid, "Scheme", "The incompressible SPH scheme (seed section 2)");
  addEnum(scheme, "Name", "EISPH", {"EISPH", "ISPH", "None"},
          "EISPH: fully explicit pressure, seed eq. (14); ISPH: pressure Poisson equation solved with Belos + "
          "Ifpack2, eq. (11); None: no time stepping (set-up and statistics only)");
  addNumber(scheme, "Density Relaxation", 0.0005, 0.0, 1.0,
            "alpha of the PPE source, seed eq. (9): weight of the density-invariance term (rho0 - rho)/dt^2");
  addNumber(scheme, "Eta Squared Factor", 0.01, 1e-8, 1.0,
            "eta^2 = factor * h^2 keeps the denominators of eq. (10) and of the viscosity away from zero");
  addNumber(scheme, "Surface Density Ratio", 0.95, 0.0, 1.0,
            "beta: a fluid particle with summation density below beta * rho0 is on the free surface (P = 0)");
  addBool(scheme, "Clamp Negative Pressure", true,
          "Set negative fluid pressures to 0 (avoids tensile instability at the free surface)");
  addInteger(scheme, "Sweeps", 1, 1, 1000, "EISPH: explicit sweeps of eq. (14) per step (research knob)");
  // The Dirichlet columns are eliminated (schemes/PressureMatrix.hpp): the
  // matrix is symmetric positive definite, so CG applies. The tolerance is
  // chosen from the suite's sweep (verification/cases/isph_tolerance): from
  // 1e-4 to 1e-10 the Lobovsky sensors match the experiment alike (RMS
  // 0.162-0.172 rho g H) and the still tank's errors do not order with the
  // tolerance; 1e-5 keeps a factor 10 below the loosest and is 1.5 times
  // cheaper than 1e-8.
  auto& solver = addSublist(scheme, "Linear Solver",
                            "ISPH: 'Type' is a Belos solver name (CG, GMRES, ...); every other entry goes to Belos "
                            "unchanged");
  solver.set("Type", std::string("CG"));
  solver.set("Convergence Tolerance", 1e-5);
  solver.set("Maximum Iterations", 1000);
  markFreeForm(solver);
  auto& preconditioner = addSublist(scheme, "Preconditioner",
                                    "ISPH: 'Type' is an Ifpack2 preconditioner name, 'MueLu' (algebraic multigrid, "
                                    "its parameters in the sublist 'MueLu', these defaults when it is not given; "
                                    "use it with GMRES: CG stagnates with it on 2 or more ranks) or "
                                    "'None'; for an Ifpack2 type every other entry goes to Ifpack2 unchanged "
                                    "(CHEBYSHEV: 'chebyshev: max eigenvalue' is 2 when not given, the Gershgorin "
                                    "bound of the Jacobi-scaled matrix)");
  // Chebyshev on the Jacobi-scaled rows: mat-vecs only, and as strong at any
  // rank count. Every row of D^-1 A has 1 on the diagonal and off-diagonal
  // magnitudes summing to at most 1 (the eliminated columns only remove
  // some), so by Gershgorin its spectrum lies in [0, 2]: with 2 as the
  // largest eigenvalue, no estimate is needed, and the Chebyshev polynomial
  // is positive on the whole spectrum, so the preconditioner is symmetric
  // positive definite as CG needs. (An estimate from a few power iterations
  // can fall short of the largest eigenvalue, and CG then breaks down.)
  preconditioner.set("Type", std::string("CHEBYSHEV"));
  preconditioner.set("chebyshev: degree", 6);
  preconditioner.set("chebyshev: max eigenvalue", 2.0);
  preconditioner.sublist("MueLu").setParameters(defaultMueLuParameters());

  markFreeForm(preconditioner);
}

std::string schemeName(const Teuchos::ParameterList& schemeList)
{
  return schemeList.get<std::string>("Name");
}

template <int Dim>
std::unique_ptr<PressureSolver<Dim>> makePressureSolver(const Teuchos::ParameterList& schemeList)
{
  const bool clamp = schemeList.get<bool>("Clamp Negative Pressure");
  if (schemeName(schemeList) == "ISPH")
    return std::make_unique<IsphSolver<Dim>>(schemeList.sublist("Linear Solver"), schemeList.sublist("Preconditioner"),
                                             clamp);
  return std::make_unique<EisphSolver<Dim>>(schemeList.get<int>("Sweeps"), clamp);
}

template std::unique_ptr<PressureSolver<2>> makePressureSolver<2>(const Teuchos::ParameterList&);
template std::unique_ptr<PressureSolver<3>> makePressureSolver<3>(const Teuchos::ParameterList&);

}  // namespace nami
