#pragma once
// What one nonlinear solve did: the numbers the run summary reports per step.

#include <string>
#include <vector>

namespace hooke {

struct NewtonReport {
  bool converged = false;
  std::string failure;                ///< why not, when not converged
  std::vector<double> residualNorms;  ///< ||r|| before the first and after each iteration
  std::vector<int> linearIterations;  ///< Krylov iterations of each Newton iteration
  int backtracks = 0;                 ///< line-search step reductions
  int projectedRetries = 0;           ///< iterations redone with the projected tangent
  int inexactDirections = 0;          ///< directions from a Krylov solve stopped at its cap
  int indefiniteSolves = 0;           ///< iterations solved again by the indefinite solver
  /// The answer is a saddle of the incremental potential, not a minimum: a CG probe of the
  /// exact J there broke down (negative curvature), and no other path found a minimum
  bool saddle = false;
  int indefiniteRetries = 0;   ///< failed solves redone with the indefinite solver
  int tightRetries = 0;        ///< failed solves with forcing terms redone with tight solves
  int trustRegionRetries = 0;  ///< failed solves redone by the trust-region method
  /// The last per-node residual measure (StepProblem::convergenceRatio): <= 1 when converged
  double convergenceRatio = 0;
  double assemblySeconds = 0;     ///< residual and matrix evaluations
  double linearSolveSeconds = 0;  ///< preconditioner set-up and Krylov solves
  double totalSeconds = 0;

  int iterations() const { return static_cast<int>(linearIterations.size()); }

  /// Adds a later solve of the same step: its outcome replaces this one's, counts add up.
  void append(const NewtonReport& later) {
    converged = later.converged;
    failure = later.failure;
    saddle = later.saddle;
    convergenceRatio = later.convergenceRatio;
    residualNorms.insert(residualNorms.end(), later.residualNorms.begin(),
                         later.residualNorms.end());
    linearIterations.insert(linearIterations.end(), later.linearIterations.begin(),
                            later.linearIterations.end());
    backtracks += later.backtracks;
    projectedRetries += later.projectedRetries;
    inexactDirections += later.inexactDirections;
    indefiniteSolves += later.indefiniteSolves;
    indefiniteRetries += later.indefiniteRetries;
    tightRetries += later.tightRetries;
    trustRegionRetries += later.trustRegionRetries;
    assemblySeconds += later.assemblySeconds;
    linearSolveSeconds += later.linearSolveSeconds;
    totalSeconds += later.totalSeconds;
  }
};

}  // namespace hooke
