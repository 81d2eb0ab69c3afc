#pragma once
// The time loop: builds the step problem, the solvers and the outputs from a scene, then
// advances the state step by step, recording what each step cost.

#include "hooke/integrators/integrator.hpp"
#include "hooke/integrators/step_controller.hpp"
#include "hooke/network/distribution.hpp"
#include "hooke/output/run_checkpoint.hpp"
#include "hooke/output/run_output.hpp"
#include "hooke/output/run_summary.hpp"
#include "hooke/simulation/scene.hpp"
#include "hooke/solvers/newton_solver.hpp"

#include <functional>
#include <memory>

namespace hooke {

/// Called after every step with its record (the run keeps only totals; Output/Steps File has
/// every step).
using StepObserver = std::function<void(const StepRecord&)>;

class Simulation {
 public:
  /// Everything that can fail on bad input fails here, before any output is written. The
  /// scene's network (rank 0's whole, or every rank's block) is dealt to the ranks, and left
  /// as it is.
  Simulation(const Scene& scene, Teuchos::RCP<const Comm> comm);
  /// The same, letting the scene's network go as soon as its blocks are sent, so that rank 0
  /// holds no more than its part from then on; the rest of `scene` is left as it is.
  Simulation(Scene&& scene, Teuchos::RCP<const Comm> comm);
  ~Simulation();

  /// Runs every step and writes the outputs. Throws SolverError (after writing the last good
  /// state and a summary saying why) when a step fails, and Interrupted (after writing a
  /// checkpoint and the outputs) when any rank has received SIGINT or SIGTERM
  /// (installInterruptHandlers) before a step, and OutputError (after trying to write the
  /// summary with status "output failed") when an output cannot be written.
  const RunSummary& run(const StepObserver& observer = StepObserver());

  /// Continues from a checkpoint (Checkpoint sublist, or --restart): the state, the step count,
  /// the time and the integrator's history. Throws InputError if the file is not valid for
  /// this scene.
  void restart(const std::string& file);
  /// Writes a checkpoint of the current state to the `Checkpoint/File`.
  void checkpoint();

  /// Advances one step; returns its record (converged or not) without writing anything. A
  /// failed solve is retried from the other initial guess, then as two half steps, recursively
  /// (Time Integration/Maximum Step Halvings); the step fails only when all of that does.
  StepRecord step();

  const State& state() const { return state_; }
  const StepProblem& problem() const { return *problem_; }
  const DistributedNetwork& network() const { return *network_; }
  Invariants invariants() const;

 private:
  /// `release`: &scene, whose network or block is let go once sent; null: left as it is.
  Simulation(const Scene& scene, Scene* release, Teuchos::RCP<const Comm> comm);
  const RunSummary& runSteps(const StepObserver& observer);
  /// One Newton (or trust-region) solve of a step of size dt from the current state, into
  /// iterate_.
  bool solve(double dt, bool inertialGuess, bool trustRegion, NewtonReport& report);
  /// solve() from the configured initial guess, then from the other, then by the trust region;
  /// records each.
  bool solveEither(double dt, StepRecord& record);
  /// The solved step's estimated local error, relative to the network's size; its order.
  double localError(double dt, int& order);
  /// Makes the solved step the current state.
  void accept(double dt);
  /// The next output time or the end, whichever comes first (adaptive steps land on it).
  double nextStop() const;
  /// One adaptive step: retried smaller until its error is within tolerance; `landing` gets
  /// the exact time it ends at.
  bool advanceAdaptively(StepRecord& record, double& landing);
  bool finished() const;
  /// A VTK frame of the current state, when the output wants one.
  void writeFrame();
  /// dt from the current state, halving on failure; records every solve (fixed steps).
  bool advance(double dt, int halvings, StepRecord& record);
  /// The signal any rank has received (0: none), the same on every rank, so that all stop
  /// after the same step whichever saw it first.
  int agreedInterrupt() const;
  /// The final state and the summary of a run that ends here with `status`.
  void writeOutputs(const std::string& status);

  std::shared_ptr<const DistributedNetwork> network_;
  Teuchos::RCP<StepProblem> problem_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<StepController> controller_;  ///< null: fixed steps
  std::unique_ptr<NewtonSolver> newton_;
  Teuchos::RCP<PreconditionerReuse> reuse_;  ///< null: the preconditioner is built every solve
  std::unique_ptr<RunOutput> output_;
  State state_;
  Teuchos::RCP<Vector> predictor_, origin_, iterate_, force_, error_;
  std::vector<Teuchos::RCP<Vector>> backup_;  ///< the state at the start of the step
  ScalarView masses_;
  double dt_ = 0;
  RunCheckpoints checkpoints_;
  int maxHalvings_ = 0;
  bool inertialGuess_ = false;
  long numSteps_ = 0;
  double endTime_ = 0;      ///< adaptive: the run ends here
  double framePeriod_ = 0;  ///< adaptive: frames at its multiples
  double errorScale_ = 1;   ///< the network's size, which local errors are relative to
  RunSummary summary_;
};

}  // namespace hooke
