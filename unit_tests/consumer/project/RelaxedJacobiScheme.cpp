// A scheme from outside the Nami tree: EISPH's explicit pressure update done
// as k weighted Jacobi sweeps of the same pressure Poisson rows,
//
//   P_i <- (1 - w) P_i + w (B_i + sum_j A_ij P_j) / sum_j A_ij,   k times a step,
//
// with the wall pressure re-extrapolated after each sweep. w = 1 and k = 1 is
// EISPH; more sweeps carry the pressure further per step, towards ISPH's
// solution of the rows. Built against an installed Nami (find_package), it
// registers itself as "Relaxed Jacobi" when the library is loaded
// (Run/Scheme Libraries), so that a deck runs it with the installed driver.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "input/ParameterSpec.hpp"
#include "schemes/BoundaryPressure.hpp"
#include "schemes/EisphScheme.hpp"
#include "schemes/PressureLevel.hpp"
#include "schemes/PressureSolver.hpp"
#include "schemes/ProjectionScheme.hpp"
#include "schemes/SchemeRegistry.hpp"

namespace {
using namespace nami;

template <int Dim>
class RelaxedJacobiSolver : public PressureSolver<Dim> {
 public:
  RelaxedJacobiSolver(int sweeps, double weight) : sweeps_(sweeps), weight_(weight) {}
  std::string name() const override { return "Relaxed Jacobi"; }
  std::size_t bytes() const override { return next_.capacity() * sizeof(double); }

  PressureSolveStats solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const PressurePoisson<Dim>& rows,
                           bool) override
  {
    const int n = rows.numRows();
    next_.resize(n);
    for (int sweep = 0; sweep < sweeps_; ++sweep) {
      const FieldView p = particles.field(fields::pressure);
      for (int i = 0; i < n; ++i) {
        next_[i] = p(i);
        if (rows.row(i) == PressureRow::Surface) next_[i] = 0.0;
        if (rows.row(i) != PressureRow::Fluid) continue;
        double sumA = 0.0, sumAP = 0.0;
        rows.forEachFluidCoefficient(i, [&](int j, double a) {
          sumA += a;
          sumAP += a * p(j);
        });
        const double jacobi = sumA != 0.0 ? (rows.source(i) + sumAP) / sumA : 0.0;
        next_[i] = std::max(0.0, (1.0 - weight_) * p(i) + weight_ * jacobi);
      }
      for (int i = 0; i < n; ++i) p(i) = next_[i];
      domain.updateGhosts({fields::pressure});
      if (rows.hasDirichletRows())
        applyBoundaryPressure(particles, domain, rows);
      else
        removeMeanPressure(particles);
    }
    return PressureSolveStats{sweeps_, 0.0};
  }

 private:
  int sweeps_;
  double weight_;
  std::vector<double> next_;
};

template <int Dim>
std::unique_ptr<Scheme<Dim>> makeRelaxedJacobi(const SchemeSetup<Dim>& setup)
{
  const Teuchos::ParameterList& list = setup.input.sublist("Scheme");
  return std::make_unique<ProjectionScheme<Dim>>(
      "Relaxed Jacobi", setup,
      std::make_unique<RelaxedJacobiSolver<Dim>>(list.get<int>("Relaxed Jacobi Sweeps"),
                                                 list.get<double>("Relaxed Jacobi Weight")));
}

SchemeEntry relaxedJacobiEntry()
{
  SchemeEntry e;
  e.name = "Relaxed Jacobi";
  e.description = "EISPH's update as k weighted Jacobi sweeps a step (consumer package, doc/extending.md)";
  e.declareParameters = [](Teuchos::ParameterList& scheme) {
    declareProjectionParameters(scheme);
    addInteger(scheme, "Relaxed Jacobi Sweeps", 3, 1, 100, "Relaxed Jacobi: sweeps k per step");
    addNumber(scheme, "Relaxed Jacobi Weight", 0.8, 0.05, 1.0, "Relaxed Jacobi: weight w of each sweep");
  };
  e.make2 = makeRelaxedJacobi<2>;
  e.make3 = makeRelaxedJacobi<3>;
  // An explicit update like EISPH's: its limits, until a stability map of its own says more.
  e.traits.stableCflNumber = eisphStableCflNumber;
  e.traits.densityRelaxationLimit = eisphDensityRelaxationLimit;
  return e;
}

const SchemeRegistration registration(relaxedJacobiEntry());
}  // namespace
