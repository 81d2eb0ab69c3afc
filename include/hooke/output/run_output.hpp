#pragma once
// Everything a run writes: the final positions and velocities (one node a line, x y z with 17
// significant digits, global node order), the JSON summary, and a VTK series for ParaView.
//
// Node data are gathered to rank 0, which alone writes; every file is written to a temporary
// name and renamed, so a crash never leaves a truncated file behind. A write that fails on rank 0
// is an OutputError on every rank (core/collective.hpp).

#include "hooke/integrators/integrator.hpp"
#include "hooke/network/distribution.hpp"
#include "hooke/output/run_summary.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

namespace hooke {

namespace output {
class PvdSeries;
class DirectoryLock;
}  // namespace output
struct CheckpointData;

/// The `Output` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validOutputParameters();

class RunOutput {
 public:
  /// Checks every output name (output/output_paths.hpp) against each other, the checkpoint's
  /// and the run's `inputs`, creates the folders and locks Output/Directory, before any work
  /// is done; throws InputError naming the key. `pinned`: 1 for each pinned owned node, shown
  /// as point data.
  RunOutput(const Teuchos::ParameterList& params, const std::string& checkpointName,
            const std::vector<std::string>& inputs, const Network& global,
            const DistributedNetwork& local, const std::vector<double>& pinned);
  /// A run output refers to rank 0's global network (its links, for each frame's tensions),
  /// which must outlive it there: a temporary would not. The other ranks' may be let go.
  RunOutput(const Teuchos::ParameterList& params, const std::string& checkpointName,
            const std::vector<std::string>& inputs, Network&& global,
            const DistributedNetwork& local, const std::vector<double>& pinned) = delete;
  ~RunOutput();

  /// The progress line of `Progress Every` (rank 0 only); `done`: the fraction of the run's
  /// simulated time covered, 1 at the end.
  void progress(const StepRecord& record, long numSteps, double done, double elapsed);
  /// Ends a progress line left open on a terminal, so that what follows starts a line.
  void endProgressLine();
  /// Whether the state's step gets a VTK frame (a multiple of `VTK Every`, step 0 included).
  bool wantsFrame(const State& state) const;
  /// Frames by simulated time instead of step count: at the multiples of `period` (adaptive
  /// steps land on them).
  void setFramePeriod(double period) { framePeriod_ = period; }
  /// A VTK frame: positions, and per node velocity, net force, mass and the pinned flag; per
  /// link tension and strain.
  void frame(const State& state, const Vector& force);
  /// Continues the output of a run restarted at `state`: the .pvd keeps the frames the run
  /// wrote before it.
  void resume(const State& state);
  /// Appends a step's record to Output/Steps File.
  void step(const StepRecord& record);
  /// The positions and velocities files.
  void finalState(const State& state);
  void summary(const RunSummary& summary) const;
  /// A checkpoint (output/checkpoint.hpp) of data gathered to rank 0.
  void checkpoint(const std::string& file, const CheckpointData& data) const;

  /// Full path of a configured file ("" when that output is switched off).
  std::string path(const std::string& key) const;

  /// x y z of every node on rank 0 (empty elsewhere), in global node order.
  std::vector<double> gather(const Vector& v) const;
  /// The reverse: rank 0's values (global node order) into the distributed v.
  void scatter(const std::vector<double>& all, Vector& v) const;

 private:
  const Teuchos::Comm<int>& comm() const;
  // Rank 0's halves of frame() and summary(), on gathered data.
  void writeFrame(long step, double time, const std::vector<double>& x,
                  const std::vector<double>& u, const std::vector<double>& f);
  void writeSummary(const RunSummary& summary) const;

  std::string directory_;
  Teuchos::ParameterList params_;
  const Network& global_;
  Teuchos::RCP<const Import> toRoot_;
  Teuchos::RCP<Vector> rootVector_;
  int vtkEvery_ = 0;
  double framePeriod_ = 0;  ///< 0: frames every VTK Every steps
  std::vector<double> pinned_;
  /// Each node's structure (its index in Network::structures; -1 for a massive point), so that
  /// ParaView can colour or threshold by it; empty for a scene of one structure.
  std::vector<double> structure_;
  std::unique_ptr<output::PvdSeries> series_;
  std::unique_ptr<output::DirectoryLock> lock_;
  std::string stepsPath_;  ///< Output/Steps File, or a temporary in Output/Directory
  bool stepsTemporary_ = false;
  int stepsFd_ = -1;               ///< open for appending after the first record
  long stepsBytes_ = 0;            ///< its length after the last whole record
  long resumedStep_ = -1;          ///< the step a restart continues from; -1: a fresh run
  bool progressLineOpen_ = false;  ///< a progress line on a terminal, not yet ended
};

}  // namespace hooke
