#pragma once
// Which rank owns which node, and in which order each rank keeps its own nodes.
//
// A network's node numbers need not follow its geometry (IBAMR files, meshes and random networks
// come in any order). Split into blocks of node index, such a network leaves every rank
// ghosting almost every node, and a rank's own nodes, stored in that order, reach all over memory
// for their neighbours. The scene's `Distribution` list chooses a partition by the network's
// shape (Zoltan2: multi-jagged cuts of the coordinates, or Scotch on the link graph) and a
// renumbering of each rank's nodes (reverse Cuthill-McKee, or a Hilbert curve). Neither changes
// what is solved: node numbers stay the user's (they are the Tpetra global indices), and
// outputs are gathered in their order.

#include "hooke/core/tpetra.hpp"
#include "hooke/network/network_block.hpp"
#include "hooke/network/network_part.hpp"

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include <string>
#include <vector>

namespace hooke {

struct NodePartition {
  /// This rank's nodes (global indices) in the order it keeps them.
  std::vector<GlobalOrdinal> owned;
  /// "Blocks", "Coordinates" or "Graph": the partition chosen (Automatic resolved).
  std::string method = "Blocks";
  bool renumbered = false;
  /// Links whose two ends have different owners.
  long long cutLinks = 0;
};

/// The `Distribution` list: Partition, Renumber, Imbalance Tolerance.
Teuchos::RCP<const Teuchos::ParameterList> validDistributionParameters();

/// Which rank owns each node, and how that was decided, as each rank knows it of its block.
struct NodeOwners {
  /// The owner of each node of this rank's block, in order.
  std::vector<int> owner;
  /// The owners of the two ends of each link of this rank's block.
  std::vector<int> endOwner;
  /// "Blocks", "Coordinates" or "Graph" (Automatic resolved), on every rank.
  std::string method = "Blocks";
  /// Links whose two ends have different owners, on every rank.
  long long cutLinks = 0;
};

/// Collective. `block`: this rank's block of the network; `info` the whole's description;
/// `distribution`: a validated Distribution list (an empty list means the defaults).
NodeOwners assignOwners(const NetworkBlock& block, const NetworkInfo& info,
                        const Teuchos::ParameterList& distribution,
                        const Teuchos::RCP<const Comm>& comm);

/// Collective: the order in which this rank keeps the nodes of its part (dealBlocks's, from
/// `owners`), as `distribution`'s Renumber says.
NodePartition orderPart(const NetworkPart& part, const NetworkInfo& info, const NodeOwners& owners,
                        const Teuchos::ParameterList& distribution,
                        const Teuchos::RCP<const Comm>& comm);

}  // namespace hooke
