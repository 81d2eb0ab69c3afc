#pragma once
// Newton's method for one step's r(X) = 0: NOX's line-search-based solver over the step
// problem's Thyra model, with the linear solves of the `Linear Solver` list.

#include "hooke/problem/step_problem.hpp"
#include "hooke/solvers/newton_matrix.hpp"
#include "hooke/solvers/newton_report.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

namespace NOX {
namespace Solver {
class Generic;
}
namespace Thyra {
class Group;
class Vector;
}  // namespace Thyra
}  // namespace NOX

namespace hooke {

class PreconditionerReuse;

struct NewtonCounters;
class TrustRegionSolver;
enum class TangentPolicy;

/// The `Nonlinear Solver` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validNonlinearSolverParameters();

class NewtonSolver {
 public:
  /// `params` is the validated `Nonlinear Solver` sublist, `linearSolver` the `Linear Solver`
  /// one; `linkLength` (Network::linkLengthScale) is the length the `Update Tolerance` measures
  /// a node near the origin against; `reuse` (may be null) is told of every Krylov solve, for
  /// the preconditioner the linear solver keeps (buildLinearSolverFactory).
  NewtonSolver(Teuchos::RCP<StepProblem> problem, const Teuchos::ParameterList& params,
               const Teuchos::ParameterList& linearSolver, double linkLength,
               const Teuchos::RCP<PreconditionerReuse>& reuse = Teuchos::null);
  ~NewtonSolver();

  /// Solves from the guess in x; on return x holds the last iterate (the root when converged).
  NewtonReport solve(Vector& x);
  /// Whether solveByTrustRegion() may be used (Trust-Region Iterations > 0, and every effect
  /// conservative).
  bool hasTrustRegion() const { return trustRegion_ != nullptr; }
  /// The same by the trust-region method (TrustRegionSolver): the last resort of a step
  /// whose Newton solves failed from both initial guesses.
  NewtonReport solveByTrustRegion(Vector& x);

 private:
  struct StatusTests;

  /// One NOX solve from guess_: with forcing terms or every solve tight, with or without the
  /// indefinite solver.
  NewtonReport attempt(bool tight, bool allowIndefinite);
  /// Whether a CG probe of the exact J at x finds negative curvature.
  bool atSaddle(const Vector& x);
  Teuchos::RCP<const Vector> solution() const;

  Teuchos::RCP<StepProblem> problem_;
  Teuchos::RCP<NewtonCounters> counters_;
  Teuchos::RCP<Thyra::LinearOpBase<double>> W_;  ///< the Newton matrix, refilled in place
  Teuchos::RCP<NewtonMatrix> jacobian_;          ///< W_, for Hooke's own solvers
  Teuchos::RCP<Teuchos::ParameterList> noxParams_;
  Teuchos::RCP<Vector> guess_;
  std::unique_ptr<TrustRegionSolver> trustRegion_;  ///< null when turned off
  bool hasIndefiniteSolver_ = false;
  bool looseForcing_ = false;  ///< Eisenstat-Walker forcing terms in first attempts
  TangentPolicy tangent_;
  Teuchos::RCP<NOX::Thyra::Vector> noxGuess_;
  Teuchos::RCP<NOX::Thyra::Group> group_;
  std::unique_ptr<StatusTests> tests_;
  Teuchos::RCP<NOX::Solver::Generic> solver_;
  Teuchos::RCP<NewtonReport> current_;
};

}  // namespace hooke
