#include "hooke/simulation/simulation.hpp"

#include "hooke/core/error.hpp"
#include "hooke/core/interrupt.hpp"
#include "hooke/solvers/preconditioner_reuse.hpp"

#include <Kokkos_Timer.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cmath>

namespace hooke {

void RunTotals::add(const StepRecord& step) {
  constexpr std::size_t kListed = 10;
  const auto& n = step.newton;
  ++steps;
  newton += n.iterations();
  for (const int it : n.linearIterations) linear += it;
  assemblySeconds += n.assemblySeconds;
  linearSolveSeconds += n.linearSolveSeconds;
  stepSeconds += step.seconds;
  indefiniteRetries += n.indefiniteRetries;
  tightRetries += n.tightRetries;
  trustRegionRetries += n.trustRegionRetries;
  rejectedSolves += step.rejected;
  projectedRetries += n.projectedRetries;
  inexactDirections += n.inexactDirections;
  indefiniteSolves += n.indefiniteSolves;
  if (n.saddle && ++saddles <= static_cast<long>(kListed)) saddleStepNumbers.push_back(step.step);
  if (step.substeps > 1) {
    extraSolves += step.substeps - 1;
    if (++cutSteps <= static_cast<long>(kListed)) cutStepNumbers.push_back(step.step);
  }
}

Invariants Simulation::invariants() const {
  const auto U = Kokkos::subview(state_.velocities->getLocalViewDevice(Tpetra::Access::ReadOnly),
                                 Kokkos::ALL(), 0);
  const auto M = masses_;
  double local[4] = {0, 0, 0, 0};  // momentum x y z, kinetic energy
  for (int c = 0; c < 3; ++c)
    Kokkos::parallel_reduce(
        "hooke::momentum", Kokkos::RangePolicy<ExecutionSpace>(0, M.extent(0)),
        KOKKOS_LAMBDA(const LocalOrdinal k, double& sum) { sum += M(k) * U(3 * k + c); }, local[c]);
  Kokkos::parallel_reduce(
      "hooke::kineticEnergy", Kokkos::RangePolicy<ExecutionSpace>(0, U.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) { sum += 0.5 * M(i / 3) * U(i) * U(i); },
      local[3]);
  double global[4];
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_SUM, 4, local, global);
  Invariants inv;
  for (int c = 0; c < 3; ++c) inv.momentum[c] = global[c];
  inv.kinetic = global[3];
  inv.potential = problem_->potentialEnergy(*state_.positions, state_.time);
  return inv;
}

namespace {

/// What a run did that its user must hear of, even when every step converged.
std::vector<std::string> runWarnings(const RunTotals& t) {
  const auto steps = [](const std::vector<long>& numbers, long count) {
    std::string list;
    for (const long n : numbers) list += (list.empty() ? "" : ", ") + std::to_string(n);
    return list + (count > static_cast<long>(numbers.size()) ? ", ..." : "");
  };
  std::vector<std::string> warnings;
  if (t.saddles > 0)
    warnings.push_back(std::to_string(t.saddles) + " step(s) ended at a saddle point of the " +
                       "incremental potential, not a minimum (step(s) " +
                       steps(t.saddleStepNumbers, t.saddles) +
                       "): a root of the step, but one a small disturbance leaves");
  if (t.tightRetries > 0)
    warnings.push_back(std::to_string(t.tightRetries) +
                       " solve(s) failed with Eisenstat-Walker forcing terms and were redone with "
                       "every linear solve tight (Nonlinear Solver/Forcing Term)");
  if (t.indefiniteRetries > 0)
    warnings.push_back(std::to_string(t.indefiniteRetries) +
                       " solve(s) failed with CG and the projected tangent and were redone with "
                       "the indefinite solver (Nonlinear Solver/Indefinite Solver)");
  if (t.trustRegionRetries > 0)
    warnings.push_back(std::to_string(t.trustRegionRetries) +
                       " solve(s) failed on every Newton path and were redone by the trust-region "
                       "method (Nonlinear Solver/Trust-Region Iterations)");
  if (t.cutSteps > 0)
    warnings.push_back(std::to_string(t.cutSteps) + " step(s) cut into shorter sub-steps after " +
                       "failed solves, " + std::to_string(t.extraSolves) +
                       " extra solve(s) (step(s) " + steps(t.cutStepNumbers, t.cutSteps) +
                       "): there the run did not keep its Time Step");
  if (t.rejectedSolves > 0)
    warnings.push_back(std::to_string(t.rejectedSolves) +
                       " rejected solve(s): Newton failed and the solve was redone from the "
                       "other initial guess or with a halved step");
  if (t.projectedRetries > 0)
    warnings.push_back(std::to_string(t.projectedRetries) +
                       " Newton iteration(s) redone with the projected tangent (the exact one "
                       "broke the Krylov solve down or gave no descent)");
  if (t.indefiniteSolves > 0)
    warnings.push_back(std::to_string(t.indefiniteSolves) +
                       " Newton iteration(s) solved again by the indefinite solver after their "
                       "Krylov solve broke down or stopped at its cap (Nonlinear "
                       "Solver/Indefinite Solver)");
  if (t.inexactDirections > 0)
    warnings.push_back(std::to_string(t.inexactDirections) +
                       " Newton direction(s) taken from a Krylov solve stopped at its iteration "
                       "cap (Linear Solver: Maximum Iterations)");
  return warnings;
}

}  // namespace

bool Simulation::solve(double dt, bool inertialGuess, bool trustRegion, NewtonReport& report) {
  problem_->setStep(*predictor_, *origin_, integrator_->predict(state_, dt, *predictor_, *origin_));
  if (integrator_->isExplicit()) {
    // No solve: the predictor is the step. What blows up shows first in the positions.
    Tpetra::deep_copy(*iterate_, *predictor_);
    problem_->enforcePins(*iterate_);
    report = NewtonReport();
    if (!std::isfinite(iterate_->norm2()))
      report.failure = integrator_->name() +
                       ": the positions are no longer finite; the step is above the stability "
                       "limit of the network as it is now";
    else
      report.failure = integrator_->checkStep(state_, *iterate_, dt);
    report.converged = report.failure.empty();
    return report.converged;
  }
  // X^n is the reference solver's choice and, on stiff networks, much nearer the root than the
  // inertial predictor Z (4 against 12-17 iterations measured on random_network); Z can win
  // when the motion is fast and smooth.
  Tpetra::deep_copy(*iterate_, inertialGuess ? *predictor_ : *state_.positions);
  problem_->enforcePins(*iterate_);
  report = trustRegion ? newton_->solveByTrustRegion(*iterate_) : newton_->solve(*iterate_);
  // Pinned dofs are not unknowns; whatever the Krylov solver left there, they stay put.
  if (report.converged) problem_->enforcePins(*iterate_);
  return report.converged;
}

bool Simulation::solveEither(double dt, StepRecord& record) {
  // Newton from either initial guess, then, where every effect is conservative, the trust
  // region from the first: it still goes downhill where no Newton direction descends.
  const std::pair<bool, bool> attempts[] = {
      {inertialGuess_, false}, {!inertialGuess_, false}, {inertialGuess_, true}};
  for (const auto& [inertial, trustRegion] : attempts) {
    if (trustRegion && !newton_->hasTrustRegion()) break;
    NewtonReport report;
    const bool solved = solve(dt, inertial, trustRegion, report);
    record.newton.append(report);
    if (solved) return true;
    ++record.rejected;
    record.newton.failure = report.failure;
    if (integrator_->isExplicit()) break;  // the same from any guess: one attempt
  }
  return false;
}

double Simulation::localError(double dt, int& order) {
  order = integrator_->localError(state_, *iterate_, dt, *error_);
  problem_->zeroPinned(*error_);
  const auto e =
      Kokkos::subview(error_->getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  double local = 0;
  Kokkos::parallel_reduce(
      "hooke::localError", Kokkos::RangePolicy<ExecutionSpace>(0, e.extent(0) / 3),
      KOKKOS_LAMBDA(const LocalOrdinal k, double& largest) {
        const double squared =
            e(3 * k) * e(3 * k) + e(3 * k + 1) * e(3 * k + 1) + e(3 * k + 2) * e(3 * k + 2);
        if (squared > largest) largest = squared;
      },
      Kokkos::Max<double>(local));
  double global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MAX, 1, &local, &global);
  return std::sqrt(global) / errorScale_;
}

void Simulation::accept(double dt) {
  integrator_->advance(state_, *iterate_, dt);
  problem_->zeroPinned(*state_.velocities);
}

bool Simulation::advance(double dt, int halvings, StepRecord& record) {
  if (solveEither(dt, record)) {
    int order = 0;
    record.errorEstimate = std::max(record.errorEstimate, localError(dt, order));
    accept(dt);
    return true;
  }
  if (halvings >= maxHalvings_) return false;
  ++record.substeps;  // one solve becomes two
  return advance(0.5 * dt, halvings + 1, record) && advance(0.5 * dt, halvings + 1, record);
}

double Simulation::nextStop() const {
  const double t = state_.time;
  if (framePeriod_ <= 0) return endTime_;
  const double frame = (std::floor(t / framePeriod_ * (1 + 1e-12) + 1e-9) + 1) * framePeriod_;
  return std::min(frame, endTime_);
}

bool Simulation::advanceAdaptively(StepRecord& record, double& landing) {
  const double stop = nextStop();
  for (;;) {
    const double before = controller_->proposed();
    double dt = before;
    // Land on the stop without leaving a sliver of a step before it.
    const double remaining = stop - state_.time;
    const bool lands = remaining <= 1.01 * dt;
    if (lands)
      dt = remaining;
    else if (remaining < 2 * dt)
      dt = 0.5 * remaining;
    record.dt = dt;
    if (!solveEither(dt, record)) {
      controller_->solveFailed(dt);
    } else {
      int order = 0;
      const double error = localError(dt, order);
      record.errorEstimate = error;
      if (controller_->judge(dt, error, order)) {
        accept(dt);
        // A step cut short to land says nothing against the size the controller wanted.
        if (dt < before) controller_->setProposed(std::max(before, controller_->proposed()));
        landing = lands ? stop : state_.time;
        record.newton.failure.clear();
        return true;
      }
      ++record.errorRejections;
      record.newton.failure = "local error estimate " + std::to_string(error) +
                              " above the Tolerance " + std::to_string(controller_->tolerance());
    }
    if (controller_->proposed() < controller_->minimumStep()) {
      record.newton.failure += " at the Minimum Time Step " +
                               std::to_string(controller_->minimumStep()) +
                               " (Time Integration/Adaptive)";
      return false;
    }
  }
}

StepRecord Simulation::step() {
  Kokkos::Timer timer;
  StepRecord record;
  record.dt = dt_;
  const double start = state_.time;
  // Sub-steps that converged before a later one failed leave the state mid-step; a failed
  // step restores the start, so the last good state is always the end of a whole step.
  const auto history = integrator_->history();
  std::vector<Teuchos::RCP<Vector>> live = {state_.positions, state_.velocities};
  live.insert(live.end(), history.begin(), history.end());
  if (backup_.size() != live.size())
    for (const auto& v : live) backup_.push_back(Teuchos::rcp(new Vector(v->getMap())));
  for (size_t v = 0; v < live.size(); ++v) Tpetra::deep_copy(*backup_[v], *live[v]);
  const double historyDt = integrator_->historyDt();

  // Sub-steps add dt in pieces; the clock of a whole step is exact.
  double end = start + dt_;
  const bool done = controller_ ? advanceAdaptively(record, end) : advance(dt_, 0, record);
  const std::string why = record.newton.failure;
  record.newton.converged = done;
  record.newton.failure = done ? "" : why;
  if (done) {
    ++state_.step;
    state_.time = end;
  } else {
    for (size_t v = 0; v < live.size(); ++v) Tpetra::deep_copy(*live[v], *backup_[v]);
    integrator_->setHistoryDt(historyDt);
    state_.time = start;
  }
  record.step = state_.step + (done ? 0 : 1);
  record.time = done ? state_.time : start + record.dt;
  record.invariants = invariants();
  record.seconds = timer.seconds();
  return record;
}

bool Simulation::finished() const {
  return controller_ ? state_.time >= endTime_ : state_.step >= numSteps_;
}

void Simulation::writeFrame() {
  if (!output_->wantsFrame(state_)) return;
  problem_->force(*state_.positions, *force_);
  output_->frame(state_, *force_);
}

void Simulation::checkpoint() {
  checkpoints_.write(*output_, network_->info(), state_, *integrator_, controller_.get());
}

void Simulation::restart(const std::string& file) {
  checkpoints_.read(file, *output_, network_->info(), state_, *integrator_, controller_.get());
  output_->resume(state_);
  summary_.restartStep = state_.step;
  summary_.initial = invariants();
}

int Simulation::agreedInterrupt() const {
  int any = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MAX, interruptSignal(),
                     Teuchos::outArg(any));
  return any;
}

void Simulation::writeOutputs(const std::string& status) {
  output_->endProgressLine();
  summary_.status = status;
  summary_.warnings = runWarnings(summary_.totals);
  summary_.effects = problem_->effectCosts();
  if (reuse_) summary_.preconditionerBuilds = reuse_->builds();
  output_->finalState(state_);
  output_->summary(summary_);
}

const RunSummary& Simulation::run(const StepObserver& observer) {
  try {
    return runSteps(observer);
  } catch (const OutputError& e) {
    // Every rank is here (a failed write is raised on all of them): say in the summary why the
    // run stopped, if the disk still takes that much.
    summary_.failure = std::string("an output could not be written: ") + e.what();
    try {
      writeOutputs("output failed");
    } catch (const OutputError&) {
    }
    throw;
  }
}

const RunSummary& Simulation::runSteps(const StepObserver& observer) {
  writeFrame();
  Kokkos::Timer clock, sinceCheckpoint;
  while (!finished()) {
    // Between steps, never inside one: the state is whole, and a checkpoint of it continues
    // bit-identically.
    if (const int signal = agreedInterrupt()) {
      summary_.stopReason = "interrupted by " + signalName(signal) + " after step " +
                            std::to_string(state_.step) + " of " + std::to_string(numSteps_) +
                            " (t = " + std::to_string(state_.time) + ")";
      checkpoint();
      writeOutputs("interrupted");
      throw Interrupted(summary_.stopReason, signal, checkpoints_.file());
    }
    Kokkos::Timer timer;
    auto record = step();
    if (record.newton.converged) writeFrame();
    record.seconds = timer.seconds();
    summary_.totals.add(record);
    output_->step(record);
    if (observer) observer(record);
    const double done = controller_ ? state_.time / endTime_
                                    : static_cast<double>(state_.step) / std::max(1L, numSteps_);
    output_->progress(record, numSteps_, done, clock.seconds());
    if (record.newton.converged) {
      if (checkpoints_.dueAfter(state_.step, sinceCheckpoint.seconds(), *network_->comm())) {
        checkpoint();
        sinceCheckpoint.reset();
      }
    }
    if (!record.newton.converged) {
      checkpoint();
      summary_.failure = "step " + std::to_string(record.step) +
                         " (t = " + std::to_string(record.time) + "): " + record.newton.failure;
      writeOutputs("failed");
      throw SolverError(summary_.failure + " (after " + std::to_string(record.rejected) +
                        " rejected solves); the last good state (step " +
                        std::to_string(state_.step) + ", t = " + std::to_string(state_.time) +
                        ") is in " + output_->path("Positions File") + " and " +
                        checkpoints_.file() + " (continue with --restart)");
    }
  }
  // So that the run can be continued past its end (--restart, a later End Time).
  if (checkpoints_.dueAtEnd(state_.step)) checkpoint();
  writeOutputs("completed");
  return summary_;
}

}  // namespace hooke
