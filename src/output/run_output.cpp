#include "hooke/output/run_output.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/core/version.hpp"
#include "hooke/effects/spring_law.hpp"
#include "hooke/output/atomic_file.hpp"
#include "hooke/output/checkpoint.hpp"
#include "hooke/output/json_writer.hpp"
#include "hooke/output/output_paths.hpp"
#include "hooke/output/root_file.hpp"
#include "hooke/output/vtk_writer.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include <fcntl.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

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
  valid->set("Final Vertex File", "final.vertex",
             "Final positions of the structure's nodes (massive points left out: the scene "
             "makes them again) as an IBAMR .vertex file (the count, then x y z a line), so "
             "that a run's end can start another (Scene/Vertex File); empty: not written",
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
             "every this many steps, a line each; 0: on a terminal one line updated in place "
             "every step, otherwise (a pipe, a log, any run under mpirun or srun) about ten "
             "lines a run; -1: none",
             progress);
  valid->set("VTK Name", "hooke",
             "Base name of the .pvd series and its .vtu frames (NAME_000000.vtu...), in "
             "Output/Directory; may name a subfolder (frames/run)",
             fileName);
  valid->set("Steps File", "steps.jsonl",
             "Every step's record (the summary's 'steps'), one JSON object a line, appended as "
             "the run goes; empty: kept in a temporary until the summary is written",
             fileName);
  valid->set("Lock Directory", true,
             "Refuse to start while another hooke run writes into Output/Directory (a lock on "
             "the folder, released however the run ends); false: runs may share the folder, each "
             "with output names of its own",
             Teuchos::rcp(new Teuchos::BoolParameterEntryValidator()));
  return valid;
}

namespace {

/// The local links of which this rank owns the first end: each link of the network is one
/// rank's to write.
std::vector<LocalOrdinal> writtenLinks(const DistributedNetwork& network) {
  std::vector<LocalOrdinal> links;
  const auto& ends = network.linkNodesHost();
  for (LocalOrdinal a = 0; a < network.numLocalLinks(); ++a)
    if (ends[2 * a] < network.numOwnedNodes()) links.push_back(a);
  return links;
}

std::vector<std::int64_t> globalLinks(const DistributedNetwork& network,
                                      const std::vector<LocalOrdinal>& links) {
  std::vector<std::int64_t> ids;
  ids.reserve(links.size());
  for (const auto a : links) ids.push_back(network.globalLinks()[a]);
  return ids;
}

/// A vector's values at owned node k, from its host view, as RootStream asks for them.
template <class View>
auto nodeTriples(const View& view) {
  return [&view](std::size_t k, double* out) {
    for (int c = 0; c < 3; ++c) out[c] = view(3 * k + c, 0);
  };
}

template <class T>
std::vector<T> picked(const std::vector<T>& values, const std::vector<LocalOrdinal>& at) {
  std::vector<T> some;
  some.reserve(at.size());
  for (const auto a : at) some.push_back(values[a]);
  return some;
}

}  // namespace

struct RunOutput::Frames {
  Frames(const DistributedNetwork& network, const NetworkValues& values,
         std::vector<double> pinnedFlags)
      : masses(values.masses),
        pinned(std::move(pinnedFlags)),
        links(writtenLinks(network)),
        stream(network.comm(), globalLinks(network, links), network.info().numLinks),
        stiffness(picked(values.stiffness, links)),
        restLength(picked(values.restLength, links)),
        overlap(Teuchos::rcp(new Vector(network.overlapDofMap()))) {}

  /// The owned nodes' masses and pinned flags (1: pinned), shown as point data.
  std::vector<double> masses, pinned;
  /// The local links of which this rank owns the first end, which it writes; their stiffnesses
  /// and rest lengths, for the tensions.
  std::vector<LocalOrdinal> links;
  RootStream stream;
  std::vector<double> stiffness, restLength;
  Teuchos::RCP<Vector> overlap;  ///< the positions of the ends of the local links
};

RunOutput::RunOutput(const Teuchos::ParameterList& params, const std::string& checkpointName,
                     const std::vector<std::string>& inputs,
                     std::shared_ptr<const DistributedNetwork> network, const NetworkValues& values,
                     const std::vector<double>& pinned)
    : directory_(params.get<std::string>("Directory")),
      params_(params),
      network_(std::move(network)),
      nodes_(
          network_->comm(),
          std::vector<std::int64_t>(network_->overlapNodes().begin(),
                                    network_->overlapNodes().begin() + network_->numOwnedNodes()),
          network_->info().numNodes),
      vtkEvery_(params.get<int>("VTK Every")) {
  if (vtkEvery_ > 0) frames_ = std::make_unique<const Frames>(*network_, values, pinned);
  const auto& comm = *network_->comm();
  // Rank 0 alone writes, so its view of the file system is the one that counts.
  onRootOrThrow(comm, [&] {
    const auto outputs = output::checkedOutputPaths(params, checkpointName, inputs);
    std::set<std::string> folders = {directory_};
    for (const auto& output : outputs) folders.insert(fs::path(output.second).parent_path());
    for (const auto& folder : folders) {
      try {
        output::ensureDirectory(folder);
      } catch (const std::runtime_error& e) {
        throw InputError(std::string("Output/Directory: ") + e.what());
      }
    }
    const bool exclusive = params.get<bool>("Lock Directory");
    if (exclusive) lock_ = std::make_unique<output::DirectoryLock>(directory_);
    for (const auto& folder : folders) output::removeStaleTemporaries(folder, exclusive);
  });

  if (vtkEvery_ > 0 && comm.getRank() == 0)
    series_ = std::make_unique<output::PvdSeries>(
        (fs::path(directory_) / (params.get<std::string>("VTK Name") + ".pvd")).string());
  stepsPath_ = path("Steps File");
  stepsTemporary_ = stepsPath_.empty();
  if (stepsTemporary_)
    stepsPath_ =
        (fs::path(directory_) / (".steps.jsonl.tmp." + std::to_string(::getpid()))).string();
}

RunOutput::~RunOutput() {
  if (stepsFd_ >= 0) ::close(stepsFd_);
  if (stepsTemporary_ && comm().getRank() == 0) ::unlink(stepsPath_.c_str());
}

std::string RunOutput::path(const std::string& key) const {
  const auto name = params_.get<std::string>(key);
  return name.empty() ? name : (fs::path(directory_) / name).string();
}

void RunOutput::gather(
    const Vector& v,
    const std::function<void(std::int64_t, const std::vector<double>&)>& consume) const {
  const auto view = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  nodes_.gather<double>(3, nodeTriples(view), consume);
}

void RunOutput::scatter(
    Vector& v, const std::function<void(std::int64_t, std::vector<double>&)>& produce) const {
  const auto view = v.getLocalViewHost(Tpetra::Access::OverwriteAll);
  nodes_.scatter<double>(3, produce, [&](std::size_t k, const double* in) {
    for (int c = 0; c < 3; ++c) view(3 * k + c, 0) = in[c];
  });
}

void RunOutput::writeNodeTriples(const std::string& file, const Vector& v, bool counted,
                                 std::int64_t nodes) const {
  if (nodes < 0) nodes = nodes_.size();
  writeFileOnRoot(comm(), file, [&](std::ostream* out) {
    if (out && counted) *out << nodes << '\n';
    gather(v, [&](std::int64_t first, const std::vector<double>& values) {
      if (!out) return;
      char line[96];
      const auto end = std::min<std::int64_t>(nodes - first, values.size() / 3);
      for (std::int64_t k = 0; k < end; ++k) {
        const int n = std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", values[3 * k],
                                    values[3 * k + 1], values[3 * k + 2]);
        out->write(line, n);
      }
    });
  });
}

namespace {

/// Rank 0 writes; a failure is an OutputError on every rank.
template <class Write>
void writeOnRoot(const Teuchos::Comm<int>& comm, Write&& write) {
  onRootOrThrow(comm, [&] {
    try {
      write();
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      throw OutputError(e.what());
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

void writeStep(output::JsonWriter& json, const StepRecord& step) {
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
  json.field("tight_retries", n.tightRetries);
  json.field("trust_region_retries", n.trustRegionRetries);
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
}

/// A parameter list as a JSON object; values JSON cannot hold (streams, vectors handed to
/// MueLu) by their type's name.
void writeParameters(output::JsonWriter& json, const Teuchos::ParameterList& list) {
  json.beginObject();
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const auto& entry = list.entry(it);
    json.key(name);
    if (entry.isList()) {
      writeParameters(json, list.sublist(name));
    } else if (entry.isType<double>()) {
      json.value(entry.getValue<double>(nullptr));
    } else if (entry.isType<int>()) {
      json.value(entry.getValue<int>(nullptr));
    } else if (entry.isType<bool>()) {
      json.value(entry.getValue<bool>(nullptr));
    } else if (entry.isType<std::string>()) {
      json.value(entry.getValue<std::string>(nullptr));
    } else if (entry.isArray()) {
      std::ostringstream text;
      entry.getAny(false).print(text);
      json.value(text.str());
    } else {
      json.value("(" + entry.getAny(false).typeName() + ")");
    }
  }
  json.endObject();
}

/// The step number of a record writeStep wrote compactly; -1 if it is not one.
long recordStep(const std::string& line) {
  static const std::string prefix = "{\"step\": ";
  if (line.rfind(prefix, 0) != 0) return -1;
  return std::strtol(line.c_str() + prefix.size(), nullptr, 10);
}

}  // namespace

void RunOutput::step(const StepRecord& record) {
  writeOnRoot(comm(), [&] {
    if (stepsFd_ < 0) {
      // The first record of this process: a fresh run starts the file, a restarted one keeps
      // the records up to its checkpoint.
      std::vector<std::string> kept;
      if (resumedStep_ >= 0) {
        std::ifstream old(stepsPath_);
        for (std::string line; std::getline(old, line);) {
          const long n = recordStep(line);
          if (n >= 0 && n <= resumedStep_) kept.push_back(line);
        }
      }
      output::writeFileAtomically(stepsPath_, [&](std::ostream& out) {
        for (const auto& line : kept) out << line << '\n';
      });
      stepsFd_ = ::open(stepsPath_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
      if (stepsFd_ < 0)
        throw OutputError("cannot open '" + stepsPath_ + "': " + std::strerror(errno));
      stepsBytes_ = ::lseek(stepsFd_, 0, SEEK_END);
    }
    std::ostringstream line;
    output::JsonWriter json(line, true);
    writeStep(json, record);
    const std::string text = line.str();
    for (std::size_t done = 0; done < text.size();) {
      const auto n = ::write(stepsFd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int error = errno;
        // Back to the last whole record: the file stays valid JSON Lines.
        const bool cut = ::ftruncate(stepsFd_, stepsBytes_) == 0;
        throw OutputError("cannot write '" + stepsPath_ + "': " + std::strerror(error) +
                          (cut ? "" : " (and its last record could not be cut off)"));
      }
      done += static_cast<std::size_t>(n);
    }
    stepsBytes_ += static_cast<off_t>(text.size());
  });
}

namespace {

/// Whether an MPI launcher started the process. Read before main: MPI_Init sets the same
/// variables in a process started alone.
const bool launchedByMpi = [] {
  for (const char* launcher : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "SLURM_STEP_ID"})
    if (std::getenv(launcher)) return true;
  return false;
}();

/// A terminal a person watches. Under an MPI launcher stdout is a pseudo-terminal of the
/// launcher's even when the launcher's own output goes to a log, so a rank cannot tell: it
/// writes lines.
bool watchedTerminal() { return ::isatty(STDOUT_FILENO) == 1 && !launchedByMpi; }

}  // namespace

void RunOutput::progress(const StepRecord& record, long numSteps, double done, double elapsed) {
  if (comm().getRank() != 0) return;
  const int every = params_.get<int>("Progress Every");
  if (every < 0) return;
  // One line updated in place only when asked for nothing else, on a terminal; otherwise a
  // line per report, which logs and pipes keep.
  const bool inPlace = every == 0 && watchedTerminal();
  const long step = record.step;
  const bool last = done >= 1.0;
  const long interval = every > 0 ? every : inPlace ? 1 : std::max(1L, numSteps / 10);
  if (step % interval != 0 && !last) return;
  long linear = 0;
  for (int it : record.newton.linearIterations) linear += it;
  const double eta = done > 0 ? elapsed / done * (1.0 - done) : 0.0;
  // "\033[K" clears what a longer previous line left to the right.
  std::printf("%sstep %ld (%.0f%%)  t = %.6g  dt = %.3g  Newton %d  CG %ld  ETA %.1f s%s",
              inPlace ? "\r" : "", step, 100.0 * done, record.time, record.dt,
              record.newton.iterations(), linear, eta, inPlace ? "\033[K" : "\n");
  progressLineOpen_ = inPlace;
  if (inPlace && last) endProgressLine();
  std::fflush(stdout);
}

void RunOutput::endProgressLine() {
  if (!progressLineOpen_) return;
  std::printf("\n");
  std::fflush(stdout);
  progressLineOpen_ = false;
}

bool RunOutput::wantsFrame(const State& state) const {
  if (vtkEvery_ <= 0) return false;
  if (framePeriod_ <= 0) return state.step % vtkEvery_ == 0;
  const double frames = state.time / framePeriod_;
  return std::abs(frames - std::round(frames)) <= 1e-9 * std::max(1.0, frames);
}

namespace {

/// Rank 0's part of one streamed array: `begin` before its first values and `end` after its
/// last, so that every call on the writer runs where RootStream catches what it throws.
template <class T>
auto intoFrame(output::VtuWriter* vtu, std::int64_t size, int width,
               const std::function<void()>& begin, const std::function<void()>& end = {}) {
  return [=](std::int64_t first, const std::vector<T>& values) {
    if (!vtu) return;
    if (first == 0) begin();
    vtu->put(values.data(), values.size());
    if (first + static_cast<std::int64_t>(values.size()) / width == size) {
      vtu->endArray();
      if (end) end();
    }
  };
}

}  // namespace

void RunOutput::frame(const State& state, const Vector& force) {
  const auto& info = network_->info();
  const Frames& data = *frames_;
  data.overlap->doImport(*state.positions, *network_->overlapImport(), Tpetra::INSERT);
  const auto x = data.overlap->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto u = state.velocities->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto f = force.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto& ends = network_->linkNodesHost();
  const auto& overlapNodes = network_->overlapNodes();
  const fs::path base = fs::path(directory_) / params_.get<std::string>("VTK Name");
  char number[32];
  std::snprintf(number, sizeof number, "_%06ld.vtu", state.step);
  // The .pvd names its frames relative to its own folder.
  const std::string name = base.filename().string() + number;
  writeFileOnRoot(comm(), (base.parent_path() / name).string(), [&](std::ostream* out) {
    std::unique_ptr<output::VtuWriter> vtu;
    if (out)
      vtu = std::make_unique<output::VtuWriter>(*out, info.numNodes, info.numLinks, state.time);
    output::VtuWriter* const w = vtu.get();
    const auto nodeField = [&](const std::string& field, int width, const auto& local) {
      nodes_.gather<double>(width, local, intoFrame<double>(w, info.numNodes, width, [=] {
                              w->beginNodeField(field, width);
                            }));
    };
    nodeField("velocity", 3, nodeTriples(u));
    nodeField("force", 3, nodeTriples(f));
    nodeField("mass", 1, [&](std::size_t k, double* v) { *v = data.masses[k]; });
    nodeField("pinned", 1, [&](std::size_t k, double* v) { *v = data.pinned[k]; });
    if (!info.structures.empty())
      nodeField("structure", 1, [&](std::size_t k, double* v) {
        // Its structure's index in Network::structures, so that ParaView can colour or
        // threshold by it; -1 for a massive point.
        const auto node = overlapNodes[k];
        const auto it =
            std::upper_bound(info.structures.begin(), info.structures.end(), node,
                             [](std::int64_t g, const Structure& s) { return g < s.firstNode; });
        const auto s = it - info.structures.begin() - 1;
        *v = node < info.numStructureNodes() ? static_cast<double>(s) : -1.0;
      });
    // Per link: its tension and strain from the positions of its ends.
    const auto linkField = [&](const std::string& field, bool tension) {
      data.stream.gather<double>(
          1,
          [&](std::size_t a, double* v) {
            const auto l = data.links[a];
            const auto i = ends[2 * l], j = ends[2 * l + 1];
            const double d[3] = {x(3 * j, 0) - x(3 * i, 0), x(3 * j + 1, 0) - x(3 * i + 1, 0),
                                 x(3 * j + 2, 0) - x(3 * i + 2, 0)};
            const double R0 = data.restLength[a];
            *v = tension  ? SpringLaw::tension(d, data.stiffness[a], R0)
                 : R0 > 0 ? (std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - R0) / R0
                          : 0.0;
          },
          intoFrame<double>(w, info.numLinks, 1, [=] { w->beginLinkField(field, 1); }));
    };
    linkField("tension", true);
    linkField("strain", false);
    const auto ownedPositions = state.positions->getLocalViewHost(Tpetra::Access::ReadOnly);
    nodes_.gather<double>(3, nodeTriples(ownedPositions),
                          intoFrame<double>(w, info.numNodes, 3, [=] { w->beginPoints(); }));
    data.stream.gather<std::int64_t>(
        2,
        [&](std::size_t a, std::int64_t* v) {
          const auto l = data.links[a];
          v[0] = overlapNodes[ends[2 * l]];
          v[1] = overlapNodes[ends[2 * l + 1]];
        },
        intoFrame<std::int64_t>(
            w, info.numLinks, 2, [=] { w->beginLinks(); }, [=] { w->finish(); }));
  });
  writeOnRoot(comm(), [&] {
    series_->add(state.time, name);
    series_->write();
  });
}

void RunOutput::resume(const State& state) {
  resumedStep_ = state.step;
  writeOnRoot(comm(), [&] {
    if (series_) series_->resume(state.time);
  });
}

void RunOutput::finalState(const State& state) {
  if (!path("Positions File").empty()) writeNodeTriples(path("Positions File"), *state.positions);
  if (!path("Velocities File").empty())
    writeNodeTriples(path("Velocities File"), *state.velocities);
  // Massive points are made again from the structure by the next run's scene, so writing
  // them too would double them.
  if (!path("Final Vertex File").empty())
    writeNodeTriples(path("Final Vertex File"), *state.positions, true,
                     network_->info().numStructureNodes());
}

void RunOutput::summary(const RunSummary& s) const {
  if (path("Summary File").empty()) return;
  writeOnRoot(comm(), [&] { writeSummary(s); });
}

void RunOutput::writeSummary(const RunSummary& s) const {
  output::writeFileAtomically(path("Summary File"), [&](std::ostream& out) {
    output::JsonWriter json(out);
    json.beginObject();
    json.field("hooke_version", std::string(version()));
    json.field("git_revision", std::string(gitRevision()));
    json.field("scene", s.scene);
    json.field("command_line", s.commandLine);
    json.field("status", s.status);
    if (!s.failure.empty()) json.field("failure", s.failure);
    if (!s.stopReason.empty()) json.field("stop_reason", s.stopReason);
    json.array("warnings", s.warnings);
    json.array("input_warnings", s.inputWarnings);
    json.field("method", s.method);
    json.field("ranks", s.ranks).field("threads", s.threads);
    json.field("execution_space", s.executionSpace);
    json.field("nodes", s.nodes).field("links", s.links);
    if (const auto& structures = network_->info().structures; !structures.empty()) {
      json.key("structures").beginArray();
      for (const auto& structure : structures)
        json.beginObject()
            .field("name", structure.name)
            .field("first_node", structure.firstNode)
            .field("nodes", structure.numNodes)
            .endObject();
      json.endArray();
    }
    json.key("partition").beginObject();
    json.field("method", s.partition.method).field("renumbered", s.partition.renumbered);
    json.field("cut_links", s.partition.cutLinks);
    json.key("ranks").beginArray();
    for (const auto& [nodes, ghosts, cut] : s.partition.ranks)
      json.beginObject()
          .field("nodes", nodes)
          .field("ghosts", ghosts)
          .field("cut_links", cut)
          .endObject();
    json.endArray().endObject();
    json.key("effects").beginArray();
    for (const auto& effect : s.effects) {
      json.beginObject().field("name", effect.name).field("evaluations", effect.evaluations);
      json.field("seconds", effect.seconds).endObject();
    }
    json.endArray();
    json.field("pinned_nodes", s.pinned);
    json.field("setup_seconds", s.setupSeconds);
    if (s.stabilityLimit > 0 && std::isfinite(s.stabilityLimit))
      json.field("stability_limit", s.stabilityLimit);
    if (!s.solverChoice.preconditioner.empty()) {
      const auto& c = s.solverChoice;
      json.key("linear_solver_choice").beginObject();
      json.field("preconditioner", c.preconditioner).field("reason", c.reason);
      if (c.stepRatio > 0) json.field("step_over_explicit_limit", c.stepRatio);
      json.field("extent_in_links", c.extent).endObject();
    }
    if (!s.newtonMatrix.empty()) json.field("newton_matrix", s.newtonMatrix);
    if (s.restartStep >= 0) json.field("restarted_from_step", s.restartStep);
    json.key("initial");
    writeInvariants(json, s.initial);
    if (s.parameters) {
      json.key("parameters");
      writeParameters(json, *s.parameters);
    }

    json.key("steps").beginArray();
    {
      std::ifstream records(stepsPath_);
      for (std::string line; std::getline(records, line);)
        if (!line.empty()) json.raw(line);
    }
    json.endArray();
    json.key("totals").beginObject();
    const auto& t = s.totals;
    json.field("steps", t.steps);
    json.field("newton_iterations", t.newton);
    json.field("linear_iterations", t.linear);
    if (s.preconditionerBuilds >= 0) json.field("preconditioner_builds", s.preconditionerBuilds);
    json.key("wall_seconds").beginObject();
    json.field("setup", s.setupSeconds).field("assembly", t.assemblySeconds);
    json.field("linear_solve", t.linearSolveSeconds);
    json.field("rest", t.stepSeconds - t.assemblySeconds - t.linearSolveSeconds);
    json.field("steps", t.stepSeconds).endObject();
    json.endObject();
    json.endObject();
    out << '\n';
  });
}

}  // namespace hooke
