#include "hooke/simulation/simulation.hpp"

#include "hooke/assembly/block_jacobian.hpp"
#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/problem/discretize.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/preconditioner_reuse.hpp"

#include <Kokkos_Timer.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cmath>

// The composition root: a validated scene becomes the distributed network, the step problem
// with its effects and linear solver, the integrator, Newton and the outputs. Everything that
// can fail on bad input fails here, before a step is taken or an output written.

namespace hooke {

namespace {

bool symmetricTangents(const StepProblem& problem) {
  return std::all_of(problem.effects().begin(), problem.effects().end(),
                     [](const auto& effect) { return effect->symmetricTangent(); });
}

/// CG needs a symmetric matrix; an effect with an unsymmetric tangent needs another solver.
void checkSymmetry(const StepProblem& problem, const Teuchos::ParameterList& linear,
                   const std::string& scenePath) {
  for (const auto& effect : problem.effects()) {
    if (effect->symmetricTangent()) continue;
    if (!linear.isType<std::string>("Linear Solver Type") ||
        linear.get<std::string>("Linear Solver Type") != "Belos")
      continue;
    const auto& belos = linear.sublist("Linear Solver Types").sublist("Belos");
    const auto type = belos.isType<std::string>("Solver Type")
                          ? belos.get<std::string>("Solver Type")
                          : std::string("Pseudo Block GMRES");
    if (type.find("CG") != std::string::npos || type == "MINRES")
      throw InputError(scenePath + ": Scene/Effects/" + effect->name() +
                       " adds an unsymmetric tangent, which Belos '" + type +
                       "' cannot solve; use GMRES (xml-params/linear-solver/gmres-sgs.xml) or "
                       "its 'Tangent' = 'Symmetrized'");
  }
}

PartitionReport partitionReport(const DistributedNetwork& network) {
  const auto& comm = *network.comm();
  PartitionReport report;
  report.method = network.partition().method;
  report.renumbered = network.partition().renumbered;
  report.cutLinks = network.partition().cutLinks;
  const std::array<long long, 3> mine{network.numOwnedNodes(), network.numGhostNodes(),
                                      network.numCutLinks()};
  std::vector<long long> all(3 * comm.getSize());
  Teuchos::gatherAll(comm, 3, mine.data(), static_cast<int>(all.size()), all.data());
  for (int p = 0; p < comm.getSize(); ++p)
    report.ranks.push_back({all[3 * p], all[3 * p + 1], all[3 * p + 2]});
  return report;
}

/// h over the explicit stability limit 2 / w_max of the network at rest at positions x (the
/// undamped stiffness: damping only lowers the limit).
double stepOverExplicitLimit(StepProblem& problem, const Vector& x, double h) {
  problem.setStep(x, x, {1.0, 0.0, 0.0});
  // The lower blocks give the same bound in half the memory of a point matrix, which a run
  // on them never holds.
  if (symmetricTangents(problem)) {
    const auto stiffness = problem.createBlockJacobian();
    problem.tangent(x, *stiffness);
    return h * std::sqrt(problem.frequencyBound(*stiffness)) / 2;
  }
  const auto stiffness = problem.createMatrix();
  problem.tangent(x, *stiffness);
  return h * std::sqrt(problem.frequencyBound(*stiffness)) / 2;
}

/// The owned entries of v from `values`, which lists the owned nodes first, 3 values a node.
void fillOwned(Vector& v, const std::vector<double>& values) {
  const auto view = v.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t i = 0; i < view.extent(0); ++i) view(i, 0) = values[i];
}

}  // namespace

Simulation::Simulation(const Scene& scene, Teuchos::RCP<const Comm> comm)
    : Simulation(scene, nullptr, std::move(comm)) {}

Simulation::Simulation(Scene&& scene, Teuchos::RCP<const Comm> comm)
    : Simulation(scene, &scene, std::move(comm)) {}

Simulation::Simulation(const Scene& scene, Scene* release, Teuchos::RCP<const Comm> comm)
    : checkpoints_(*scene.params) {
  Kokkos::Timer timer;
  const auto& params = *scene.params;
  const auto& sceneParams = params.sublist("Scene");
  const auto effects =
      sceneParams.isSublist("Effects") ? sceneParams.sublist("Effects") : Teuchos::ParameterList();
  const auto distribution =
      params.isSublist("Distribution") ? params.sublist("Distribution") : Teuchos::ParameterList();
  Discretization discretization = [&] {
    const auto& dir = scene.directory;
    if (scene.block)
      return discretize(release ? std::move(*release->block) : NetworkBlock(*scene.block), effects,
                        comm, dir, scene.path, distribution);
    if (release)
      return discretize(std::move(release->network), effects, comm, dir, scene.path, distribution);
    return discretize(scene.network, effects, comm, dir, scene.path, distribution);
  }();
  network_ = std::move(discretization.network);
  problem_ = discretization.problem;
  const auto& effectWarnings = discretization.warnings;
  printWarnings(*comm, effectWarnings);
  const auto& time = params.sublist("Time Integration");
  integrator_ = makeIntegrator(time, problem_);
  dt_ = time.get<double>("Time Step");
  const NetworkInfo& info = network_->info();
  Vector x0(network_->dofMap());
  fillOwned(x0, discretization.values.positions);
  Teuchos::ParameterList linear = params.sublist("Linear Solver");
  if (scene.defaultLinearSolver && !integrator_->isExplicit()) {
    // From the scene's own initial positions, a restart's too, so that it continues with the
    // solver the run began with.
    const auto choice = chooseLinearSolver(
        info.numNodes, info.linkLengthScale > 0 ? info.lengthScale / info.linkLengthScale : 0,
        [&] { return stepOverExplicitLimit(*problem_, x0, integrator_->forceStep(dt_)); });
    linear = *choice.params;
    summary_.solverChoice = {linear.get<std::string>("Preconditioner Type"), choice.reason,
                             choice.stepRatio, choice.extent};
  }
  checkSymmetry(*problem_, linear, scene.path);
  // Eisenstat's trick reads only the lower blocks: Newton's matrix is then those alone.
  if (usesEisenstatTrick(linear) && symmetricTangents(*problem_))
    problem_->setJacobianStorage(JacobianStorage::LowerBlocks);
  if (!integrator_->isExplicit())
    summary_.newtonMatrix =
        problem_->jacobianStorage() == JacobianStorage::LowerBlocks ? "lower blocks" : "point rows";
  const std::string& solverFile =
      scene.linearSolverPath.empty() ? scene.path : scene.linearSolverPath;
  // MueLu's hierarchy is kept from one Newton iteration and one step to the next until the
  // Krylov solves say it is stale.
  if (usesMueLu(linear)) reuse_ = Teuchos::rcp(new PreconditionerReuse);
  try {
    Teuchos::RCP<MultiVector> modes;
    if (usesMueLu(linear)) modes = rigidBodyModes(x0);
    problem_->setLinearSolverFactory(buildLinearSolverFactory(linear, *comm, modes, reuse_));
  } catch (const InputError& e) {
    throw InputError::at(solverFile, 0, e.what());
  } catch (const std::exception& e) {
    throw InputError::at(solverFile, 0, "Linear Solver: " + trilinosReason(e.what()));
  }
  maxHalvings_ = time.get<int>("Maximum Step Halvings");
  inertialGuess_ =
      params.sublist("Nonlinear Solver").get<std::string>("Initial Guess") == "Inertial Predictor";
  numSteps_ = time.get<int>("Number of Steps");
  endTime_ = numSteps_ * dt_;
  if (const double end = time.get<double>("End Time"); end > 0) {
    endTime_ = end;
    numSteps_ = std::lround(end / dt_);
    if (!time.isSublist("Adaptive") && std::abs(numSteps_ * dt_ - end) > 1e-9 * end)
      throw InputError::at(scene.path, 0,
                           "Time Integration/End Time " + std::to_string(end) +
                               " is not a whole number of Time Steps (" + std::to_string(dt_) +
                               "); give Adaptive, or an End Time of " +
                               std::to_string(numSteps_ * dt_));
  }
  if (time.isSublist("Adaptive")) {
    if (integrator_->isExplicit())
      throw InputError::at(scene.path, 0,
                           "Time Integration/Adaptive: " + integrator_->name() +
                               " takes fixed steps; leave Adaptive out, or choose an implicit "
                               "Method (Backward Euler, BDF2)");
    controller_ = std::make_unique<StepController>(time.sublist("Adaptive"), dt_);
  }
  errorScale_ = info.lengthScale > 0 ? info.lengthScale : std::max(1.0, info.positionScale);
  try {
    newton_ = std::make_unique<NewtonSolver>(problem_, params.sublist("Nonlinear Solver"), linear,
                                             info.linkLengthScale, reuse_);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError::at(scene.path, 0, "Nonlinear Solver/NOX: " + trilinosReason(e.what()));
  } catch (const char* e) {
    // NOX throws string literals for lists it cannot build from.
    throw InputError::at(scene.path, 0,
                         std::string("Nonlinear Solver/NOX: ") + e +
                             " (NOX could not build its solver; Hooke uses 'Line Search Based')");
  }
  state_.positions = Teuchos::rcp(new Vector(network_->dofMap()));
  state_.velocities = Teuchos::rcp(new Vector(network_->dofMap()));
  fillOwned(*state_.positions, discretization.values.positions);
  fillOwned(*state_.velocities, discretization.values.velocities);
  // A pinned node does not move, whatever velocity its file gives it; the initial invariants
  // are then those of the motion simulated.
  problem_->zeroPinned(*state_.velocities);
  predictor_ = Teuchos::rcp(new Vector(network_->dofMap()));
  origin_ = Teuchos::rcp(new Vector(network_->dofMap()));
  iterate_ = Teuchos::rcp(new Vector(network_->dofMap()));
  force_ = Teuchos::rcp(new Vector(network_->dofMap()));
  error_ = Teuchos::rcp(new Vector(network_->dofMap()));
  masses_ = problem_->masses();
  if (integrator_->isExplicit()) {
    // Ten digits in the message: enough to tell a Time Step from a limit just below it.
    summary_.stabilityLimit = integrator_->stabilityLimit(state_);
    if (dt_ > summary_.stabilityLimit)
      throw InputError::at(
          scene.path, 0,
          "Time Integration/Time Step " + messageNumber(dt_, 10) + " is above " +
              integrator_->name() + "'s stability limit " +
              messageNumber(summary_.stabilityLimit, 10) +
              ", estimated from the initial state (Gershgorin's bound on the network's highest "
              "frequency); take a Time Step of at most that, or an implicit Method");
  }

  output_ = std::make_unique<RunOutput>(
      params.sublist("Output"), params.sublist("Checkpoint").get<std::string>("File"), scene.inputs,
      network_, discretization.values, problem_->pinnedFlags());
  if (controller_) {
    framePeriod_ = params.sublist("Output").get<int>("VTK Every") * dt_;
    output_->setFramePeriod(framePeriod_);
  }

  summary_.scene = scene.path;
  summary_.commandLine = scene.commandLine;
  summary_.inputWarnings = scene.warnings;
  summary_.inputWarnings.insert(summary_.inputWarnings.end(), effectWarnings.begin(),
                                effectWarnings.end());
  summary_.parameters = scene.params;
  if (scene.defaultLinearSolver) {
    auto used = Teuchos::rcp(new Teuchos::ParameterList(*scene.params));
    used->set("Linear Solver", linear);
    summary_.parameters = used;
  }
  summary_.method = integrator_->name();
  summary_.ranks = comm->getSize();
  summary_.threads = ExecutionSpace::concurrency();
  summary_.executionSpace = ExecutionSpace::name();
  summary_.nodes = info.numNodes;
  summary_.links = info.numLinks;
  summary_.partition = partitionReport(*network_);
  summary_.pinned = problem_->numPinned();
  summary_.initial = invariants();
  summary_.setupSeconds = timer.seconds();
}

Simulation::~Simulation() = default;

}  // namespace hooke
