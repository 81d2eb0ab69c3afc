#include "hooke/output/run_output.hpp"

#include "hooke/core/error.hpp"
#include "hooke/output/atomic_file.hpp"
#include "hooke/output/json_writer.hpp"
#include "hooke/output/vtk_writer.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace hooke {

namespace fs = std::filesystem;

Teuchos::RCP<const Teuchos::ParameterList> validOutputParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Output"));
  const auto fileName = Teuchos::rcp(new Teuchos::FileNameValidator(false));
  valid->set("Directory", "hooke-output",
             "Folder for every output file, relative to the working directory; created if needed",
             fileName);
  valid->set("Positions File", "positions.txt",
             "Final positions: one node a line, x y z, 17 significant digits; empty: not written",
             fileName);
  valid->set("Velocities File", "velocities.txt",
             "Final velocities, same format; empty: not written", fileName);
  valid->set("Summary File", "summary.json",
             "JSON run summary: per step Newton and linear iterations, residual norms, times; "
             "empty: not written",
             fileName);
  const auto count = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>());
  count->setMin(0);
  valid->set("VTK Every", 0,
             "Write a ParaView .vtu frame every this many steps (and at step 0), listed in a .pvd "
             "series; 0: no VTK output",
             count);
  const auto progress = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>());
  progress->setMin(-1);
  valid->set("Progress Every", 0,
             "A progress line (step, simulated time, Newton and CG iterations, ETA) from rank 0 "
             "every this many steps; 0: on a terminal one line updated in place every step, "
             "otherwise about ten lines a run; -1: none",
             progress);
  valid->set("VTK Name", "hooke", "Base name of the .pvd series and its .vtu frames", fileName);
  return valid;
}

RunOutput::RunOutput(const Teuchos::ParameterList& params, const Network& global,
                     const DistributedNetwork& local, std::vector<double> pinned)
    : directory_(params.get<std::string>("Directory")),
      params_(params),
      global_(global),
      vtkEvery_(params.get<int>("VTK Every")),
      pinned_(std::move(pinned)) {
  const auto& comm = *local.comm();
  std::string error;
  if (comm.getRank() == 0) {
    try {
      output::ensureDirectory(directory_);
    } catch (const std::exception& e) {
      error = std::string("Output/Directory: ") + e.what();
    }
  }
  int failed = error.empty() ? 0 : 1;
  Teuchos::broadcast(comm, 0, &failed);
  if (failed) throw InputError(error.empty() ? "Output/Directory: cannot be created" : error);

  const auto dofs = static_cast<Tpetra::global_size_t>(local.dofMap()->getGlobalNumElements());
  const auto rootMap = Teuchos::rcp(
      new Map(dofs, comm.getRank() == 0 ? static_cast<size_t>(dofs) : 0, 0, local.comm()));
  toRoot_ = Teuchos::rcp(new Import(local.dofMap(), rootMap));
  rootVector_ = Teuchos::rcp(new Vector(rootMap));
  if (vtkEvery_ > 0 && comm.getRank() == 0)
    series_ = std::make_unique<output::PvdSeries>(
        (fs::path(directory_) / (params.get<std::string>("VTK Name") + ".pvd")).string());
}

RunOutput::~RunOutput() = default;

std::string RunOutput::path(const std::string& key) const {
  const auto name = params_.get<std::string>(key);
  return name.empty() ? name : (fs::path(directory_) / name).string();
}

std::vector<double> RunOutput::gather(const Vector& v) const {
  rootVector_->doImport(v, *toRoot_, Tpetra::INSERT);
  const auto view = rootVector_->getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> all(view.extent(0));
  for (size_t i = 0; i < all.size(); ++i) all[i] = view(i, 0);
  return all;
}

void RunOutput::scatter(const std::vector<double>& all, Vector& v) const {
  {
    auto view = rootVector_->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < view.extent(0); ++i) view(i, 0) = all[i];
  }
  v.doExport(*rootVector_, *toRoot_, Tpetra::INSERT);
}

namespace {

void writeNodeTriples(const std::string& file, const std::vector<double>& values) {
  output::writeFileAtomically(file, [&](std::ostream& out) {
    char line[96];
    for (size_t k = 0; k + 2 < values.size(); k += 3) {
      const int n = std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", values[k],
                                  values[k + 1], values[k + 2]);
      out.write(line, n);
    }
  });
}

void writeInvariants(output::JsonWriter& json, const Invariants& inv) {
  json.beginObject();
  json.array("momentum", std::vector<double>(inv.momentum.begin(), inv.momentum.end()));
  json.field("kinetic_energy", inv.kinetic);
  json.field("potential_energy", inv.potential);
  json.field("total_energy", inv.kinetic + inv.potential);
  json.endObject();
}

}  // namespace

void RunOutput::progress(const StepRecord& record, long numSteps, double done,
                         double elapsed) const {
  if (rootVector_->getMap()->getComm()->getRank() != 0) return;
  const int every = params_.get<int>("Progress Every");
  if (every < 0) return;
  const bool terminal = ::isatty(STDOUT_FILENO) == 1;
  const long step = record.step;
  const bool last = done >= 1.0;
  const long interval = every > 0 ? every : terminal ? 1 : std::max(1L, numSteps / 10);
  if (step % interval != 0 && !last) return;
  long linear = 0;
  for (int it : record.newton.linearIterations) linear += it;
  const double eta = done > 0 ? elapsed / done * (1.0 - done) : 0.0;
  std::printf("%sstep %ld (%.0f%%)  t = %.6g  dt = %.3g  Newton %d  CG %ld  ETA %.1f s%s",
              terminal ? "\r" : "", step, 100.0 * done, record.time, record.dt,
              record.newton.iterations(), linear, eta, terminal && !last ? "" : "\n");
  std::fflush(stdout);
}

bool RunOutput::wantsFrame(const State& state) const {
  if (vtkEvery_ <= 0) return false;
  if (framePeriod_ <= 0) return state.step % vtkEvery_ == 0;
  const double frames = state.time / framePeriod_;
  return std::abs(frames - std::round(frames)) <= 1e-9 * std::max(1.0, frames);
}

void RunOutput::frame(const State& state, const Vector& force) {
  const auto x = gather(*state.positions);
  const auto u = gather(*state.velocities);
  const auto f = gather(force);
  if (!series_) return;
  const auto& g = global_;
  std::vector<double> tension(g.numLinks()), strain(g.numLinks());
  for (std::int64_t l = 0; l < g.numLinks(); ++l) {
    const auto i = g.linkNodes[2 * l], j = g.linkNodes[2 * l + 1];
    const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1],
                 dz = x[3 * j + 2] - x[3 * i + 2];
    const double R = std::sqrt(dx * dx + dy * dy + dz * dz), R0 = g.restLength[l];
    tension[l] = g.stiffness[l] * (R - R0);
    strain[l] = R0 > 0 ? (R - R0) / R0 : 0.0;
  }
  output::VtkFrame vtk;
  vtk.positions = &x;
  vtk.links = &g.linkNodes;
  vtk.pointData = {
      {"velocity", 3, &u}, {"force", 3, &f}, {"mass", 1, &g.masses}, {"pinned", 1, &pinned_}};
  vtk.cellData = {{"tension", 1, &tension}, {"strain", 1, &strain}};
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06ld.vtu", params_.get<std::string>("VTK Name").c_str(),
                state.step);
  output::writeVtu((fs::path(directory_) / name).string(), vtk);
  series_->add(state.time, name);
  series_->write();
}

void RunOutput::finalState(const State& state) {
  const auto x = gather(*state.positions);
  const auto u = gather(*state.velocities);
  if (rootVector_->getMap()->getComm()->getRank() != 0) return;
  if (!path("Positions File").empty()) writeNodeTriples(path("Positions File"), x);
  if (!path("Velocities File").empty()) writeNodeTriples(path("Velocities File"), u);
}

void RunOutput::summary(const RunSummary& s) const {
  if (rootVector_->getMap()->getComm()->getRank() != 0 || path("Summary File").empty()) return;
  output::writeFileAtomically(path("Summary File"), [&](std::ostream& out) {
    output::JsonWriter json(out);
    json.beginObject();
    json.field("hooke_version", std::string(HOOKE_VERSION));
    json.field("scene", s.scene);
    json.field("status", s.status);
    if (!s.failure.empty()) json.field("failure", s.failure);
    if (!s.stopReason.empty()) json.field("stop_reason", s.stopReason);
    json.array("warnings", s.warnings);
    json.field("method", s.method);
    json.field("ranks", s.ranks).field("threads", s.threads);
    json.field("execution_space", s.executionSpace);
    json.field("nodes", s.nodes).field("links", s.links);
    json.key("effects").beginArray();
    for (const auto& effect : s.effects) {
      json.beginObject().field("name", effect.name).field("evaluations", effect.evaluations);
      json.field("seconds", effect.seconds).endObject();
    }
    json.endArray();
    json.field("pinned_nodes", s.pinned);
    json.field("setup_seconds", s.setupSeconds);
    json.key("initial");
    writeInvariants(json, s.initial);

    long newton = 0, linear = 0;
    double assembly = 0, solve = 0, total = 0;
    json.key("steps").beginArray();
    for (const auto& step : s.steps) {
      const auto& n = step.newton;
      json.beginObject();
      json.field("step", static_cast<long long>(step.step)).field("time", step.time);
      json.field("dt", step.dt).field("converged", n.converged);
      if (!n.failure.empty()) json.field("failure", n.failure);
      json.field("newton_iterations", n.iterations());
      json.array("linear_iterations", n.linearIterations);
      json.array("residual_norms", n.residualNorms);
      json.field("line_search_backtracks", n.backtracks);
      json.field("projected_tangent_retries", n.projectedRetries);
      json.field("inexact_directions", n.inexactDirections);
      json.field("indefinite_solves", n.indefiniteSolves);
      json.field("saddle", n.saddle).field("indefinite_retries", n.indefiniteRetries);
      json.field("convergence_ratio", n.convergenceRatio);
      json.field("rejected_solves", step.rejected).field("substeps", step.substeps);
      json.field("error_estimate", step.errorEstimate);
      json.field("error_rejections", step.errorRejections);
      json.key("wall_seconds").beginObject();
      json.field("assembly", n.assemblySeconds).field("linear_solve", n.linearSolveSeconds);
      json.field("rest", step.seconds - n.assemblySeconds - n.linearSolveSeconds);
      json.field("total", step.seconds).endObject();
      json.key("invariants");
      writeInvariants(json, step.invariants);
      json.endObject();
      newton += n.iterations();
      for (int it : n.linearIterations) linear += it;
      assembly += n.assemblySeconds;
      solve += n.linearSolveSeconds;
      total += step.seconds;
    }
    json.endArray();
    json.key("totals").beginObject();
    json.field("steps", s.steps.size());
    json.field("newton_iterations", static_cast<long long>(newton));
    json.field("linear_iterations", static_cast<long long>(linear));
    json.key("wall_seconds").beginObject();
    json.field("setup", s.setupSeconds).field("assembly", assembly).field("linear_solve", solve);
    json.field("rest", total - assembly - solve).field("steps", total).endObject();
    json.endObject();
    json.endObject();
    out << '\n';
  });
}

}  // namespace hooke
