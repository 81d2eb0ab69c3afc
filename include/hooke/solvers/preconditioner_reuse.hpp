#pragma once
// When a preconditioner built for an earlier Jacobian serves the next ones. MueLu's hierarchy
// (aggregates, prolongators, the products R A P of every level) costs several whole CG solves to
// build, while Newton's matrices change little from one iteration to the next, and from one
// time step to the next; and CG asks of its preconditioner only that it be symmetric positive
// definite, not that it be built from the matrix it solves. So the hierarchy is kept, and built
// anew only once it has gone stale: when a Krylov solve with it takes more than `growth` times
// the iterations per decade of residual reduction of the first solve after it was built, or
// stops without converging. Newton's directions (solvers/newton_strategies.hpp) report each
// solve; the MueLu factory (solvers/linear_solver.cpp) asks before each one.

#include <cmath>

namespace hooke {

class PreconditionerReuse {
 public:
  /// The factor of growth past which a kept preconditioner is built anew (> 1).
  static constexpr double kGrowth = 2.0;

  /// Whether the factory is to build anew rather than keep what it holds.
  bool stale() const { return stale_; }
  /// The factory built anew.
  void built() {
    stale_ = false;
    baseline_ = 0;
    ++builds_;
  }
  /// A Krylov solve with the preconditioner took `iterations` to a relative residual of
  /// `reduction`; `converged`: it reached its tolerance.
  void solved(int iterations, double reduction, bool converged) {
    if (!converged) {
      stale_ = true;
      return;
    }
    // A solve that had nothing to do says nothing of the preconditioner.
    if (iterations <= 0 || !(reduction > 0 && reduction < 1)) return;
    const double rate = iterations / -std::log10(reduction);
    if (baseline_ == 0)
      baseline_ = rate;
    else if (rate > kGrowth * baseline_)
      stale_ = true;
  }
  /// How many preconditioners the factory built.
  int builds() const { return builds_; }

 private:
  bool stale_ = true;
  double baseline_ = 0;  ///< iterations per decade of the first solve after the last build
  int builds_ = 0;
};

}  // namespace hooke
