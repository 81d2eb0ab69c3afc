#pragma once
// Everything a run writes: the final positions and velocities (one node a line, x y z with 17
// significant digits, global node order), the JSON summary, and a VTK series for ParaView.
//
// Rank 0 alone writes, each file as its data come, a chunk of global indices at a time
// (core/root_stream.hpp): no rank holds a whole array or the network's links. Every file is
// written to a temporary name and renamed, so a crash never leaves a truncated file behind. A
// write that fails on rank 0 is an OutputError on every rank (core/collective.hpp).

#include "hooke/core/root_stream.hpp"
#include "hooke/integrators/integrator.hpp"
#include "hooke/network/distribution.hpp"
#include "hooke/output/run_summary.hpp"

#include <Teuchos_ParameterList.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hooke {

namespace output {
class PvdSeries;
class DirectoryLock;
}  // namespace output

/// The `Output` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validOutputParameters();

class RunOutput {
 public:
  /// Checks every output name (output/output_paths.hpp) against each other, the checkpoint's
  /// and the run's `inputs`, creates the folders and locks Output/Directory, before any work
  /// is done; throws InputError naming the key. `values`: the network's masses and links'
  /// values, read here; `pinned`: 1 for each pinned owned node, shown as point data.
  /// Collective.
  RunOutput(const Teuchos::ParameterList& params, const std::string& checkpointName,
            const std::vector<std::string>& inputs,
            std::shared_ptr<const DistributedNetwork> network, const NetworkValues& values,
            const std::vector<double>& pinned);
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

  /// Full path of a configured file ("" when that output is switched off).
  std::string path(const std::string& key) const;

  /// Collective: v's values (3 an owned node) to rank 0's `consume(first, values)`, in global
  /// node order a chunk at a time (RootStream::gather).
  void gather(const Vector& v,
              const std::function<void(std::int64_t, const std::vector<double>&)>& consume) const;
  /// Collective, the other way: rank 0's `produce(first, values)` into the distributed v.
  void scatter(Vector& v,
               const std::function<void(std::int64_t, std::vector<double>&)>& produce) const;

 private:
  const Teuchos::Comm<int>& comm() const { return *network_->comm(); }
  /// A file of one line a node, x y z, written from v as it comes; `counted`: the node count
  /// on a line first and the first `nodes` nodes only, as IBAMR's .vertex files have them.
  void writeNodeTriples(const std::string& file, const Vector& v, bool counted = false,
                        std::int64_t nodes = -1) const;
  void writeSummary(const RunSummary& summary) const;

  std::string directory_;
  Teuchos::ParameterList params_;
  std::shared_ptr<const DistributedNetwork> network_;
  RootStream nodes_;  ///< the owned nodes
  int vtkEvery_ = 0;
  double framePeriod_ = 0;  ///< 0: frames every VTK Every steps
  /// What the frames alone read (the links this rank writes, their values, ...), kept only
  /// when VTK Every > 0.
  struct Frames;
  std::unique_ptr<const Frames> frames_;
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
