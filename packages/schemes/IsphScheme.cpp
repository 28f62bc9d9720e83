// ISPH as a registered scheme (SchemeRegistry.hpp): the projection step with
// IsphSolver (Belos + Ifpack2 or MueLu), its solver parameters, and what its
// stability map found.
#include <Teuchos_ParameterList.hpp>

#include "input/ParameterSpec.hpp"
#include "schemes/IsphSolver.hpp"
#include "schemes/ProjectionScheme.hpp"
#include "schemes/SchemeRegistry.hpp"

namespace nami {

namespace {
template <int Dim>
std::unique_ptr<Scheme<Dim>> makeIsph(const SchemeSetup<Dim>& setup)
{
  const Teuchos::ParameterList& list = setup.input.sublist("Scheme");
  return std::make_unique<ProjectionScheme<Dim>>(
      "ISPH", setup,
      std::make_unique<IsphSolver<Dim>>(list.sublist("Linear Solver"), list.sublist("Preconditioner"),
                                        list.get<bool>("Clamp Negative Pressure")));
}

void declareIsphParameters(Teuchos::ParameterList& scheme)
{
  declareProjectionParameters(scheme);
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

// The matrix (values 8 bytes and column indices 4 per entry) and the Krylov vectors (GMRES: Num Blocks + 1, else about
// 5).
double isphBytesPerParticle(const Teuchos::ParameterList& scheme, double latticeNeighbours)
{
  const auto& solver = scheme.sublist("Linear Solver");
  const int vectors = solver.isType<int>("Num Blocks") ? solver.get<int>("Num Blocks") + 1 : 5;
  return 12.0 * latticeNeighbours + 8.0 * vectors;
}

SchemeEntry isphEntry()
{
  SchemeEntry e;
  e.name = "ISPH";
  e.description = "pressure Poisson equation solved with Belos + Ifpack2, eq. (11)";
  e.declareParameters = declareIsphParameters;
  e.make2 = makeIsph<2>;
  e.make3 = makeIsph<3>;
  // stability_cfl (dam break): stable at 0.3, blew up at 0.5; stability_tsunami
  // (breaking solitary wave): stable at 0.1, energy created at 0.2;
  // stability_alpha: stable to 0.1.
  e.traits.stableCflNumber = 0.1;
  e.traits.stableDensityRelaxation = 0.1;
  e.traits.bytesPerParticle = isphBytesPerParticle;
  e.traits.storesPairGeometry = true;
  return e;
}

const SchemeRegistration registration(isphEntry());
}  // namespace

}  // namespace nami
