#include "hooke/output/run_checkpoint.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/output/checkpoint.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <filesystem>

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
  CheckpointData data;
  data.fingerprint = network.fingerprint;
  data.step = state.step;
  data.time = state.time;
  data.nodes = network.numNodes;
  data.historyDt = integrator.historyDt();
  data.controllerDt = controller ? controller->proposed() : 0.0;
  data.vectors.push_back(output.gather(*state.positions));
  data.vectors.push_back(output.gather(*state.velocities));
  for (const auto& v : integrator.history()) data.vectors.push_back(output.gather(*v));
  output.checkpoint(file_, data);
}

void RunCheckpoints::read(const std::string& path, const RunOutput& output,
                          const NetworkInfo& network, State& state, Integrator& integrator,
                          StepController* controller) const {
  const auto& comm = *state.positions->getMap()->getComm();
  CheckpointData data;
  onRootOrThrow(comm, [&] {
    data = readCheckpoint(path, network);
    const size_t expected = 2 + integrator.history().size();
    if (data.vectors.size() != expected)
      throw InputError::at(path, 0,
                           "the checkpoint was written by another integrator (" +
                               std::to_string(data.vectors.size()) + " vectors, " +
                               integrator.name() + " needs " + std::to_string(expected) + ")");
  });
  long long step = data.step;
  Teuchos::broadcast(comm, 0, &step);
  Teuchos::broadcast(comm, 0, &data.time);
  Teuchos::broadcast(comm, 0, &data.historyDt);
  Teuchos::broadcast(comm, 0, &data.controllerDt);
  const auto history = integrator.history();
  std::vector<Teuchos::RCP<Vector>> targets = {state.positions, state.velocities};
  targets.insert(targets.end(), history.begin(), history.end());
  for (size_t v = 0; v < targets.size(); ++v)
    output.scatter(comm.getRank() == 0 ? data.vectors[v] : std::vector<double>(), *targets[v]);
  state.step = static_cast<long>(step);
  state.time = data.time;
  integrator.setHistoryDt(data.historyDt);
  if (controller && data.controllerDt > 0) controller->setProposed(data.controllerDt);
}

}  // namespace hooke
