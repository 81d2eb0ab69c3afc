#include "hooke/solvers/newton_solver.hpp"

#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_strategies.hpp"

#include <NOX.H>
#include <NOX_Thyra.H>
#include <Kokkos_Timer.hpp>
#include <NOX_Observer.hpp>
#include <NOX_SolverStats.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Vector.hpp>

namespace hooke {

namespace {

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

void setIfAbsent(Teuchos::ParameterList& list, const std::string& name, const std::string& v) {
  if (!list.isParameter(name)) list.set(name, v);
}

/// NOX's own defaults suit neither output nor robustness here. Where the user's NOX list is
/// silent: line-search Newton with Hooke's tangent policy and energy line search, quiet
/// printing, and a linear tolerance that follows the `Linear Solver` list.
Teuchos::RCP<Teuchos::ParameterList> noxParameters(const Teuchos::ParameterList& params,
                                                   double linearTolerance, StepProblem& problem,
                                                   const Teuchos::RCP<NewtonCounters>& counters,
                                                   const Teuchos::RCP<CrsMatrix>& jacobian) {
  auto nox = Teuchos::rcp(new Teuchos::ParameterList(params.sublist("NOX")));
  setIfAbsent(*nox, "Nonlinear Solver", "Line Search Based");
  auto& direction = nox->sublist("Direction");
  if (!direction.isParameter("Method")) {
    const auto name = params.get<std::string>("Tangent");
    const auto policy = name == "Exact"       ? TangentPolicy::Exact
                        : name == "Projected" ? TangentPolicy::Projected
                                              : TangentPolicy::OnDemand;
    direction.set("Method", "User Defined");
    direction.set<Teuchos::RCP<NOX::Direction::UserDefinedFactory>>(
        "User Defined Direction Factory",
        Teuchos::rcp(new TangentPolicyFactory(problem, policy, counters, jacobian)));
  }
  auto& newton = direction.sublist("Newton");
  setIfAbsent(newton, "Forcing Term Method", "Constant");
  if (!newton.sublist("Linear Solver").isParameter("Tolerance"))
    newton.sublist("Linear Solver").set("Tolerance", linearTolerance);
  auto& lineSearch = nox->sublist("Line Search");
  if (!lineSearch.isParameter("Method")) {
    if (params.get<std::string>("Line Search") == "Energy") {
      lineSearch.set("Method", "User Defined");
      lineSearch.set<Teuchos::RCP<NOX::LineSearch::UserDefinedFactory>>(
          "User Defined Line Search Factory",
          Teuchos::rcp(new EnergyLineSearchFactory(problem, params.get<int>("Maximum Backtracks"),
                                                   counters)));
    } else {
      lineSearch.set("Method", "Full Step");
    }
  }
  auto& printing = nox->sublist("Printing");
  if (!printing.isParameter("Output Information"))
    printing.set("Output Information", NOX::Utils::Error);
  return nox;
}

}  // namespace

/// The stopping rule, keeping the tests that tell why a solve failed.
struct NewtonSolver::StatusTests {
  StatusTests(const Teuchos::ParameterList& params, double positionScale) {
    using namespace NOX::StatusTest;
    auto converged = Teuchos::rcp(new Combo(Combo::OR));
    converged->addStatusTest(
        Teuchos::rcp(new RelativeNormF(params.get<double>("Relative Tolerance"))));
    const double atol = params.get<double>("Absolute Tolerance");
    if (atol > 0) converged->addStatusTest(Teuchos::rcp(new NormF(atol, NormF::Unscaled)));
    const double utol = params.get<double>("Update Tolerance");
    if (utol > 0)
      converged->addStatusTest(Teuchos::rcp(new NormUpdate(
          utol * positionScale, NOX::Abstract::Vector::MaxNorm, NormUpdate::Unscaled)));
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
  Teuchos::RCP<NOX::StatusTest::FiniteValue> finite;
  Teuchos::RCP<NOX::StatusTest::MaxIters> maxIters;
};

Teuchos::RCP<const Teuchos::ParameterList> validNonlinearSolverParameters() {
  using Teuchos::EnhancedNumberValidator;
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Nonlinear Solver"));
  const auto nonNegative = Teuchos::rcp(new EnhancedNumberValidator<double>());
  nonNegative->setMin(0.0);
  valid->set(
      "Relative Tolerance", 1e-10,
      "Newton stops when ||r|| <= this * ||r0||, r0 the residual at the step's initial guess",
      nonNegative);
  valid->set("Absolute Tolerance", 0.0,
             "Newton also stops when ||r|| <= this (2-norm over all dofs); 0 turns the test off",
             nonNegative);
  valid->set("Update Tolerance", 1e-13,
             "Newton also stops when the largest change of a coordinate in one iteration is "
             "below this times the network's size (the larger of its bounding-box diagonal and "
             "its largest coordinate): the round-off floor, where the residual cannot fall "
             "further; 0 turns the test off",
             nonNegative);
  const auto positive = Teuchos::rcp(new EnhancedNumberValidator<int>());
  positive->setMin(1);
  valid->set("Maximum Iterations", 25, "Newton iterations allowed per step", positive);
  Teuchos::setStringToIntegralParameter<int>(
      "Tangent", "On Demand",
      "The Newton matrix: Exact (the full tangent; CG breaks down where compressed springs make "
      "it indefinite), Projected (negative rotational stiffness clamped at zero: always SPD), "
      "On Demand (exact, and an iteration whose Krylov solve breaks down or whose direction "
      "does not descend is redone with the projected tangent). The root is the same",
      Teuchos::tuple<std::string>("On Demand", "Exact", "Projected"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Line Search", "Energy",
      "Energy: backtracking (Armijo) on the step's incremental potential, on ||r|| where an "
      "effect is not conservative; Full Step: plain Newton",
      Teuchos::tuple<std::string>("Energy", "Full Step"), valid.get());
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
                           const Teuchos::ParameterList& linearSolver, double positionScale)
    : problem_(std::move(problem)),
      counters_(Teuchos::rcp(new NewtonCounters)),
      W_(problem_->create_W_op()),
      noxParams_(noxParameters(
          params, requestedLinearTolerance(linearSolver, 1e-10), *problem_, counters_,
          Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(W_), true))),
      guess_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      tests_(std::make_unique<StatusTests>(params, positionScale)),
      current_(Teuchos::rcp(new NewtonReport)) {
  noxGuess_ =
      Teuchos::rcp(new NOX::Thyra::Vector(Thyra::createVector(guess_, problem_->get_x_space())));
  const Teuchos::RCP<Thyra::PreconditionerBase<double>> noPrec;
  const Teuchos::RCP<Thyra::PreconditionerFactoryBase<double>> noPrecFactory;
  // No separate preconditioner: the Stratimikos factory builds Ifpack2/MueLu from W itself.
  group_ = Teuchos::rcp(new NOX::Thyra::Group(*noxGuess_, problem_, W_, problem_->get_W_factory(),
                                              noPrec, noPrecFactory));
  noxParams_->sublist("Solver Options")
      .set<Teuchos::RCP<NOX::Observer>>("Observer",
                                        Teuchos::rcp(new ReportObserver(*problem_, current_)));
  solver_ = NOX::Solver::buildSolver(group_, tests_->all, noxParams_);
}

NewtonSolver::~NewtonSolver() = default;

NewtonReport NewtonSolver::solve(Vector& x) {
  *current_ = NewtonReport();
  counters_->reset();
  problem_->resetStats();
  Kokkos::Timer timer;
  Tpetra::deep_copy(*guess_, x);
  try {
    solver_->reset(*noxGuess_);
    // NOX's observer cannot see r0 (it runs before NOX computes F), so compute it here; NOX
    // then reuses it.
    group_->computeF();
    current_->residualNorms.push_back(group_->getNormF());
    const auto status = solver_->solve();
    current_->converged = status == NOX::StatusTest::Converged;
    if (!current_->converged)
      current_->failure = counters_->failure.empty() ? tests_->failure() : counters_->failure;
  } catch (const std::exception& e) {
    current_->failure = e.what();
  } catch (const char* e) {
    current_->failure = e;
  }
  const auto& solution =
      dynamic_cast<const NOX::Thyra::Vector&>(solver_->getSolutionGroup().getX());
  Tpetra::deep_copy(x, *Extract::getConstTpetraVector(solution.getThyraRCPVector()));
  current_->backtracks = counters_->backtracks;
  current_->projectedRetries = counters_->projectedRetries;
  current_->assemblySeconds = problem_->stats().residualSeconds + problem_->stats().jacobianSeconds;
  current_->totalSeconds = timer.seconds();
  return *current_;
}

}  // namespace hooke
