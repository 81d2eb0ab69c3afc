#include "hooke/output/checkpoint.hpp"

#include "hooke/core/error.hpp"
#include "hooke/core/hash.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/network/network.hpp"
#include "hooke/output/atomic_file.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace hooke {

namespace {

constexpr char kMagic[8] = {'H', 'O', 'O', 'K', 'E', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 2;

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace

void writeCheckpoint(const std::string& path, const CheckpointData& data) {
  std::string bytes(kMagic, sizeof kMagic);
  put(bytes, kVersion);
  put(bytes, data.fingerprint);
  put(bytes, static_cast<std::int64_t>(data.step));
  put(bytes, data.time);
  put(bytes, data.nodes);
  put(bytes, static_cast<std::uint32_t>(data.vectors.size()));
  put(bytes, data.historyDt);
  put(bytes, data.controllerDt);
  for (const auto& v : data.vectors)
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * 8);
  put(bytes, fnv1a(bytes.data(), bytes.size()));
  output::writeFileAtomically(path,
                              [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); });
}

CheckpointData readCheckpoint(const std::string& path, const NetworkInfo& network) {
  std::ifstream in = io::openRegularFile(path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](const std::string& why) { return InputError::at(path, 0, why); };
  size_t at = 0;
  const auto take = [&](void* target, size_t size) {
    if (at + size > bytes.size())
      throw fail("truncated checkpoint (" + std::to_string(bytes.size()) + " bytes)");
    std::memcpy(target, bytes.data() + at, size);
    at += size;
  };
  char magic[8];
  take(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw fail("not a Hooke checkpoint");
  std::uint32_t version = 0;
  take(&version, sizeof version);
  if (version != kVersion)
    throw fail("checkpoint version " + std::to_string(version) + "; this Hooke reads version " +
               std::to_string(kVersion));
  CheckpointData data;
  std::int64_t step = 0;
  std::uint32_t count = 0;
  take(&data.fingerprint, sizeof data.fingerprint);
  take(&step, sizeof step);
  take(&data.time, sizeof data.time);
  take(&data.nodes, sizeof data.nodes);
  take(&count, sizeof count);
  take(&data.historyDt, sizeof data.historyDt);
  take(&data.controllerDt, sizeof data.controllerDt);
  data.step = static_cast<long>(step);
  if (data.nodes < 0 || count > 16) throw fail("corrupt checkpoint header");
  // Before allocating: a flipped bit in the node count must not ask for gigabytes.
  const std::size_t payload = static_cast<std::size_t>(count) * 3 * sizeof(double);
  if (data.nodes > 0 && (bytes.size() - at) / payload < static_cast<std::size_t>(data.nodes))
    throw fail("truncated checkpoint (" + std::to_string(bytes.size()) +
               " bytes), or a corrupt header: it announces " + std::to_string(data.nodes) +
               " nodes");
  if (!std::isfinite(data.time) || !std::isfinite(data.historyDt) || data.historyDt < 0 ||
      !std::isfinite(data.controllerDt) || data.controllerDt < 0 || data.step < 0)
    throw fail("corrupt checkpoint: step " + std::to_string(data.step) + ", time " +
               std::to_string(data.time) + ", history dt " + std::to_string(data.historyDt) +
               ", controller dt " + std::to_string(data.controllerDt));
  data.vectors.assign(count, std::vector<double>(3 * static_cast<size_t>(data.nodes)));
  for (auto& v : data.vectors) take(v.data(), v.size() * sizeof(double));
  const std::uint64_t expected = fnv1a(bytes.data(), at);
  std::uint64_t checksum = 0;
  take(&checksum, sizeof checksum);
  if (checksum != expected) throw fail("checksum mismatch: the checkpoint is corrupt");
  if (at != bytes.size()) throw fail("trailing data after the checkpoint");
  if (data.nodes != network.numNodes || data.fingerprint != network.fingerprint)
    throw fail("the checkpoint belongs to another network (" + std::to_string(data.nodes) +
               " nodes; this scene has " + std::to_string(network.numNodes) +
               "; or its links, stiffnesses, rest lengths, masses or Scene/Dimension differ)");
  return data;
}

Teuchos::RCP<const Teuchos::ParameterList> validCheckpointParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Checkpoint"));
  const auto count = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>());
  count->setMin(0);
  valid->set("Every", 0, "Write a checkpoint every this many steps; 0: not by step count", count);
  const auto seconds = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  seconds->setMin(0.0);
  valid->set("Every Seconds", 0.0,
             "Write a checkpoint when this much wall time has passed since the last; 0: not by "
             "time",
             seconds);
  valid->set("At End", true,
             "Write a checkpoint when the run completes, so that it can be continued past its "
             "end: --restart it with more Number of Steps or a later End Time",
             Teuchos::rcp(new Teuchos::BoolParameterEntryValidator()));
  valid->set("File", "checkpoint.hkp",
             "The checkpoint, in Output/Directory; each one replaces the last, atomically. "
             "Continue with hooke scene.xml --restart <it>",
             Teuchos::rcp(new Teuchos::FileNameValidator(false)));
  return valid;
}

}  // namespace hooke
