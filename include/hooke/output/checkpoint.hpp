#pragma once
// Checkpoints: everything needed to continue a run, in one versioned binary file with a
// checksum, written atomically (temporary name, then rename).
//
// Format (little-endian): "HOOKECKP", uint32 version (2), uint64 network fingerprint, int64
// step, double time, int64 node count, uint32 number of vectors V, double history dt, double
// controller dt (the adaptive step controller's next step; 0 for fixed steps), then V
// vectors of 3 * nodes doubles (positions, velocities, then the integrator's history), then the
// FNV-1a 64-bit checksum of every byte before it.

#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hooke {

/// The `Checkpoint` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validCheckpointParameters();

struct NetworkInfo;

struct CheckpointData {
  /// of the network (Network::fingerprint)
  std::uint64_t fingerprint = 0;
  long step = 0;
  double time = 0;
  std::int64_t nodes = 0;
  double historyDt = 0;
  double controllerDt = 0;  ///< the adaptive controller's next step; 0: fixed steps
  std::vector<std::vector<double>> vectors;  ///< positions, velocities, integrator history
};

void writeCheckpoint(const std::string& path, const CheckpointData& data);
/// Throws InputError naming the file when it is truncated, corrupt, of another version, or
/// does not belong to `network`.
CheckpointData readCheckpoint(const std::string& path, const NetworkInfo& network);

}  // namespace hooke
