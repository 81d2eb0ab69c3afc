#pragma once
// A network as it arrives, before it is partitioned: every rank holds one contiguous block of
// its nodes and one of its links, in the input's order (rank p of P holds nodes blockStart(n, P,
// p) to blockStart(n, P, p + 1) - 1, and the links likewise), and every rank knows the sizes
// and shape of the whole. Rank 0 cuts its whole network into blocks (scatterBlocks), or each
// rank builds its own (a generator, io/generators.hpp), so no rank need hold the whole.
// What is computed from the whole (NetworkInfo) is computed from the blocks, bit for bit.

#include "hooke/network/network.hpp"

#include <Teuchos_Comm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hooke {

struct NetworkBlock {
  /// The whole's sizes, dimension, massive points, structures and named groups, as on every
  /// rank; its scales and fingerprint are describe()'s.
  NetworkInfo whole;
  std::int64_t firstNode = 0, firstLink = 0;
  /// As Network's, for this block's nodes and links; linkNodes are global node indices.
  std::vector<double> positions, velocities, masses;
  std::vector<std::int64_t> linkNodes;
  std::vector<double> stiffness, restLength;

  std::int64_t numNodes() const { return static_cast<std::int64_t>(masses.size()); }
  std::int64_t numLinks() const { return static_cast<std::int64_t>(stiffness.size()); }
};

/// Moves the block's arrays into `to` (a Network, or a rank's part: arrays of the same names).
template <class Arrays>
void moveArrays(NetworkBlock&& block, Arrays& to) {
  to.positions = std::move(block.positions);
  to.velocities = std::move(block.velocities);
  to.masses = std::move(block.masses);
  to.linkNodes = std::move(block.linkNodes);
  to.stiffness = std::move(block.stiffness);
  to.restLength = std::move(block.restLength);
}

/// The first of `count` items that rank `rank` of `ranks` holds: count / ranks a rank, one
/// more for each of the first count % ranks ranks (Tpetra's uniform map).
std::int64_t blockStart(std::int64_t count, int ranks, int rank);
/// The rank whose block holds `item`.
int blockHolder(std::int64_t item, std::int64_t count, int ranks);

/// The sizes, dimension, massive points, structures and groups of `global`: what a block
/// carries of the whole.
NetworkInfo shapeOf(const Network& global);

/// Collective: the links each rank found, numbered in the order of the ranks (each rank's in
/// its order), dealt to the blocks of the links: sets block.whole.numLinks and block.firstLink
/// and returns this rank's block of them. A link is its two nodes and a value, as doubles (node
/// indices are exact in a double up to 2^53), so that it travels in one piece.
std::vector<std::array<double, 3>> dealToLinkBlocks(std::vector<std::array<double, 3>> links,
                                                    NetworkBlock& block,
                                                    const Teuchos::Comm<int>& comm);

/// Collective: rank 0's `info` to every rank.
void broadcastInfo(NetworkInfo& info, const Teuchos::Comm<int>& comm);

/// Collective: the blocks of rank 0's `global` (the others' is not read), each rank sent its
/// own, a message at a time.
NetworkBlock scatterBlocks(const Network& global, const Teuchos::Comm<int>& comm);
/// The same, letting `global` go: rank 0 keeps its block in the network's own arrays.
NetworkBlock scatterBlocks(Network&& global, const Teuchos::Comm<int>& comm);

/// Collective: throws InputError (naming `origin`) on every rank if a value of any rank's block
/// breaks Network::check's rules (not finite, a mass not positive, a link end out of range or
/// a link to itself, a negative stiffness or rest length); the lowest such rank's first.
void checkBlock(const NetworkBlock& block, const std::string& origin,
                const Teuchos::Comm<int>& comm);

/// Collective: the description of the whole network (bit for bit describe(Network)'s), from the
/// blocks: bounds by reductions, the median link length by a radix selection over the ranks'
/// lengths, the fingerprint hashed block after block.
NetworkInfo describe(const NetworkBlock& block, const Teuchos::Comm<int>& comm);

/// One per-node array of the blocks (`width` values a node of each rank's block, in order) at
/// the nodes a rank asks for: its own block's read in place, the others' fetched from their
/// holders once each, however often they are asked for (one exchange there and back).
template <class T>
class NodeLookup {
 public:
  /// Collective. `nodes`: global indices, in any order, repeats allowed; `values` is read
  /// until the lookup is gone.
  NodeLookup(const Teuchos::Comm<int>& comm, const NetworkBlock& block,
             const std::vector<std::int64_t>& nodes, const std::vector<T>& values, int width);

  /// The `width` values of `node`, one of those asked for.
  const T* operator()(std::int64_t node) const;

 private:
  std::int64_t first_, count_;
  const std::vector<T>& values_;
  int width_;
  std::vector<std::int64_t> remote_;  ///< the other blocks' nodes asked for, increasing
  std::vector<T> fetched_;            ///< their values, in that order
};

}  // namespace hooke
