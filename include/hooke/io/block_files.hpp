#pragma once
// IBAMR's vertex and spring files, and Hooke's mass and velocity files, read into blocks
// (network/network_block.hpp), so that no rank holds the whole network: rank 0 reads each file
// a chunk of records at a time and sends every rank the records of its block
// (core/root_stream.hpp). A repeated spring (IBAMR keeps the first spring of a node pair) is
// found by the holder of its lower node's block, to which every spring is sent; the springs
// kept are numbered in file order and dealt out in blocks again.
// Several structures' blocks, each read by itself, are joined into the network's (joinBlocks).
// The effects' files of node records reach the owners of their nodes the same way
// (OwnedRecords), and so do massive points the holders of their nodes' blocks. Blocks, errors
// and rank 0's warnings (their text and order) are those of readVertexFile, readSpringFile,
// readMassFile, readVelocityFile, readMassivePointFile, readAnchors, readPointLoads and
// readTargets on the whole files.

#include "hooke/io/network_files.hpp"
#include "hooke/network/network_block.hpp"

#include <Teuchos_Comm.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hooke::io {

/// Collective: this rank's block of the vertex file's nodes (positions, firstNode and
/// whole.numNodes set; velocities and masses left empty). Warnings on rank 0.
NetworkBlock readVertexBlock(const std::string& path, const Teuchos::Comm<int>& comm,
                             Warnings* warnings);

/// Collective: this rank's share of Hooke's mass file (one mass a node of `block`, the file's
/// count block.whole.numNodes) to block.masses, or of its velocity file to block.velocities.
void readMassBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm);
void readVelocityBlock(const std::string& path, NetworkBlock& block,
                       const Teuchos::Comm<int>& comm);

/// Collective: this rank's block of the spring file's springs kept (linkNodes, stiffness,
/// restLength, firstLink and whole.numLinks set in `block`), node indices below
/// block.whole.numNodes. Warnings on rank 0.
void readSpringBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm,
                     Warnings* warnings);

/// Collective: pieces read one after another into blocks of their own (each structure's vertex
/// and spring files, a cross spring file), joined into the blocks of one network. Piece p's
/// nodes (its whole.numNodes, positions.size() / 3 of them on this rank from its firstNode)
/// follow those of the pieces before it, as do its links; its linkNodes already number the
/// joined network's nodes. Carries positions and, with `values`, velocities and masses; sets
/// only the whole's sizes. The pieces are let go as they are sent.
NetworkBlock joinBlocks(std::vector<NetworkBlock>&& pieces, bool values,
                        const Teuchos::Comm<int>& comm);

/// Collective: x y z of each of this rank's `vertices` (indices of the file's records, each
/// once) of a vertex file; `checkCount(count)` runs on every rank once the file's count is known,
/// to throw InputError when it is not the one expected. Warnings on rank 0.
std::vector<double> readVertexRecords(const std::string& path,
                                      const std::vector<std::int64_t>& vertices,
                                      const std::function<void(std::int64_t)>& checkCount,
                                      const Teuchos::Comm<int>& comm, Warnings* warnings);

/// Collective: the damping of each of this rank's `links` (global indices, each once) from
/// Hooke's file of one damping value a link (numLinks of them), read by rank 0 a chunk at a time.
std::vector<double> readLinkDamping(const std::string& path, const std::vector<std::int64_t>& links,
                                    std::int64_t numLinks, const Teuchos::Comm<int>& comm);

/// A rank's block of a file's records: records first, first + 1, ... of the file's count.
struct RecordBlock {
  std::int64_t count = 0, first = 0;
  int width = 0;               ///< values a record, as RecordReader reads them
  std::vector<double> values;  ///< width a record
};

/// Collective: this rank's block of a file of records (beams), read by rank 0 a chunk at a time.
/// Raises rank 0's InputError on every rank; warnings on rank 0.
RecordBlock readRecordBlock(const std::string& path, RecordReader::Kind kind, std::int64_t numNodes,
                            const Teuchos::Comm<int>& comm, Warnings* warnings);

/// Collective: the rank that owns each of `nodes` (a file's own node indices).
using OwnerLookup = std::function<std::vector<int>(const std::vector<std::int64_t>& nodes)>;

/// A file of node records (anchors, point loads, targets) dealt to the owners of their nodes:
/// rank 0 reads it a chunk of records at a time, every rank is sent a block of them, and each
/// record goes on to the owner of its node (`owners`), so that no rank holds the whole file.
class OwnedRecords {
 public:
  /// Collective; raises rank 0's InputError on every rank. Warnings on rank 0.
  OwnedRecords(const std::string& path, RecordReader::Kind kind, std::int64_t numNodes,
               const Teuchos::Comm<int>& comm, const OwnerLookup& owners, Warnings* warnings);
  ~OwnedRecords();

  /// The records in the file.
  std::int64_t count() const { return count_; }
  /// RecordReader::width() values a record.
  int width() const { return width_; }
  /// The records of this rank's nodes, in file order, as RecordReader reads them ...
  const std::vector<double>& values() const { return values_; }
  /// ... and the index of each in the file.
  const std::vector<std::int64_t>& records() const { return records_; }

  /// Collective, once every rank has looked at its records: rank 0 reads what follows them and
  /// gives the file's warnings, in line order, among them the first few of `repeats` (this
  /// rank's, by record) and the number of all ranks' repeats.
  void finish(const std::vector<RecordReader::Repeat>& repeats = {});

 private:
  const Teuchos::Comm<int>& comm_;
  std::unique_ptr<RecordReader> reader_;  ///< on rank 0
  std::int64_t count_ = 0;
  int width_ = 0;
  std::vector<double> values_;
  std::vector<std::int64_t> records_;
};

}  // namespace hooke::io
