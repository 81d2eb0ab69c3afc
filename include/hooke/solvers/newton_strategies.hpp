#pragma once
// Hooke's Newton direction and line search, plugged into NOX as user-defined strategies.
//
// Direction (`Nonlinear Solver/Tangent`):
//   Exact      the full tangent; CG breaks down when compressed springs make J indefinite;
//   Projected  rotational stiffness clamped at zero: J is SPD, CG always applies;
//   On Demand  (default) exact first; if the Krylov solve breaks down (Belos throws) or
//              returns a direction that does not descend the incremental potential, that
//              Newton iteration is redone with the projected tangent.
// Before the projected tangent, a failed exact solve is solved again by the indefinite solver
// (`Nonlinear Solver/Indefinite Solver`: KLU2 or GMRES), which takes indefinite J as it is: the
// step then keeps Newton's quadratic convergence, and no step is cut where exact Newton works.
// A Krylov solve stopped at its iteration cap is not a failure: its iterate is used as an
// inexact Newton direction when it descends (the projected tangent has the same
// conditioning, so redoing it there would only fail again).
// The residual is never changed, so every choice converges to the same root of the step.
// Every direction is then corrected on the rigid translations of the free nodes (a Galerkin
// correction, d += T c with T^T J T c = -T^T (r + J d)): the Krylov solve's error no longer
// carries a net momentum, so a free network conserves momentum to round-off, not to the
// linear tolerance, and the correction can only reduce the error in J's norm.
//
// Forcing term (`Nonlinear Solver/Forcing Term`): each Krylov solve is asked for a relative
// residual eta_k. Constant: the Linear Solver's own tolerance every time. Eisenstat-Walker
// (their choice 2, with PETSc's constants but eta_0): eta_0 = 0.01, eta_k = (||r_k|| /
// ||r_k-1||)^1.618,
// kept above eta_k-1^1.618 when that exceeds 0.1 (so one lucky iteration does not force a
// tight solve), at most 0.9, never below the Linear Solver's tolerance. Early iterations, whose
// directions the next linearisation replaces anyway, are solved loosely; as Newton converges
// eta_k falls with the residual. The stopping test does not change, so neither does the root.
// Two things need the tight solve: the update test (a loose CG iterate from zero is shorter
// than the Newton correction, so it would accept too early), and progress once the residual
// stalls (round-off of stiff nodes): after an iteration that did not reduce ||r|| below 0.9 of
// its value, or once eta_k is within 1000x of the Linear Solver's tolerance, the rest of the
// solve uses that tolerance.
//
// Line search (`Nonlinear Solver/Line Search` = Energy): backtracking with the Armijo condition
// on the step's incremental potential E (gradient r, Hessian J), so Newton moves downhill
// towards a minimum, not to a saddle; where an effect is not conservative (dashpots along
// links) there is no such E and the merit is ||r||^2 / 2. When the change of E is below its
// round-off, the step is judged by the residual instead.

#include "hooke/problem/step_problem.hpp"
#include "hooke/solvers/newton_matrix.hpp"
#include "hooke/solvers/root_direct_solver.hpp"

#include <NOX_Abstract_Group.H>
#include <NOX_Direction_Generic.H>
#include <NOX_Direction_UserDefinedFactory.H>
#include <NOX_LineSearch_Generic.H>
#include <NOX_LineSearch_UserDefinedFactory.H>

#include <memory>
#include <string>

namespace hooke {

class PreconditionerReuse;

enum class TangentPolicy { Exact, Projected, OnDemand };

using LinearSolverFactory = Thyra::LinearOpWithSolveFactoryBase<double>;

/// `Nonlinear Solver/Forcing Term`: the relative tolerance of each Newton iteration's solve.
struct ForcingTerm {
  bool eisenstatWalker = true;
  double tolerance = 1e-10;  ///< the Linear Solver's own: Constant's, and EW's floor

  /// eta_k of iteration k >= 1 after eta_k-1 = `previous`, the residual having gone from
  /// `before` to `now`.
  double next(double previous, double before, double now) const;
  double first() const;
};

/// `Nonlinear Solver/Indefinite Solver`: none when the factory is null.
struct IndefiniteSolver {
  Teuchos::RCP<const LinearSolverFactory> factory;
  bool direct = false;  ///< a factorisation (refined iteratively), not a Krylov method
};

/// What the strategies did during one nonlinear solve.
struct NewtonCounters {
  int backtracks = 0;         ///< step-length reductions in the line search
  int projectedRetries = 0;   ///< Newton iterations redone with the projected tangent
  int inexactDirections = 0;  ///< directions from a Krylov solve stopped at its cap
  int indefiniteSolves = 0;   ///< Newton iterations solved again by the indefinite solver
  int watchdogSteps = 0;      ///< full steps taken with energy and residual at round-off
  double firstResidual = 0;   ///< ||r|| where the solve started
  /// Whether the last direction's Krylov solve converged to the Linear Solver's own tolerance
  /// (not only to a looser forcing term), with the tangent the policy names (not a projected
  /// retry): only then is its length the Newton correction's.
  bool linearSolveConverged = false;
  /// Every linear solve to the Linear Solver's tolerance: from the start of a tight retry, or
  /// from when the residual stalled or the forcing term neared that tolerance.
  bool tight = false;
  bool indefiniteAllowed = false;  ///< whether the indefinite solver may be used
  bool directFirst = false;        ///< a capped Krylov solve was redone directly: go direct first
  bool freshSolve = true;          ///< no line search has run in this solve yet
  std::string failure;             ///< why the last direction or line search failed, if it did

  void reset(bool tightSolves, bool allowIndefinite) {
    *this = NewtonCounters();
    tight = tightSolves;
    indefiniteAllowed = allowIndefinite;
  }
};

class TangentPolicyDirection : public NOX::Direction::Generic {
 public:
  /// `indefinite` solves J when the Krylov solve on it failed.
  /// `reuse` (may be null) is told of every Krylov solve, for the preconditioner it keeps.
  TangentPolicyDirection(StepProblem& problem, TangentPolicy policy, ForcingTerm forcing,
                         Teuchos::RCP<NewtonCounters> counters, Teuchos::RCP<NewtonMatrix> jacobian,
                         IndefiniteSolver indefinite, Teuchos::RCP<PreconditionerReuse> reuse,
                         const Teuchos::RCP<NOX::GlobalData>& globalData,
                         Teuchos::ParameterList& params);
  bool reset(const Teuchos::RCP<NOX::GlobalData>& gd, Teuchos::ParameterList& params) override;
  bool compute(NOX::Abstract::Vector& dir, NOX::Abstract::Group& grp,
               const NOX::Solver::Generic& solver) override;

 private:
  /// One Newton direction with the exact or projected tangent, by the group's Krylov solver or
  /// by the indefinite solver; "" on success, else why not.
  std::string solve(NOX::Abstract::Vector& dir, NOX::Abstract::Group& grp, bool projected,
                    bool indefinite);
  /// dir = -J^{-1} r by the indefinite solver, J the group's current matrix.
  NOX::Abstract::Group::ReturnType solveIndefinite(NOX::Abstract::Vector& dir,
                                                   const NOX::Abstract::Group& grp);
  /// The Galerkin correction of dir on the free nodes' rigid translations.
  void correctTranslations(NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) const;
  /// Sets this iteration's linear tolerance; `grp` has its residual.
  void setForcingTerm(const NOX::Abstract::Group& grp, const NOX::Solver::Generic& solver);

  StepProblem& problem_;
  TangentPolicy policy_;
  ForcingTerm forcing_;
  double eta_ = 0;       ///< this iteration's forcing term
  bool capped_ = false;  ///< the last solve's Krylov method stopped at its cap
  Teuchos::RCP<NewtonCounters> counters_;
  Teuchos::RCP<NewtonMatrix> jacobian_;  ///< the matrix the group solves with
  Teuchos::RCP<const LinearSolverFactory> indefiniteFactory_;
  bool indefiniteDirect_;
  Teuchos::RCP<PreconditionerReuse> reuse_;
  Teuchos::RCP<const Thyra::LinearOpBase<double>> indefiniteOp_;  ///< J as a CrsMatrix, for Thyra
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<double>> indefiniteSolver_;  ///< GMRES
  std::unique_ptr<RootDirectSolver> direct_;  ///< KLU2, when indefiniteDirect_
  Teuchos::RCP<Vector> scratch_, correction_;
  Teuchos::RCP<NOX::GlobalData> globalData_;  ///< where NOX keeps its solver statistics
  Teuchos::ParameterList* params_;
};

class EnergyLineSearch : public NOX::LineSearch::Generic {
 public:
  /// With `watchdog`, a full step that fails the test is taken anyway for a few iterations
  /// (Chamberlain, Powell, Lemarechal and Pedersen's watchdog), until E falls below its value
  /// where that began; if it does not, the search goes back there and backtracks.
  EnergyLineSearch(const StepProblem& problem, int maxBacktracks,
                   Teuchos::RCP<NewtonCounters> counters, bool watchdog);
  bool compute(NOX::Abstract::Group& grp, double& step, const NOX::Abstract::Vector& dir,
               const NOX::Solver::Generic& solver) override;

 private:
  double energy(const NOX::Abstract::Group& grp) const;
  /// Backtracking from `base` along `dir`; may begin a watchdog phase when `mayRelax`.
  bool search(NOX::Abstract::Group& grp, double& step, const NOX::Abstract::Group& base,
              const NOX::Abstract::Vector& dir, bool mayRelax);
  /// A full step of the watchdog phase, or the return to where it began.
  bool relaxedStep(NOX::Abstract::Group& grp, double& step, const NOX::Abstract::Group& old,
                   const NOX::Abstract::Vector& dir);

  const StepProblem& problem_;
  int maxBacktracks_;
  Teuchos::RCP<NewtonCounters> counters_;
  bool watchdog_;
  int relaxed_ = -1;       ///< full steps left in the watchdog phase; -1 outside one
  bool reverted_ = false;  ///< this solve went back to a watch point once
  Teuchos::RCP<NOX::Abstract::Group> watch_;  ///< where the phase began
  Teuchos::RCP<NOX::Abstract::Vector> watchDirection_;
  double watchEnergy_ = 0, watchSlope_ = 0;
};

/// NOX builds strategies through factories; these hand it ours.
class TangentPolicyFactory : public NOX::Direction::UserDefinedFactory {
 public:
  TangentPolicyFactory(StepProblem& problem, TangentPolicy policy, ForcingTerm forcing,
                       Teuchos::RCP<NewtonCounters> counters, Teuchos::RCP<NewtonMatrix> jacobian,
                       IndefiniteSolver indefinite, Teuchos::RCP<PreconditionerReuse> reuse)
      : problem_(problem),
        policy_(policy),
        forcing_(forcing),
        counters_(std::move(counters)),
        jacobian_(std::move(jacobian)),
        indefinite_(std::move(indefinite)),
        reuse_(std::move(reuse)) {}
  Teuchos::RCP<NOX::Direction::Generic> buildDirection(
      const Teuchos::RCP<NOX::GlobalData>& gd, Teuchos::ParameterList& params) const override;

 private:
  StepProblem& problem_;
  TangentPolicy policy_;
  ForcingTerm forcing_;
  Teuchos::RCP<NewtonCounters> counters_;
  Teuchos::RCP<NewtonMatrix> jacobian_;
  IndefiniteSolver indefinite_;
  Teuchos::RCP<PreconditionerReuse> reuse_;
};

class EnergyLineSearchFactory : public NOX::LineSearch::UserDefinedFactory {
 public:
  EnergyLineSearchFactory(const StepProblem& problem, int maxBacktracks,
                          Teuchos::RCP<NewtonCounters> counters, bool watchdog)
      : problem_(problem),
        maxBacktracks_(maxBacktracks),
        counters_(std::move(counters)),
        watchdog_(watchdog) {}
  Teuchos::RCP<NOX::LineSearch::Generic> buildLineSearch(
      const Teuchos::RCP<NOX::GlobalData>& gd, Teuchos::ParameterList& params) const override;

 private:
  const StepProblem& problem_;
  int maxBacktracks_;
  Teuchos::RCP<NewtonCounters> counters_;
  bool watchdog_;
};

}  // namespace hooke
