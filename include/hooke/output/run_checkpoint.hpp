#pragma once
// A run's checkpoints: when one is due (the Checkpoint sublist), and what it holds so that the
// run continues bit for bit -- the state, the step and the time, the integrator's history and
// the adaptive controller's next step -- gathered to rank 0, which writes it (the format is
// output/checkpoint.hpp's); and the way back, for --restart.

#include "hooke/integrators/integrator.hpp"
#include "hooke/integrators/step_controller.hpp"
#include "hooke/output/run_output.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <string>

namespace hooke {

class RunCheckpoints {
 public:
  /// `params`: the whole validated scene list (its Checkpoint sublist and Output/Directory).
  explicit RunCheckpoints(const Teuchos::ParameterList& params);

  /// Where they are written: Checkpoint/File in Output/Directory.
  const std::string& file() const { return file_; }
  /// After a converged step: one is due by the step count, or by rank 0's clock
  /// (`secondsSinceLast`), so that every rank writes the same checkpoints.
  bool dueAfter(long step, double secondsSinceLast, const Teuchos::Comm<int>& comm) const;
  /// At the run's end: Checkpoint/At End, unless the last one was of this very step.
  bool dueAtEnd(long step) const { return atEnd_ && lastStep_ != step; }

  /// Writes the checkpoint of `state`, with `integrator`'s history and the next step of
  /// `controller` (null: fixed steps).
  void write(const RunOutput& output, const NetworkInfo& network, const State& state,
             const Integrator& integrator, const StepController* controller);
  /// Reads `path` (on rank 0) into `state`, `integrator`'s history and `controller`. Throws
  /// InputError naming the file when it is not a checkpoint of this network and integrator.
  void read(const std::string& path, const RunOutput& output, const NetworkInfo& network,
            State& state, Integrator& integrator, StepController* controller) const;

 private:
  int every_ = 0;
  double everySeconds_ = 0;
  bool atEnd_ = true;
  std::string file_;
  long lastStep_ = -1;  ///< the step of the last checkpoint written
};

}  // namespace hooke
