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
  double assemblySeconds = 0;         ///< residual and matrix evaluations
  double linearSolveSeconds = 0;      ///< preconditioner set-up and Krylov solves
  double totalSeconds = 0;

  int iterations() const { return static_cast<int>(linearIterations.size()); }
};

}  // namespace hooke
