#include "hooke/output/checkpoint.hpp"

#include "hooke/core/error.hpp"
#include "hooke/core/hash.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/network/network.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace hooke {

namespace {

constexpr char kMagic[8] = {'H', 'O', 'O', 'K', 'E', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 2;

/// The header's fields after the magic and the version, in the file's order, for both ways.
template <class Io, class Header>
void headerFields(Io&& io, Header& header) {
  io(&header.fingerprint, sizeof header.fingerprint);
  io(&header.step, sizeof header.step);
  io(&header.time, sizeof header.time);
  io(&header.nodes, sizeof header.nodes);
  io(&header.vectors, sizeof header.vectors);
  io(&header.historyDt, sizeof header.historyDt);
  io(&header.controllerDt, sizeof header.controllerDt);
}

}  // namespace

CheckpointWriter::CheckpointWriter(std::ostream& out, const CheckpointHeader& header)
    : out_(out), hash_(kFnvOffset) {
  write(kMagic, sizeof kMagic);
  write(&kVersion, sizeof kVersion);
  headerFields([this](const void* field, std::size_t size) { write(field, size); }, header);
  expected_ = std::uint64_t{header.vectors} * 3 * static_cast<std::uint64_t>(header.nodes);
}

void CheckpointWriter::write(const void* bytes, std::size_t size) {
  hash_ = fnv1a(static_cast<const char*>(bytes), size, hash_);
  out_.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
}

void CheckpointWriter::put(const double* values, std::size_t count) {
  if (given_ + count > expected_)
    throw std::logic_error("CheckpointWriter: values beyond its size");
  write(values, count * sizeof(double));
  given_ += count;
}

void CheckpointWriter::finish() {
  if (given_ != expected_)
    throw std::logic_error("CheckpointWriter: " + std::to_string(given_) + " of " +
                           std::to_string(expected_) + " values");
  const std::uint64_t checksum = hash_;
  out_.write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
}

CheckpointReader::CheckpointReader(const std::string& path, const NetworkInfo& network)
    : path_(path), in_(io::openRegularFile(path)) {
  in_.seekg(0, std::ios::end);
  const auto bytes = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  const auto fail = [&](const std::string& why) { return InputError::at(path_, 0, why); };
  const auto truncated = [&] {
    return fail("truncated checkpoint (" + std::to_string(bytes) + " bytes)");
  };
  char magic[8];
  if (bytes < sizeof magic) throw truncated();
  read(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw fail("not a Hooke checkpoint");
  constexpr std::uint64_t kHeaderBytes = sizeof kMagic + sizeof kVersion + 8 * 6 + 4;
  if (bytes < kHeaderBytes) throw truncated();
  std::uint32_t version = 0;
  read(&version, sizeof version);
  if (version != kVersion)
    throw fail("checkpoint version " + std::to_string(version) + "; this Hooke reads version " +
               std::to_string(kVersion));
  headerFields([this](void* field, std::size_t size) { read(field, size); }, header_);
  if (header_.nodes < 0 || header_.vectors > 16) throw fail("corrupt checkpoint header");
  // Before any value is read: a flipped bit in the node count must not ask for gigabytes.
  left_ = std::uint64_t{header_.vectors} * 3 * static_cast<std::uint64_t>(header_.nodes);
  const std::uint64_t payload = bytes - kHeaderBytes;
  if (payload < sizeof(std::uint64_t) || (payload - sizeof(std::uint64_t)) / sizeof(double) < left_)
    throw fail("truncated checkpoint (" + std::to_string(bytes) +
               " bytes), or a corrupt header: it announces " + std::to_string(header_.nodes) +
               " nodes");
  if (!std::isfinite(header_.time) || !std::isfinite(header_.historyDt) || header_.historyDt < 0 ||
      !std::isfinite(header_.controllerDt) || header_.controllerDt < 0 || header_.step < 0)
    throw fail("corrupt checkpoint: step " + std::to_string(header_.step) + ", time " +
               std::to_string(header_.time) + ", history dt " + std::to_string(header_.historyDt) +
               ", controller dt " + std::to_string(header_.controllerDt));
  // The checksum, which follows the values, before anything is believed of them: a bit flipped
  // anywhere is reported as corruption, not as whatever the flipped value would mean. A first
  // pass, so that the values can then be read a chunk at a time.
  {
    const std::uint64_t checked = kHeaderBytes + left_ * sizeof(double);
    std::vector<char> block(std::size_t{1} << 20);
    std::uint64_t expected = kFnvOffset;
    in_.seekg(0);
    for (std::uint64_t at = 0; at < checked;) {
      const auto size =
          static_cast<std::size_t>(std::min<std::uint64_t>(block.size(), checked - at));
      read(block.data(), size);
      expected = fnv1a(block.data(), size, expected);
      at += size;
    }
    std::uint64_t checksum = 0;
    read(&checksum, sizeof checksum);
    if (checksum != expected) throw fail("checksum mismatch: the checkpoint is corrupt");
    in_.seekg(static_cast<std::streamoff>(kHeaderBytes));
  }
  // A whole checkpoint with more after it was not written by Hooke as it is.
  if (payload - sizeof(std::uint64_t) > left_ * sizeof(double))
    throw fail("trailing data after the checkpoint");
  if (header_.nodes != network.numNodes || header_.fingerprint != network.fingerprint)
    throw fail("the checkpoint belongs to another network (" + std::to_string(header_.nodes) +
               " nodes; this scene has " + std::to_string(network.numNodes) +
               "; or its links, stiffnesses, rest lengths, masses or Scene/Dimension differ)");
}

void CheckpointReader::read(void* bytes, std::size_t size) {
  in_.read(static_cast<char*>(bytes), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in_.gcount()) != size)
    throw InputError::at(path_, 0, "cannot read the checkpoint: it was cut short as it was read");
}

void CheckpointReader::get(double* values, std::size_t count) {
  if (count > left_) throw std::logic_error("CheckpointReader: values beyond its size");
  read(values, count * sizeof(double));
  left_ -= count;
}

void CheckpointReader::finish() const {
  if (left_ != 0) throw std::logic_error("CheckpointReader: values left unread");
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
