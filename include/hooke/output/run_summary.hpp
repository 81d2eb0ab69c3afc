#pragma once
// The record of a run, step by step, as the JSON summary reports it.

#include "hooke/problem/effect_cost.hpp"
#include "hooke/solvers/newton_report.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace hooke {

/// Conserved or dissipated quantities of a state, summed over all nodes.
struct Invariants {
  std::array<double, 3> momentum{};  ///< sum of M U
  double kinetic = 0;                ///< sum of M |U|^2 / 2
  double potential = 0;              ///< the effects' potential energy
};

struct StepRecord {
  long step = 0;
  double time = 0;  ///< at the end of the step
  double dt = 0;
  NewtonReport newton;  ///< every solve of the step (rejected ones included), concatenated
  int rejected = 0;     ///< solves that failed and were redone (other guess, or halved dt)
  int substeps = 1;     ///< accepted solves the step took
  /// The estimated local error (Time Integration/Adaptive/Tolerance's measure), largest over
  /// the step's solves
  double errorEstimate = 0;
  int errorRejections = 0;  ///< adaptive steps redone smaller because of their error
  double seconds = 0;       ///< wall time of the whole step (solve, velocity update, output)
  Invariants invariants;
};

/// What the steps of a run add up to, kept as they go: the steps themselves are streamed to
/// Output/Steps File, so that memory does not grow with the run.
struct RunTotals {
  long steps = 0;
  long long newton = 0, linear = 0;
  double assemblySeconds = 0, linearSolveSeconds = 0, stepSeconds = 0;
  long cutSteps = 0, extraSolves = 0, rejectedSolves = 0, projectedRetries = 0;
  long inexactDirections = 0, saddles = 0, indefiniteRetries = 0, tightRetries = 0;
  long trustRegionRetries = 0, indefiniteSolves = 0;
  /// The first few steps that were cut or ended at a saddle, for the warnings.
  std::vector<long> cutStepNumbers, saddleStepNumbers;

  void add(const StepRecord& step);
};

/// How the nodes were shared out among the ranks (Distribution).
struct PartitionReport {
  std::string method;  ///< "Blocks", "Coordinates" or "Graph"
  bool renumbered = false;
  long long cutLinks = 0;  ///< links whose ends have different owners
  /// Per rank: owned nodes, ghost nodes, links with a ghost end.
  std::vector<std::array<long long, 3>> ranks;
};

/// Hooke's choice of linear solver for a scene that names none (solvers/linear_solver.hpp's
/// chooseLinearSolver); `preconditioner` empty: the scene named its own.
struct SolverChoiceReport {
  std::string preconditioner, reason;
  double stepRatio = 0;  ///< h over the explicit stability limit; 0: not estimated
  double extent = 0;     ///< the network's size in links
};

struct RunSummary {
  std::string scene;
  std::string commandLine;
  /// The whole parameter list the run used: every default filled in, every override applied,
  /// the Linear Solver list Hooke built its solver from.
  Teuchos::RCP<const Teuchos::ParameterList> parameters;
  /// "completed", "failed" with `failure`, "interrupted", or "output failed" with `failure`
  std::string status = "running";
  std::string failure;
  std::string stopReason;  ///< why an interrupted run stopped (which signal, after which step)
  /// What the run did that its user must hear of although it completed: steps cut, solves
  /// rejected, tangents projected, Krylov solves capped (Simulation fills it at the end)
  std::vector<std::string> warnings;
  std::vector<std::string> inputWarnings;  ///< Scene::warnings, printed when it was read
  std::string method;
  int ranks = 1;
  int threads = 1;
  std::string executionSpace;
  long long nodes = 0, links = 0;
  PartitionReport partition;
  std::vector<EffectCost> effects;  ///< the active effects, with their evaluation cost
  long long pinned = 0;
  double setupSeconds = 0;
  /// An explicit method's largest stable step, estimated at the initial state; 0: implicit
  double stabilityLimit = 0;
  /// The MueLu hierarchies built, each kept for the Jacobians after it until the Krylov solves
  /// found it stale (solvers/preconditioner_reuse.hpp); -1: no preconditioner is kept.
  int preconditionerBuilds = -1;
  SolverChoiceReport solverChoice;
  /// What Newton's matrix is stored as (StepProblem::JacobianStorage): "lower blocks" or
  /// "point rows"; empty for an explicit method.
  std::string newtonMatrix;
  Invariants initial;
  /// The step a restart continued from (-1: none); `steps` in the summary then holds the whole
  /// history, `totals` the steps of this process.
  long restartStep = -1;
  RunTotals totals;
};

}  // namespace hooke
