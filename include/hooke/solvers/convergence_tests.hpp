#pragma once
// Newton's stopping tests, judged node by node (docs/robustness.md, "When a step has
// converged"). A global norm relative to the first residual lets a few heavy, stiff or far
// nodes set the scale for all, so that the others stop far from the root and the answer
// depends on the partition; and each retry of a step would be judged against its own start.
// These tests depend only on the iterate, never on where Newton started.

#include "hooke/problem/step_problem.hpp"

#include <NOX_StatusTest_Generic.H>

namespace hooke {

struct NewtonCounters;

/// Whether the move from `previous` to `x` is, at every node k, at most
/// step * (reach + 16 eps |x_k|): the update test's bound (reach = Update Tolerance x the
/// network's link length), shared by Newton and the trust region. Collective.
bool movedWithin(const Vector& x, const Vector& previous, double step, double reach);

/// Full steps a solve may take while both the energy and the residual are at round-off.
constexpr int kRoundoffWatchdogSteps = 5;
/// Where a step's energy change is at round-off, the residual norm is what judges it; but stiff
/// nodes hold ||r|| at their own round-off while others are still far from the root (a 1e12
/// penalty leaves ~1e-8 that no step removes). So a step from `current` to `trial` that does
/// not double it is taken anyway, a few times a solve: true if so, and counted in `taken`.
inline bool roundoffWatchdog(double trial, double current, int& taken) {
  if (!(trial <= 2 * current) || taken >= kRoundoffWatchdogSteps) return false;
  ++taken;
  return true;
}

/// Converged when StepProblem::convergenceRatio is at most 1: at every free node, |r_k| within
/// rtol of the size of the terms it is made of. Also checked at Newton's starting point, so a
/// step that starts at its root is accepted as it is.
class NodeResidualTest : public NOX::StatusTest::Generic {
 public:
  NodeResidualTest(const StepProblem& problem, double rtol);
  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver,
                                          NOX::StatusTest::CheckType type) override;
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override;
  /// The last measure: at most 1 when converged.
  double ratio() const { return ratio_; }

 private:
  const StepProblem& problem_;
  double rtol_;
  double ratio_ = 0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

/// Converged when the last full Newton correction d (before the line search shortened it) moved
/// no node k by more than utol * length + 16 eps |x_k|: the root is then within that of every
/// node, measured against the network's own link length, and against the round-off of the
/// node's own coordinates (a node at 1e9 cannot be placed closer than 1e-7), so one far node
/// stops nobody else. Only after a linear solve that converged: a capped Krylov solve says
/// nothing about the distance. Where the residual test cannot be met because the residual is
/// at its round-off (stiff penalties, coordinates far from the origin), this test ends Newton.
class NodeUpdateTest : public NOX::StatusTest::Generic {
 public:
  NodeUpdateTest(Teuchos::RCP<const NewtonCounters> counters, double utol, double length);
  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver,
                                          NOX::StatusTest::CheckType type) override;
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override;

 private:
  Teuchos::RCP<const NewtonCounters> counters_;
  double utol_, length_;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace hooke
