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

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace hooke {

/// The `Checkpoint` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validCheckpointParameters();

struct NetworkInfo;

struct CheckpointHeader {
  /// of the network (NetworkInfo::fingerprint)
  std::uint64_t fingerprint = 0;
  std::int64_t step = 0;
  double time = 0;
  std::int64_t nodes = 0;
  std::uint32_t vectors = 0;  ///< positions, velocities, then the integrator's history
  double historyDt = 0;
  double controllerDt = 0;  ///< the adaptive controller's next step; 0: fixed steps
};

/// Writes a checkpoint as its values come (rank 0 gets them a chunk at a time): the header,
/// then every vector's values in order, then the checksum.
class CheckpointWriter {
 public:
  CheckpointWriter(std::ostream& out, const CheckpointHeader& header);
  /// The next values, vector after vector (3 values a node).
  void put(const double* values, std::size_t count);
  /// The checksum; throws std::logic_error unless every vector's values came.
  void finish();

 private:
  void write(const void* bytes, std::size_t size);

  std::ostream& out_;
  std::uint64_t hash_;
  std::uint64_t expected_ = 0, given_ = 0;
};

/// Reads a checkpoint as its values are wanted, so that no more than a chunk of it is held
/// (the checksum is checked by a first pass over the file).
/// Throws InputError naming the file when it is truncated, corrupt, of another version, or
/// does not belong to `network`.
class CheckpointReader {
 public:
  /// Reads and checks the header, against the file's size and `network`, and the checksum of
  /// the whole file.
  CheckpointReader(const std::string& path, const NetworkInfo& network);
  const CheckpointHeader& header() const { return header_; }
  /// The next values, vector after vector.
  void get(double* values, std::size_t count);
  /// Throws std::logic_error unless every value was read.
  void finish() const;

 private:
  void read(void* bytes, std::size_t size);

  std::string path_;
  std::ifstream in_;
  std::uint64_t left_ = 0;  ///< values not read yet
  CheckpointHeader header_;
};

}  // namespace hooke
