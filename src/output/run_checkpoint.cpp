#include "hooke/output/run_checkpoint.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/output/checkpoint.hpp"
#include "hooke/output/root_file.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <filesystem>
#include <memory>

namespace hooke {

RunCheckpoints::RunCheckpoints(const Teuchos::ParameterList& params) {
  const auto& checkpoints = params.sublist("Checkpoint");
  every_ = checkpoints.get<int>("Every");
  everySeconds_ = checkpoints.get<double>("Every Seconds");
  atEnd_ = checkpoints.get<bool>("At End");
  file_ = (std::filesystem::path(params.sublist("Output").get<std::string>("Directory")) /
           checkpoints.get<std::string>("File"))
              .string();
}

bool RunCheckpoints::dueAfter(long step, double secondsSinceLast,
                              const Teuchos::Comm<int>& comm) const {
  int byTime = everySeconds_ > 0 && secondsSinceLast >= everySeconds_;
  Teuchos::broadcast(comm, 0, &byTime);
  return byTime || (every_ > 0 && step % every_ == 0);
}

void RunCheckpoints::write(const RunOutput& output, const NetworkInfo& network, const State& state,
                           const Integrator& integrator, const StepController* controller) {
  lastStep_ = state.step;
  std::vector<const Vector*> vectors = {state.positions.get(), state.velocities.get()};
  for (const auto& v : integrator.history()) vectors.push_back(v.get());
  CheckpointHeader header;
  header.fingerprint = network.fingerprint;
  header.step = state.step;
  header.time = state.time;
  header.nodes = network.numNodes;
  header.vectors = static_cast<std::uint32_t>(vectors.size());
  header.historyDt = integrator.historyDt();
  header.controllerDt = controller ? controller->proposed() : 0.0;
  const auto& comm = *state.positions->getMap()->getComm();
  writeFileOnRoot(comm, file_, [&](std::ostream* out) {
    std::unique_ptr<CheckpointWriter> writer;
    if (out) writer = std::make_unique<CheckpointWriter>(*out, header);
    for (std::size_t v = 0; v < vectors.size(); ++v)
      output.gather(*vectors[v], [&](std::int64_t first, const std::vector<double>& values) {
        if (!writer) return;
        writer->put(values.data(), values.size());
        if (v + 1 == vectors.size() &&
            first + static_cast<std::int64_t>(values.size() / 3) == network.numNodes)
          writer->finish();
      });
  });
}

void RunCheckpoints::read(const std::string& path, const RunOutput& output,
                          const NetworkInfo& network, State& state, Integrator& integrator,
                          StepController* controller) const {
  const auto& comm = *state.positions->getMap()->getComm();
  const auto history = integrator.history();
  std::unique_ptr<CheckpointReader> reader;
  CheckpointHeader header;
  onRootOrThrow(comm, [&] {
    reader = std::make_unique<CheckpointReader>(path, network);
    header = reader->header();
    const size_t expected = 2 + history.size();
    if (header.vectors != expected)
      throw InputError::at(path, 0,
                           "the checkpoint was written by another integrator (" +
                               std::to_string(header.vectors) + " vectors, " + integrator.name() +
                               " needs " + std::to_string(expected) + ")");
  });
  long long step = header.step;
  Teuchos::broadcast(comm, 0, &step);
  Teuchos::broadcast(comm, 0, &header.time);
  Teuchos::broadcast(comm, 0, &header.historyDt);
  Teuchos::broadcast(comm, 0, &header.controllerDt);
  std::vector<Teuchos::RCP<Vector>> targets = {state.positions, state.velocities};
  targets.insert(targets.end(), history.begin(), history.end());
  // The values are in place before the checksum is known; a corrupt file fails the restart
  // before any step is taken from them.
  for (const auto& target : targets)
    output.scatter(*target, [&](std::int64_t, std::vector<double>& values) {
      reader->get(values.data(), values.size());
    });
  onRootOrThrow(comm, [&] { reader->finish(); });
  state.step = static_cast<long>(step);
  state.time = header.time;
  integrator.setHistoryDt(header.historyDt);
  if (controller && header.controllerDt > 0) controller->setProposed(header.controllerDt);
}

}  // namespace hooke
