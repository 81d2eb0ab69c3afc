#pragma once
// Everything a run writes: the final positions and velocities (one node a line, x y z with 17
// significant digits, global node order), the JSON summary, and a VTK series for ParaView.
//
// Node data are gathered to rank 0, which alone writes; every file is written to a temporary
// name and renamed, so a crash never leaves a truncated file behind.

#include "hooke/integrators/integrator.hpp"
#include "hooke/network/distribution.hpp"
#include "hooke/simulation/run_summary.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

namespace hooke {

namespace output {
class PvdSeries;
}

/// The `Output` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validOutputParameters();

class RunOutput {
 public:
  /// Creates the output folder (or fails naming it) before any work is done.
  /// `pinned`: 1 for each pinned node (global order), shown as point data.
  RunOutput(const Teuchos::ParameterList& params, const Network& global,
            const DistributedNetwork& local, std::vector<double> pinned);
  ~RunOutput();

  /// The progress line of `Progress Every` (rank 0 only); `done`: the fraction of the run's
  /// simulated time covered, 1 at the end.
  void progress(const StepRecord& record, long numSteps, double done, double elapsed) const;
  /// Whether the state's step gets a VTK frame (a multiple of `VTK Every`, step 0 included).
  bool wantsFrame(const State& state) const;
  /// Frames by simulated time instead of step count: at the multiples of `period` (adaptive
  /// steps land on them).
  void setFramePeriod(double period) { framePeriod_ = period; }
  /// A VTK frame: positions, and per node velocity, net force, mass and the pinned flag; per
  /// link tension and strain.
  void frame(const State& state, const Vector& force);
  /// The positions and velocities files.
  void finalState(const State& state);
  void summary(const RunSummary& summary) const;

  /// Full path of a configured file ("" when that output is switched off).
  std::string path(const std::string& key) const;

  /// x y z of every node on rank 0 (empty elsewhere), in global node order.
  std::vector<double> gather(const Vector& v) const;
  /// The reverse: rank 0's values (global node order) into the distributed v.
  void scatter(const std::vector<double>& all, Vector& v) const;

 private:
  std::string directory_;
  Teuchos::ParameterList params_;
  const Network& global_;
  Teuchos::RCP<const Import> toRoot_;
  Teuchos::RCP<Vector> rootVector_;
  int vtkEvery_ = 0;
  double framePeriod_ = 0;  ///< 0: frames every VTK Every steps
  std::vector<double> pinned_;
  std::unique_ptr<output::PvdSeries> series_;
};

}  // namespace hooke
