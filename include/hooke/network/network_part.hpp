#pragma once
// How the network reaches the ranks that own its nodes: from the blocks the ranks hold
// (network_block.hpp), each node goes to its owner and each link to the owners of its ends,
// in one exchange between all ranks.

#include "hooke/core/tpetra.hpp"
#include "hooke/network/network_block.hpp"
#include "hooke/network/stencil.hpp"

#include <Teuchos_Comm.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hooke {

/// The nodes one rank owns and the links that touch them, in increasing global order.
struct NetworkPart {
  std::vector<GlobalOrdinal> nodes;
  /// 3 values a node (positions, velocities) and one (masses), in the order of `nodes`.
  std::vector<double> positions, velocities, masses;
  /// The global indices of the links, their two ends (global nodes), stiffnesses and rest
  /// lengths.
  std::vector<std::int64_t> links, linkNodes;
  std::vector<double> stiffness, restLength;

  /// The place of a node in `nodes`, or -1 if it is not there, in constant time; index() must
  /// have run since `nodes` was filled (dealBlocks's parts come indexed).
  std::int64_t place(GlobalOrdinal node) const;
  /// Makes place() a subtraction when `nodes` is one run of numbers (blocks), else a lookup.
  void index();

 private:
  bool indexed_ = false;
  std::unordered_map<GlobalOrdinal, std::int64_t> places_;  ///< empty for one run of numbers
};

struct NodeOwners;

/// Collective: this rank's part, gathered from every rank's `block` (let go as it is sent), as
/// `owners` (assignOwners on the same blocks) says.
NetworkPart dealBlocks(NetworkBlock&& block, const NodeOwners& owners, const Comm& comm);

/// Collective: the groups of an effect's stencil that touch the nodes this rank is to own, in
/// increasing order, from every rank's `share` (let go as it is sent; shares in rank order),
/// as `owners` (assignOwners on the blocks `block`) says.
Stencil dealStencil(Stencil&& share, const NetworkBlock& block, const NodeOwners& owners,
                    const Comm& comm);

}  // namespace hooke
