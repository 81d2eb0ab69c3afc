#include "hooke/solvers/newton_strategies.hpp"

#include "hooke/solvers/preconditioner_reuse.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/solvers/convergence_tests.hpp"
#include "hooke/solvers/preconditioner_reuse.hpp"

#include <NOX_Abstract_Group.H>
#include <NOX_Abstract_Vector.H>
#include <NOX_GlobalData.H>
#include <NOX_Solver_Generic.H>
#include <NOX_Thyra_Vector.H>
#include <NOX_SolverStats.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cmath>

namespace hooke {

namespace {
constexpr double kArmijo = 1e-4;  // the sufficient-decrease fraction of the line search
// Full steps a watchdog phase may take before E must have fallen below where it began.
constexpr int kRelaxedSteps = 8;
/// Below this fraction of its first value, a residual's 2-norm may be round-off of stiff nodes.
constexpr double kFallen = 1e-8;
/// Iterative refinements of an indefinite solve that missed its tolerance.
constexpr int kRefinements = 3;
/// Eisenstat-Walker choice 2 as PETSc sets it (-snes_ksp_ew) for eta_max, gamma, alpha and the
/// safeguard's threshold. eta_0 is tighter than PETSc's 0.3: a Newton iteration here costs
/// about seven CG iterations besides its solve (assembly, translation correction, line search,
/// stopping test), and 0.01 saved a third of them at equal CG work on the peers' lattice at
/// 10x the explicit time step (and matched 0.3 at 100x and 1000x).
constexpr double kEta0 = 0.01, kEtaMax = 0.9, kGamma = 1.0, kThreshold = 0.1;
const double kAlpha = (1 + std::sqrt(5.0)) / 2;
/// A residual that falls by less than this in an iteration has stalled.
constexpr double kStalled = 0.9;
/// A forcing term within this factor of the Linear Solver's tolerance becomes that tolerance.
constexpr double kNearFloor = 1e3;

using Extract =
    Thyra::TpetraOperatorVectorExtraction<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;
}  // namespace

double ForcingTerm::first() const {
  return eisenstatWalker ? std::max(kEta0, tolerance) : tolerance;
}

double ForcingTerm::next(double previous, double before, double now) const {
  if (!eisenstatWalker || !(before > 0)) return tolerance;
  double eta = kGamma * std::pow(now / before, kAlpha);
  const double floor = kGamma * std::pow(previous, kAlpha);
  if (floor > kThreshold) eta = std::max(eta, floor);
  return std::clamp(eta, tolerance, std::max(kEtaMax, tolerance));
}

TangentPolicyDirection::TangentPolicyDirection(
    StepProblem& problem, TangentPolicy policy, ForcingTerm forcing,
    Teuchos::RCP<NewtonCounters> counters, Teuchos::RCP<NewtonMatrix> jacobian,
    IndefiniteSolver indefinite, Teuchos::RCP<PreconditionerReuse> reuse,
    const Teuchos::RCP<NOX::GlobalData>& globalData, Teuchos::ParameterList& params)
    : problem_(problem),
      policy_(policy),
      forcing_(forcing),
      counters_(std::move(counters)),
      jacobian_(std::move(jacobian)),
      indefiniteFactory_(std::move(indefinite.factory)),
      indefiniteDirect_(indefinite.direct),
      reuse_(std::move(reuse)),
      scratch_(Teuchos::rcp(new Vector(problem.dofMap()))),
      correction_(Teuchos::rcp(new Vector(problem.dofMap()))),
      globalData_(globalData),
      params_(&params) {}

bool TangentPolicyDirection::reset(const Teuchos::RCP<NOX::GlobalData>& globalData,
                                   Teuchos::ParameterList& params) {
  globalData_ = globalData;
  params_ = &params;
  return true;
}

std::string TangentPolicyDirection::solve(NOX::Abstract::Vector& dir, NOX::Abstract::Group& grp,
                                          bool projected, bool indefinite) {
  if (projected != problem_.projectedTangent()) {
    problem_.setProjectedTangent(projected);
    // The group caches J; setting x again is the way to make it recompute.
    const auto x = grp.getX().clone();
    grp.setX(*x);
  }
  counters_->linearSolveConverged = false;
  capped_ = false;
  bool capped = false;
  // A Krylov solve that breaks down or gives no usable direction may owe it to a kept
  // preconditioner (one built from an indefinite J is not positive definite): built anew next.
  const auto failed = [&](std::string why) {
    if (reuse_ && !indefinite) reuse_->solved(0, 1.0, false);
    return why;
  };
  try {
    if (grp.computeF() != NOX::Abstract::Group::Ok) return "residual evaluation failed";
    if (grp.computeJacobian() != NOX::Abstract::Group::Ok) return "matrix assembly failed";
    const auto status =
        indefinite ? solveIndefinite(dir, grp)
                   : grp.computeNewton(params_->sublist("Newton").sublist("Linear Solver"));
    if (!indefinite) {
      dir = grp.getNewton();
      auto& statistics = *globalData_->getNonConstSolverStatistics();
      grp.logLastLinearSolveStats(statistics);
      if (reuse_)
        reuse_->solved(statistics.linearSolve.lastLinearSolve_NumIterations,
                       statistics.linearSolve.lastLinearSolve_AchievedTolerance,
                       status == NOX::Abstract::Group::Ok);
    }
    if (status == NOX::Abstract::Group::NotConverged)
      capped = true;
    else if (status != NOX::Abstract::Group::Ok)
      return failed("the linear solve failed");
  } catch (const RankError&) {
    throw;  // a defect on another rank (a direct solve runs on rank 0): not a breakdown
  } catch (const std::runtime_error& e) {
    // Belos's breakdowns reach here as Thyra::CatastrophicSolveFailure, Ifpack2's as
    // std::runtime_error; a logic error or bad_alloc is a defect and goes on up.
    return failed(std::string("the linear solve broke down: ") + e.what());
  }
  correctTranslations(dir, grp);
  const double slope = dir.innerProduct(grp.getF());
  if (!std::isfinite(slope)) return failed("the Newton direction is not finite");
  // With an incremental potential, a Newton step must go downhill: r . d < 0.
  if (problem_.conservative() && slope > 0)
    return failed(std::string(capped ? "the capped Krylov solve's" : "the Newton") +
                  " direction does not descend the incremental potential");
  if (capped) {
    // Without a potential, a capped direction must at least reduce the linearised residual.
    if (!problem_.conservative()) {
      const auto& stats = globalData_->getSolverStatistics()->linearSolve;
      if (!(stats.lastLinearSolve_AchievedTolerance < 1))
        return failed("the Krylov solve stopped at its cap without reducing the residual");
    }
    capped_ = true;
  }
  // Only a tight solve with the tangent the policy names gives the Newton correction: a
  // projected retry's correction of an exact-tangent step is short in the stiff directions it
  // clamps (a 1e12 lattice on 2 ranks stopped 4.5e-4 L from its root on one).
  // A direct solve is always tight.
  counters_->linearSolveConverged =
      !capped && (eta_ <= forcing_.tolerance || (indefinite && indefiniteDirect_)) &&
      (!projected || policy_ == TangentPolicy::Projected);
  return "";
}

void TangentPolicyDirection::setForcingTerm(const NOX::Abstract::Group& grp,
                                            const NOX::Solver::Generic& solver) {
  if (solver.getNumIterations() == 0) {
    eta_ = counters_->tight ? forcing_.tolerance : forcing_.first();
  } else if (!counters_->tight) {
    const double before = solver.getPreviousSolutionGroup().getNormF(), now = grp.getNormF();
    eta_ = forcing_.next(eta_, before, now);
    // The rest of the solve is tight once ||r|| stalls (shortened steps count too: at round-off
    // the line search backtracks on noise), or near the floor, so that its last correction
    // can end it by the update test without a tight iteration more (100x the explicit step on
    // the peers' lattice: 17 -> 14 Newton and 1552 -> 1280 CG iterations for 3 steps).
    counters_->tight = !(now < kStalled * before) || eta_ <= kNearFloor * forcing_.tolerance;
  }
  if (counters_->tight) eta_ = forcing_.tolerance;
  params_->sublist("Newton").sublist("Linear Solver").set("Tolerance", eta_);
}

NOX::Abstract::Group::ReturnType TangentPolicyDirection::solveIndefinite(
    NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) {
  auto& d = dynamic_cast<NOX::Thyra::Vector&>(dir);
  const auto& f = dynamic_cast<const NOX::Thyra::Vector&>(grp.getF());
  const auto dt = Extract::getTpetraVector(d.getThyraRCPVector());
  const auto rt = Extract::getConstTpetraVector(f.getThyraRCPVector());
  const double tolerance =
      indefiniteDirect_
          ? forcing_.tolerance
          : params_->sublist("Newton").sublist("Linear Solver").get("Tolerance", 1e-10);
  const double rNorm = rt->norm2();
  const auto xt = Extract::getConstTpetraVector(
      dynamic_cast<const NOX::Thyra::Vector&>(grp.getX()).getThyraRCPVector());
  const Teuchos::RCP<CrsMatrix> J = jacobian_->points(*xt);
  int iterations = 1;
  double achieved = HUGE_VAL;
  if (indefiniteDirect_) {
    // J's values are new at every iteration: gathered and factored again. The achieved
    // ||r + J d|| is checked and improved by iterative refinement on the same factors: LU
    // without scaling loses digits on matrices whose entries span many decades (a 1e12
    // penalty beside unit masses).
    if (!direct_) direct_ = std::make_unique<RootDirectSolver>(J, indefiniteFactory_);
    direct_->factor();
    direct_->solve(*rt, *dt);
    dt->scale(-1.0);
    for (int refinement = 0;; ++refinement) {
      jacobian_->apply(*dt, *scratch_);
      scratch_->update(1.0, *rt, 1.0);  // r + J d
      achieved = scratch_->norm2() / rNorm;
      if (!(achieved > tolerance) || refinement == kRefinements) break;
      direct_->solve(*scratch_, *correction_);
      dt->update(-1.0, *correction_, 1.0);
      ++iterations;
    }
  } else {
    if (!indefiniteSolver_) {
      indefiniteOp_ = Thyra::tpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(
          problem_.get_x_space(), problem_.get_f_space(), J);
      indefiniteSolver_ = indefiniteFactory_->createOp();
    }
    // J's values are new at every iteration: the solver is preconditioned again.
    Thyra::initializeOp<double>(*indefiniteFactory_, indefiniteOp_, indefiniteSolver_.ptr());
    Thyra::assign(d.getThyraRCPVector().ptr(), 0.0);
    Thyra::SolveCriteria<double> criteria(
        Thyra::SolveMeasureType(Thyra::SOLVE_MEASURE_NORM_RESIDUAL, Thyra::SOLVE_MEASURE_NORM_RHS),
        tolerance);
    const auto status =
        Thyra::solve<double>(*indefiniteSolver_, Thyra::NOTRANS, f.getThyraVector(),
                             d.getThyraRCPVector().ptr(), Teuchos::constPtr(criteria));
    Thyra::Vt_S(d.getThyraRCPVector().ptr(), -1.0);
    iterations =
        status.extraParameters.is_null() ? 1 : status.extraParameters->get("Iteration Count", 1);
    // GMRES has met its tolerance or its cap.
    jacobian_->apply(*dt, *scratch_);
    scratch_->update(1.0, *rt, 1.0);
    achieved = scratch_->norm2() / rNorm;
  }
  const bool converged = achieved <= tolerance;
  globalData_->getNonConstSolverStatistics()->linearSolve.logLinearSolve(converged, iterations,
                                                                         achieved, 0.0, 0.0);
  return converged ? NOX::Abstract::Group::Ok : NOX::Abstract::Group::NotConverged;
}

void TangentPolicyDirection::correctTranslations(NOX::Abstract::Vector& dir,
                                                 const NOX::Abstract::Group& grp) const {
  const auto& T = problem_.translations();
  auto d = Extract::getTpetraVector(dynamic_cast<NOX::Thyra::Vector&>(dir).getThyraRCPVector());
  const auto r = Extract::getConstTpetraVector(
      dynamic_cast<const NOX::Thyra::Vector&>(grp.getF()).getThyraRCPVector());
  // g = -T^T (r + J d), A = T^T J T.
  jacobian_->apply(*d, *scratch_);
  scratch_->update(1.0, *r, 1.0);
  double g[3], A[3][3];
  for (int a = 0; a < 3; ++a) g[a] = -T[a]->dot(*scratch_);
  for (int b = 0; b < 3; ++b) {
    jacobian_->apply(*T[b], *scratch_);
    for (int a = 0; a < 3; ++a) A[a][b] = T[a]->dot(*scratch_);
  }
  // An axis no free node moves along (a planar run's z) has nothing to correct.
  for (int a = 0; a < 3; ++a)
    if (A[a][a] == 0) A[a][a] = 1;
  // Cramer's rule; a zero determinant means no free node (nothing to correct).
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                     A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  if (!(std::abs(det) > 0) || !std::isfinite(det)) return;
  for (int a = 0; a < 3; ++a) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == a ? g[i] : A[i][j];
    const double c = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                      M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                      M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
                     det;
    d->update(c, *T[a], 1.0);
  }
}

bool TangentPolicyDirection::compute(NOX::Abstract::Vector& dir, NOX::Abstract::Group& grp,
                                     const NOX::Solver::Generic& solver) {
  if (grp.computeF() != NOX::Abstract::Group::Ok) {
    counters_->failure = "residual evaluation failed";
    return false;
  }
  setForcingTerm(grp, solver);
  const bool projectedFirst = policy_ == TangentPolicy::Projected;
  // A Krylov solve stopped at its cap gives an inexact direction, with which the update test
  // cannot end Newton once the residual is at its round-off (a long chain whipping at a large
  // dt: docs/robustness.md, "Capped Krylov solves"). Where the indefinite solver is direct
  // (small networks), the same J is solved by it instead, and, once that happened, first for
  // the rest of the solve, since the Krylov solves of the next iterations cap too.
  const auto indefinite = [&](bool projected) {
    ++counters_->indefiniteSolves;
    return solve(dir, grp, projected, true);
  };
  std::string failure;
  if (counters_->directFirst) failure = indefinite(projectedFirst);
  if (!counters_->directFirst || !failure.empty()) {
    failure = solve(dir, grp, projectedFirst, false);
    if (failure.empty() && capped_ && indefiniteDirect_) {
      const auto inexact = dir.clone();
      if (indefinite(projectedFirst).empty()) {
        counters_->directFirst = true;
      } else {
        dir = *inexact;
        capped_ = true;
      }
    }
  }
  // The exact tangent failed its Krylov solve: solve the same J by a method that takes
  // indefinite matrices, before giving up quadratic convergence for the projected tangent.
  if (!failure.empty() && !projectedFirst && indefiniteFactory_ && counters_->indefiniteAllowed) {
    const std::string krylov = failure;
    failure = indefinite(false);
    if (!failure.empty()) failure = krylov + "; then, solved as indefinite, " + failure;
  }
  if (!failure.empty() && policy_ == TangentPolicy::OnDemand) {
    ++counters_->projectedRetries;
    failure = solve(dir, grp, true, false);
    if (!failure.empty()) failure = "with the projected tangent too, " + failure;
  }
  // Back to the exact tangent for the next iteration (the line search's evaluations are
  // residuals only, which the tangent does not affect).
  if (policy_ == TangentPolicy::OnDemand) problem_.setProjectedTangent(false);
  if (failure.empty() && capped_) ++counters_->inexactDirections;
  counters_->failure = failure;
  return failure.empty();
}

EnergyLineSearch::EnergyLineSearch(const StepProblem& problem, int maxBacktracks,
                                   Teuchos::RCP<NewtonCounters> counters, bool watchdog)
    : problem_(problem),
      maxBacktracks_(maxBacktracks),
      counters_(std::move(counters)),
      watchdog_(watchdog) {}

double EnergyLineSearch::energy(const NOX::Abstract::Group& grp) const {
  const auto& x = dynamic_cast<const NOX::Thyra::Vector&>(grp.getX());
  return problem_.incrementalPotential(*Extract::getConstTpetraVector(x.getThyraRCPVector()));
}

bool EnergyLineSearch::compute(NOX::Abstract::Group& grp, double& step,
                               const NOX::Abstract::Vector& dir, const NOX::Solver::Generic& s) {
  if (counters_->freshSolve) {
    counters_->freshSolve = false;
    relaxed_ = -1;
    reverted_ = false;
  }
  const auto& old = s.getPreviousSolutionGroup();
  if (relaxed_ >= 0) return relaxedStep(grp, step, old, dir);
  return search(grp, step, old, dir, watchdog_ && !reverted_);
}

bool EnergyLineSearch::relaxedStep(NOX::Abstract::Group& grp, double& step,
                                   const NOX::Abstract::Group& old,
                                   const NOX::Abstract::Vector& dir) {
  step = 1.0;
  grp.computeX(old, dir, step);
  if (grp.computeF() == NOX::Abstract::Group::Ok && std::isfinite(grp.getNormF())) {
    if (energy(grp) <= watchEnergy_ + kArmijo * watchSlope_) {
      relaxed_ = -1;
      return true;
    }
    if (relaxed_ > 0) {
      --relaxed_;
      return true;
    }
  }
  // E did not fall below where the phase began: back there, backtracking along the direction
  // it had. That step is not old + step dir: no update test.
  relaxed_ = -1;
  reverted_ = true;
  counters_->linearSolveConverged = false;
  return search(grp, step, *watch_, *watchDirection_, false);
}

bool EnergyLineSearch::search(NOX::Abstract::Group& grp, double& step,
                              const NOX::Abstract::Group& old, const NOX::Abstract::Vector& dir,
                              bool mayRelax) {
  constexpr double alpha = kArmijo;
  const double r0 = old.getNormF();
  const double slopeE = dir.innerProduct(old.getF());
  const bool useEnergy = problem_.conservative() && slopeE < 0;
  const double phi0 = useEnergy ? energy(old) : 0.5 * r0 * r0;
  // For ||r||^2/2 the slope along a Newton direction is -||r||^2 (J d = -r).
  const double slope = useEnergy ? slopeE : -r0 * r0;

  step = 1.0;
  for (int k = 0; k <= maxBacktracks_; ++k) {
    grp.computeX(old, dir, step);
    const bool evaluated = grp.computeF() == NOX::Abstract::Group::Ok;
    const double r = evaluated ? grp.getNormF() : NAN;
    if (std::isfinite(r)) {
      const double phi = useEnergy ? energy(grp) : 0.5 * r * r;
      if (phi <= phi0 + alpha * step * slope) return true;
      // An energy change below round-off says nothing; then the residual decides, and where
      // it is at round-off too, roundoffWatchdog (the convergence test, node by node, decides
      // when to stop). Without an energy, a residual that has fallen by kFallen since the
      // solve began is taken to be there.
      const bool energyAtRoundoff =
          useEnergy && std::abs(phi - phi0) <= 1e-12 * (std::abs(phi) + std::abs(phi0));
      if (energyAtRoundoff && r < (1 - alpha * step) * r0) return true;
      if ((energyAtRoundoff || (!useEnergy && r0 <= kFallen * counters_->firstResidual)) &&
          k == 0 && roundoffWatchdog(r, r0, counters_->watchdogSteps))
        return true;
      if (mayRelax && useEnergy && k == 0) {
        watch_ = old.clone(NOX::DeepCopy);
        watchDirection_ = dir.clone(NOX::DeepCopy);
        watchEnergy_ = phi0;
        watchSlope_ = slope;
        relaxed_ = kRelaxedSteps;
        return true;
      }
      if (k == maxBacktracks_) break;
      // Minimiser of the quadratic through phi0, slope and phi, kept within [0.1, 0.5] step.
      const double curvature = phi - phi0 - slope * step;
      const double trial = curvature > 0 ? -slope * step * step / (2 * curvature) : 0.5 * step;
      step = std::clamp(trial, 0.1 * step, 0.5 * step);
    } else {
      if (k == maxBacktracks_) break;
      step *= 0.5;
    }
    ++counters_->backtracks;
  }
  counters_->failure = "the line search found no decrease of the " +
                       std::string(useEnergy ? "incremental potential" : "residual") + " in " +
                       std::to_string(maxBacktracks_) + " backtracks";
  return false;
}

Teuchos::RCP<NOX::Direction::Generic> TangentPolicyFactory::buildDirection(
    const Teuchos::RCP<NOX::GlobalData>& globalData, Teuchos::ParameterList& params) const {
  return Teuchos::rcp(new TangentPolicyDirection(problem_, policy_, forcing_, counters_, jacobian_,
                                                 indefinite_, reuse_, globalData, params));
}

Teuchos::RCP<NOX::LineSearch::Generic> EnergyLineSearchFactory::buildLineSearch(
    const Teuchos::RCP<NOX::GlobalData>&, Teuchos::ParameterList&) const {
  return Teuchos::rcp(new EnergyLineSearch(problem_, maxBacktracks_, counters_, watchdog_));
}

}  // namespace hooke
