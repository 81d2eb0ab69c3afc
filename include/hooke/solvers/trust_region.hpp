#pragma once
// Newton's method in a trust region on the step's incremental potential E (Steihaug and
// Toint's truncated CG), the last resort of a step before its dt is halved. Each iteration
// minimises E's quadratic model by CG preconditioned with W (J's absolute row sums), inside
// ||s||_W <= radius, and stops at the boundary when it meets a direction of negative
// curvature. An indefinite J is thus used as it is, not refused: where line-search Newton
// fails (directions that do not descend, Krylov solves broken by compressed springs), the
// iterates still go downhill, to a minimum of E and so to a root of the step.

#include "hooke/core/tpetra.hpp"
#include "hooke/solvers/newton_matrix.hpp"
#include "hooke/solvers/newton_report.hpp"

#include <Teuchos_RCP.hpp>

namespace hooke {

class StepProblem;

class TrustRegionSolver {
 public:
  /// `jacobian` is the Newton matrix, overwritten; `rtol`, `utol` and `length`
  /// are the Newton stopping tests' (StepProblem::convergenceRatio, and the update test:
  /// `Update Tolerance` against the median link length), `maxIterations` the cap on iterations.
  TrustRegionSolver(const StepProblem& problem, Teuchos::RCP<NewtonMatrix> jacobian, double rtol,
                    double utol, double length, int maxIterations);

  /// Solves from the guess in x (pins enforced on it); on return x holds the last accepted
  /// iterate, the root when converged. Needs problem.conservative().
  NewtonReport solve(Vector& x) const;

 private:
  const StepProblem& problem_;
  Teuchos::RCP<NewtonMatrix> jacobian_;
  double rtol_, utol_, length_;
  int maxIterations_;
};

}  // namespace hooke
