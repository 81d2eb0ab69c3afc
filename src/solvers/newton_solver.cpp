#include "hooke/solvers/newton_solver.hpp"

#include "hooke/core/error.hpp"
#include "hooke/solvers/convergence_tests.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_strategies.hpp"
#include "hooke/solvers/trust_region.hpp"

#include <NOX.H>
#include <NOX_Thyra.H>
#include <Kokkos_Timer.hpp>
#include <NOX_Observer.hpp>
#include <NOX_SolverStats.hpp>
#include <Teuchos_ParameterListExceptions.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_oblackholestream.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Vector.hpp>

namespace hooke {

namespace {

/// The saddle probe: CG iterations at most, and the relative negative curvature that counts.
constexpr int kProbeIterations = 200;
constexpr double kCurvatureTolerance = 1e-8;

/// Up to this many unknowns a direct solve of an indefinite J costs less than GMRES would.
constexpr Tpetra::global_size_t kDirectIndefiniteDofs = 3 * 20000;

using Extract =
    Thyra::TpetraOperatorVectorExtraction<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

/// Records, per Newton iteration, the residual norm, the Krylov iterations and the time spent in
/// the linear solve (the direction's time less the matrix assembly inside it).
class ReportObserver : public NOX::Observer {
 public:
  ReportObserver(const StepProblem& problem, const Teuchos::RCP<NewtonReport>& report)
      : problem_(problem), report_(report) {}

  void runPreIterate(const NOX::Solver::Generic&) override {
    timer_.reset();
    assemblyAtStart_ = assemblySeconds();
  }
  void runPreLineSearch(const NOX::Solver::Generic&) override {
    report_->linearSolveSeconds += timer_.seconds() - (assemblySeconds() - assemblyAtStart_);
  }
  void runPostIterate(const NOX::Solver::Generic& solver) override {
    // NOX also calls this when the initial guess passes the tests: no iteration was made.
    if (solver.getNumIterations() == 0) return;
    report_->residualNorms.push_back(solver.getSolutionGroup().getNormF());
    report_->linearIterations.push_back(
        solver.getSolverStatistics()->linearSolve.lastLinearSolve_NumIterations);
  }

 private:
  double assemblySeconds() const {
    return problem_.stats().residualSeconds + problem_.stats().jacobianSeconds;
  }
  const StepProblem& problem_;
  Teuchos::RCP<NewtonReport> report_;
  Kokkos::Timer timer_;
  double assemblyAtStart_ = 0;
};

TangentPolicy tangentPolicy(const Teuchos::ParameterList& params) {
  const auto name = params.get<std::string>("Tangent");
  return name == "Exact"       ? TangentPolicy::Exact
         : name == "Projected" ? TangentPolicy::Projected
                               : TangentPolicy::OnDemand;
}

void setIfAbsent(Teuchos::ParameterList& list, const std::string& name, const std::string& v) {
  if (!list.isParameter(name)) list.set(name, v);
}

/// NOX's own defaults suit neither output nor robustness here. Where the user's NOX list is
/// silent: line-search Newton with Hooke's tangent policy and energy line search, quiet
/// printing, and a linear tolerance that follows the `Linear Solver` list.
Teuchos::RCP<Teuchos::ParameterList> noxParameters(const Teuchos::ParameterList& params,
                                                   double linearTolerance, StepProblem& problem,
                                                   const Teuchos::RCP<NewtonCounters>& counters,
                                                   const Teuchos::RCP<NewtonMatrix>& jacobian,
                                                   const IndefiniteSolver& indefinite, bool krylov,
                                                   const Teuchos::RCP<PreconditionerReuse>& reuse) {
  auto nox = Teuchos::rcp(new Teuchos::ParameterList(params.sublist("NOX")));
  setIfAbsent(*nox, "Nonlinear Solver", "Line Search Based");
  auto& direction = nox->sublist("Direction");
  auto& linear = direction.sublist("Newton").sublist("Linear Solver");
  if (!linear.isParameter("Tolerance")) linear.set("Tolerance", linearTolerance);
  if (!direction.isParameter("Method")) {
    // A direct solve meets any tolerance: forcing terms are for Krylov solves.
    const ForcingTerm forcing{krylov && params.get<std::string>("Forcing Term") != "Constant",
                              linear.get<double>("Tolerance")};
    direction.set("Method", "User Defined");
    direction.set<Teuchos::RCP<NOX::Direction::UserDefinedFactory>>(
        "User Defined Direction Factory",
        Teuchos::rcp(new TangentPolicyFactory(problem, tangentPolicy(params), forcing, counters,
                                              jacobian, indefinite, reuse)));
  }
  auto& lineSearch = nox->sublist("Line Search");
  if (!lineSearch.isParameter("Method")) {
    const auto method = params.get<std::string>("Line Search");
    if (method != "Full Step") {
      lineSearch.set("Method", "User Defined");
      lineSearch.set<Teuchos::RCP<NOX::LineSearch::UserDefinedFactory>>(
          "User Defined Line Search Factory",
          Teuchos::rcp(new EnergyLineSearchFactory(problem, params.get<int>("Maximum Backtracks"),
                                                   counters,
                                                   method == "Watchdog" && problem.smooth())));
    } else {
      lineSearch.set("Method", "Full Step");
    }
  }
  // Silent: why a solve failed is recorded (NewtonCounters::failure) and reported in the
  // summary, where NOX would print "unable to calculate direction" on stdout per attempt
  // (whatever its Output Information, so its streams go nowhere unless the list names them).
  auto& printing = nox->sublist("Printing");
  if (!printing.isParameter("Output Information")) printing.set("Output Information", 0);
  for (const char* stream : {"Output Stream", "Error Stream"})
    if (!printing.isParameter(stream))
      printing.set<Teuchos::RCP<std::ostream>>(stream, Teuchos::rcp(new Teuchos::oblackholestream));
  return nox;
}

/// The `Indefinite Solver` of the `Nonlinear Solver` list.
IndefiniteSolver indefiniteSolver(const Teuchos::ParameterList& params,
                                  const Teuchos::ParameterList& linear, const Map& dofs) {
  const auto choice = params.get<std::string>("Indefinite Solver");
  if (choice == "None") return {};
  // Direct solves are gathered to rank 0 (RootDirectSolver), so the choice is the same on
  // any number of ranks.
  const bool direct = choice == "Direct" || (choice == "Automatic" &&
                                             dofs.getGlobalNumElements() <= kDirectIndefiniteDofs);
  return {buildIndefiniteSolverFactory(linear, direct, requestedLinearTolerance(linear, 1e-10)),
          direct};
}

}  // namespace

/// The stopping rule, keeping the tests that tell why a solve failed.
struct NewtonSolver::StatusTests {
  StatusTests(const Teuchos::ParameterList& params, const StepProblem& problem,
              const Teuchos::RCP<const NewtonCounters>& counters, double length) {
    using namespace NOX::StatusTest;
    auto converged = Teuchos::rcp(new Combo(Combo::OR));
    residual =
        Teuchos::rcp(new NodeResidualTest(problem, params.get<double>("Relative Tolerance")));
    converged->addStatusTest(residual);
    const double atol = params.get<double>("Absolute Tolerance");
    if (atol > 0) converged->addStatusTest(Teuchos::rcp(new NormF(atol, NormF::Unscaled)));
    const double utol = params.get<double>("Update Tolerance");
    if (utol > 0)
      converged->addStatusTest(Teuchos::rcp(new NodeUpdateTest(counters, utol, length)));
    finite = Teuchos::rcp(new FiniteValue);
    maxIters = Teuchos::rcp(new MaxIters(params.get<int>("Maximum Iterations")));
    all = Teuchos::rcp(new Combo(Combo::OR));
    all->addStatusTest(finite);
    all->addStatusTest(converged);
    all->addStatusTest(maxIters);
  }

  std::string failure() const {
    if (finite->getStatus() == NOX::StatusTest::Failed) return "NaN or Inf in the residual";
    if (maxIters->getStatus() == NOX::StatusTest::Failed)
      return "no convergence in " + std::to_string(maxIters->getMaxIters()) +
             " iterations (Nonlinear Solver/Maximum Iterations)";
    return "NOX stopped without convergence (line search or linear solve failure)";
  }

  Teuchos::RCP<NOX::StatusTest::Combo> all;
  Teuchos::RCP<NodeResidualTest> residual;
  Teuchos::RCP<NOX::StatusTest::FiniteValue> finite;
  Teuchos::RCP<NOX::StatusTest::MaxIters> maxIters;
};

Teuchos::RCP<const Teuchos::ParameterList> validNonlinearSolverParameters() {
  using Teuchos::EnhancedNumberValidator;
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Nonlinear Solver"));
  const auto nonNegative = Teuchos::rcp(new EnhancedNumberValidator<double>());
  nonNegative->setMin(0.0);
  valid->set("Relative Tolerance", 1e-10,
             "Newton stops when at every free node k, |r_k| <= this * (M_k |X_k - Z_k| + h^2 "
             "sum |f|): the residual is this small against the terms it is the difference of "
             "(every force on k counted by its size; docs/robustness.md). Node by node, so "
             "heavy, stiff or far nodes do not set the scale for the others; also tested at "
             "the initial guess",
             nonNegative);
  valid->set("Absolute Tolerance", 0.0,
             "Newton also stops when ||r|| <= this (2-norm over all dofs); 0 turns the test off",
             nonNegative);
  valid->set("Update Tolerance", 1e-12,
             "Newton also stops when a full Newton correction from a converged linear solve "
             "moves no node k by more than this * the median link length + 16 eps |X_k| (the "
             "round-off of its coordinates): where the residual cannot fall further (stiff "
             "penalties, coordinates far from the origin), the root is then that near; 0 turns "
             "the test off",
             nonNegative);
  const auto positive = Teuchos::rcp(new EnhancedNumberValidator<int>());
  positive->setMin(1);
  valid->set("Maximum Iterations", 25, "Newton iterations allowed per step", positive);
  const auto nonNegativeInt = Teuchos::rcp(new EnhancedNumberValidator<int>());
  nonNegativeInt->setMin(0);
  valid->set("Trust-Region Iterations", 200,
             "Iterations allowed the trust-region method (Steihaug-Toint CG on the incremental "
             "potential), the last resort of a step whose Newton solves failed from both "
             "initial guesses, before a halved step (docs/robustness.md); 0 turns it off. "
             "Only where every effect is conservative",
             nonNegativeInt);
  Teuchos::setStringToIntegralParameter<int>(
      "Tangent", "On Demand",
      "The Newton matrix: Exact (the full tangent; CG breaks down where compressed springs make "
      "it indefinite), Projected (negative rotational stiffness clamped at zero: always SPD), "
      "On Demand (exact, and an iteration whose Krylov solve breaks down or whose direction "
      "does not descend is redone with the projected tangent). The root is the same",
      Teuchos::tuple<std::string>("On Demand", "Exact", "Projected"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Line Search", "Watchdog",
      "Energy: backtracking (Armijo) on the step's incremental potential, on ||r|| where an "
      "effect is not conservative; Watchdog: the same, but a full step that fails the test is "
      "taken anyway for up to 8 iterations, until the potential falls below where that began, "
      "else back there and backtrack (for very large dt, where backtracking crawls; as Energy "
      "where an effect's tangent jumps, as the Ground's); Full Step: plain Newton",
      Teuchos::tuple<std::string>("Energy", "Watchdog", "Full Step"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Indefinite Solver", "Automatic",
      "When the Krylov solve with the exact tangent fails (CG breaks down where compressed "
      "springs make J indefinite), J is solved again by this before the projected tangent is "
      "tried: Direct (Amesos2 KLU2, the matrix gathered on rank 0), GMRES (Belos, with the Linear "
      "Solver's preconditioner), Automatic (Direct up to 20000 nodes, else GMRES), None "
      "(straight to the projected tangent, as Tangent says)",
      Teuchos::tuple<std::string>("Automatic", "Direct", "GMRES", "None"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Forcing Term", "Eisenstat-Walker",
      "The relative residual each Newton iteration's Krylov solve is asked for: Eisenstat-Walker "
      "(choice 2: 0.01 first, then (||r_k|| / ||r_k-1||)^1.618, "
      "safeguarded, at most 0.9, never below the Linear Solver's tolerance; the Linear "
      "Solver's tolerance once ||r|| stalls, and for the update test) or Constant (the Linear "
      "Solver's tolerance every iteration). The stopping test, and so the root, is the same; "
      "direct solves are always Constant",
      Teuchos::tuple<std::string>("Eisenstat-Walker", "Constant"), valid.get());
  valid->set("Maximum Backtracks", 20, "Step-length reductions allowed per line search", positive);
  Teuchos::setStringToIntegralParameter<int>(
      "Initial Guess", "Previous Positions",
      "Newton's starting point: Previous Positions (X^n) or Inertial Predictor "
      "(Z = X^n + dt U^n); when a step fails, the other is tried before the step is cut",
      Teuchos::tuple<std::string>("Previous Positions", "Inertial Predictor"), valid.get());
  valid
      ->sublist("NOX", false,
                "Handed to NOX as it is (see NOX's documentation): 'Nonlinear Solver', "
                "'Direction', 'Line Search', 'Printing', 'Solver Options'. Where it sets no "
                "'Direction/Method' or 'Line Search/Method', Hooke's Tangent and Line Search "
                "apply; the linear tolerance is the Belos 'Convergence Tolerance' unless "
                "'Direction/Newton/Linear Solver/Tolerance' is given")
      .disableRecursiveValidation();
  return valid;
}

NewtonSolver::NewtonSolver(Teuchos::RCP<StepProblem> problem, const Teuchos::ParameterList& params,
                           const Teuchos::ParameterList& linearSolver, double linkLength,
                           const Teuchos::RCP<PreconditionerReuse>& reuse)
    : problem_(std::move(problem)),
      counters_(Teuchos::rcp(new NewtonCounters)),
      W_(problem_->create_W_op()),
      jacobian_(Teuchos::rcp(new NewtonMatrix(*problem_, Extract::getTpetraOperator(W_)))),
      noxParams_(noxParameters(params, requestedLinearTolerance(linearSolver, 1e-10), *problem_,
                               counters_, jacobian_,
                               indefiniteSolver(params, linearSolver, *problem_->dofMap()),
                               usesKrylovSolver(linearSolver), reuse)),
      guess_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      current_(Teuchos::rcp(new NewtonReport)) {
  noxGuess_ =
      Teuchos::rcp(new NOX::Thyra::Vector(Thyra::createVector(guess_, problem_->get_x_space())));
  const Teuchos::RCP<Thyra::PreconditionerBase<double>> noPrec;
  const Teuchos::RCP<Thyra::PreconditionerFactoryBase<double>> noPrecFactory;
  // No separate preconditioner: the Stratimikos factory builds Ifpack2/MueLu from W itself.
  group_ = Teuchos::rcp(new NOX::Thyra::Group(*noxGuess_, problem_, W_, problem_->get_W_factory(),
                                              noPrec, noPrecFactory));
  hasIndefiniteSolver_ = params.get<std::string>("Indefinite Solver") != "None";
  looseForcing_ = params.get<std::string>("Forcing Term") != "Constant";
  tangent_ = tangentPolicy(params);
  tests_ = std::make_unique<StatusTests>(params, *problem_, counters_, linkLength);
  if (const int iterations = params.get<int>("Trust-Region Iterations");
      iterations > 0 && problem_->conservative()) {
    trustRegion_ = std::make_unique<TrustRegionSolver>(
        *problem_, jacobian_, params.get<double>("Relative Tolerance"),
        params.get<double>("Update Tolerance"), linkLength, iterations);
  }
  noxParams_->sublist("Solver Options")
      .set<Teuchos::RCP<NOX::Observer>>("Observer",
                                        Teuchos::rcp(new ReportObserver(*problem_, current_)));
  solver_ = NOX::Solver::buildSolver(group_, tests_->all, noxParams_);
}

NewtonSolver::~NewtonSolver() = default;

NewtonReport NewtonSolver::solve(Vector& x) {
  Tpetra::deep_copy(*guess_, x);
  // The indefinite solver is the last resort of a solve, not the first of an iteration: its
  // exact directions on an indefinite J led to saddles and to slower solves where the
  // projected tangent reaches a minimum (measured on the hard cases: tied_sheet 35 -> 13
  // iterations, ground_impact cut -> solved, random_network from Z at a saddle -> the
  // reference root); where CG and the projected tangent fail (IBAMR's filament), it solves
  // the step at its dt.
  // Loose forcing terms can lead a hard solve astray (a stiff lattice pushed off its rigid
  // motion, a ground impact that only the tight solves of the same iterations resolve): a
  // failed attempt with them is redone with tight solves, before the indefinite solver.
  NewtonReport report = attempt(!looseForcing_, false);
  if (!report.converged && looseForcing_) {
    report.tightRetries = 1;
    report.append(attempt(true, false));
  }
  if (!report.converged && hasIndefiniteSolver_) {
    report.indefiniteRetries = 1;
    report.append(attempt(true, true));
  }
  // Exact Newton on an indefinite J can converge to a saddle of the incremental potential.
  // Where an iteration met an indefinite J, or the tangent never probes it, the answer is
  // probed, and a saddle is reported.
  const bool suspect = report.indefiniteSolves > 0 || report.projectedRetries > 0 ||
                       tangent_ != TangentPolicy::OnDemand;
  Tpetra::deep_copy(x, *solution());
  if (report.converged && suspect) report.saddle = atSaddle(x);
  return report;
}

NewtonReport NewtonSolver::solveByTrustRegion(Vector& x) {
  const bool wasProjected = problem_->projectedTangent();
  problem_->setProjectedTangent(false);
  NewtonReport report = trustRegion_->solve(x);
  problem_->setProjectedTangent(wasProjected);
  report.trustRegionRetries = 1;
  if (report.converged) report.saddle = atSaddle(x);
  return report;
}

Teuchos::RCP<const Vector> NewtonSolver::solution() const {
  const auto& v = dynamic_cast<const NOX::Thyra::Vector&>(solver_->getSolutionGroup().getX());
  return Extract::getConstTpetraVector(v.getThyraRCPVector());
}

NewtonReport NewtonSolver::attempt(bool tight, bool allowIndefinite) {
  *current_ = NewtonReport();
  counters_->reset(tight, allowIndefinite);
  problem_->resetStats();
  Kokkos::Timer timer;
  try {
    solver_->reset(*noxGuess_);
    // NOX's observer cannot see r0 (it runs before NOX computes F), so compute it here; NOX
    // then reuses it.
    group_->computeF();
    counters_->firstResidual = group_->getNormF();
    current_->residualNorms.push_back(counters_->firstResidual);
    const auto status = solver_->solve();
    current_->converged = status == NOX::StatusTest::Converged;
    if (!current_->converged)
      current_->failure = counters_->failure.empty() ? tests_->failure() : counters_->failure;
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    // What Stratimikos builds only at the first solve (a MueLu hierarchy) checks its list
    // only then; the rest is checked at set-up (buildLinearSolverFactory).
    throw InputError("Linear Solver (checked at the first solve): " + trilinosReason(e.what()));
  } catch (const std::runtime_error& e) {
    // A linear-solver or NOX failure outside the direction (Thyra, Belos, Ifpack2 and NOX
    // report them so): the step is retried. A logic error or bad_alloc is a defect: exit 3.
    current_->failure = trilinosReason(e.what());
  } catch (const char* e) {
    current_->failure = e;  // NOX's own "NOX Error"
  }
  current_->convergenceRatio = tests_->residual->ratio();
  current_->backtracks = counters_->backtracks;
  current_->projectedRetries = counters_->projectedRetries;
  current_->inexactDirections = counters_->inexactDirections;
  current_->indefiniteSolves = counters_->indefiniteSolves;
  current_->assemblySeconds = problem_->stats().residualSeconds + problem_->stats().jacobianSeconds;
  current_->totalSeconds = timer.seconds();
  return *current_;
}

bool NewtonSolver::atSaddle(const Vector& x) {
  const bool wasProjected = problem_->projectedTangent();
  problem_->setProjectedTangent(false);
  jacobian_->assemble(x, nullptr);
  problem_->setProjectedTangent(wasProjected);
  const auto& map = problem_->dofMap();
  Vector diagonal(map), weight(map), inverse(map), r(map), z(map), p(map), q(map);
  jacobian_->diagonal(diagonal);
  jacobian_->absoluteRowSums(weight);
  // A negative diagonal entry is negative curvature along its unit vector.
  z.update(1.0, diagonal, kCurvatureTolerance, weight, 0.0);  // D + tol W
  if (z.dot(z) > 0) {
    const auto v = z.getLocalViewHost(Tpetra::Access::ReadOnly);
    int local = 0, global = 0;
    for (size_t i = 0; i < v.extent(0); ++i) local += v(i, 0) < 0 ? 1 : 0;
    Teuchos::reduceAll(*map->getComm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
    if (global > 0) return true;
  }
  inverse.reciprocal(weight);
  // CG on J b = probe preconditioned by W^{-1}, watching the curvature of each search direction
  // relative to W: p^T J p < -tol p^T W p proves J indefinite, with a margin that round-off of
  // a 1e12 penalty does not cross (Belos's breakdown test, pAp <= 0, does). The probe is the
  // same on any partition (a function of the global index).
  {
    const auto v = r.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < v.extent(0); ++i)
      v(i, 0) = std::sin(1.618 * static_cast<double>(map->getGlobalElement(i)) + 0.5);
  }
  const double start = r.norm2();
  z.elementWiseMultiply(1.0, inverse, r, 0.0);
  Tpetra::deep_copy(p, z);
  double rz = r.dot(z);
  for (int k = 0; k < kProbeIterations && r.norm2() > 1e-10 * start; ++k) {
    jacobian_->apply(p, q);
    const double curvature = p.dot(q);
    z.elementWiseMultiply(1.0, weight, p, 0.0);
    const double scale = p.dot(z);  // p^T W p > 0
    if (curvature < -kCurvatureTolerance * scale) return true;
    if (!(curvature > 0)) return false;  // at round-off: no proof either way
    const double alpha = rz / curvature;
    r.update(-alpha, q, 1.0);
    z.elementWiseMultiply(1.0, inverse, r, 0.0);
    const double next = r.dot(z);
    p.update(1.0, z, next / rz);
    rz = next;
  }
  return false;
}

}  // namespace hooke
