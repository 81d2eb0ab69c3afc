#pragma once
// The network as one MPI rank sees it: the nodes it owns, the ghost nodes its links reach, and the
// links it evaluates, with the Tpetra maps that tie them to the global problem.
//
// Partition: each rank owns the nodes a NodePartition (network/partition.hpp) gives it, in the
// order it gives them (contiguous blocks of global index unless the scene's Distribution says
// otherwise). Global indices are the input's node numbers whatever the partition, so outputs are
// gathered in the input's order.
//
// Links: a rank evaluates every link that touches a node it owns ("owner computes"). A link cut
// by the partition is therefore evaluated on both ranks, each writing only its own rows; no
// matrix or residual entries travel between ranks, only ghost positions (one Import per
// evaluation). Local links keep their global order and each node sums its link contributions
// in the order of the incidence (by the other end's global index), the same whatever the rank
// count, so the residual and matrix are bitwise independent of the partition.
//
// Stencils (network/stencil.hpp) follow the same rule: a rank evaluates every group that touches a
// node it owns, and ghosts the group's other nodes, so one ghost layer is always deep enough.

#include "hooke/core/tpetra.hpp"
#include "hooke/network/network.hpp"
#include "hooke/network/partition.hpp"
#include "hooke/network/stencil.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_Import_decl.hpp>
#include <Tpetra_Map_decl.hpp>

#include <cstdint>
#include <vector>

namespace hooke {

class DistributedNetwork {
 public:
  /// Each rank passes its part (network/network_part.hpp: the nodes it owns, in `partition`'s
  /// order there, and the links touching them), the whole network's description and its share
  /// of each stencil (the effects' groups beyond the links that touch its nodes: dealStencil);
  /// the ghosts' positions come from their owners. Collective.
  DistributedNetwork(const NetworkPart& part, NetworkInfo info, Teuchos::RCP<const Comm> comm,
                     const std::vector<const Stencil*>& stencils, NodePartition partition);

  Teuchos::RCP<const Comm> comm() const { return comm_; }
  /// The whole network's sizes, structures, groups and scales.
  const NetworkInfo& info() const { return info_; }

  /// Owned degrees of freedom, gid = 3 * node + component: the row, domain and range map.
  Teuchos::RCP<const Map> dofMap() const { return dofMap_; }
  /// Owned then ghost degrees of freedom (ghosts sorted by gid): the matrix column map.
  Teuchos::RCP<const Map> overlapDofMap() const { return overlapDofMap_; }
  /// Brings ghost positions from their owners: dofMap -> overlapDofMap.
  Teuchos::RCP<const Import> overlapImport() const { return overlapImport_; }

  LocalOrdinal numOwnedNodes() const { return numOwned_; }

  /// The local index of a global node if this rank owns it, else -1.
  LocalOrdinal ownedIndex(std::int64_t node) const;
  /// Collective: the rank that owns each of `nodes` (global), asked of the map's directory, so
  /// that no rank holds every node's owner.
  std::vector<int> owners(const std::vector<std::int64_t>& nodes) const;

  /// How the nodes were shared out, with this rank's cut links (those with a ghost end).
  const NodePartition& partition() const { return partition_; }
  long long numGhostNodes() const {
    return static_cast<long long>(overlapNodes_.size()) - numOwned_;
  }
  long long numCutLinks() const { return numCutLinks_; }

  /// Global index of overlap node n (owned nodes first, in the partition's order).
  const std::vector<GlobalOrdinal>& overlapNodes() const { return overlapNodes_; }
  /// Endpoints of each local link as overlap node indices.
  const std::vector<LocalOrdinal>& linkNodesHost() const { return linkNodesHost_; }
  LocalOrdinal numLocalLinks() const { return static_cast<LocalOrdinal>(globalLinks_.size()); }
  /// Global index of each local link, increasing.
  const std::vector<std::int64_t>& globalLinks() const { return globalLinks_; }

  /// Per owned node k, the link ends at k: entries(start(k)) ... entries(start(k + 1) - 1), each
  /// 2 l + s for local link l whose end s (0 or 1) is k, ordered by the other end's global
  /// index; other(i) is the far end of entry i (an overlap node index). Kernels over nodes
  /// gather their links' terms in that order: every row is written by one thread (no atomics),
  /// in column order, and sums the same way on any partition.
  struct Incidence {
    OrdinalView start, entries, other;
  };
  const Incidence& incidence() const { return incidence_; }
  /// A per-link property, one value per local link, as one value per incidence entry (each
  /// link twice, once for each owned end): gathers read it in order instead of jumping to the
  /// link.
  ScalarView incidenceValues(const std::vector<double>& perLink, const char* label) const;

  /// A stencil's groups as this rank evaluates them: every group that touches an owned node.
  struct LocalStencil {
    int arity = 0;
    /// Each local group's place in the stencil passed (the rank's share, in the effect's order),
    /// increasing.
    std::vector<std::int64_t> groups;
    /// The group's nodes as overlap node indices, arity per local group.
    std::vector<LocalOrdinal> nodes;
    /// Per owned node k, its memberships entries[start[k]] ... entries[start[k + 1] - 1], each
    /// arity * (local group) + (k's place in it), ordered by global group: a kernel over nodes
    /// gathers its groups' terms in that order, the same on any partition.
    std::vector<LocalOrdinal> start, entries;
  };
  /// One per stencil passed to the constructor, in its order.
  const std::vector<LocalStencil>& stencils() const { return stencils_; }

 private:
  Teuchos::RCP<const Comm> comm_;
  NetworkInfo info_;
  Teuchos::RCP<const Map> dofMap_, overlapDofMap_;
  Teuchos::RCP<const Import> overlapImport_;
  LocalOrdinal numOwned_ = 0;
  NodePartition partition_;
  long long numCutLinks_ = 0;
  std::vector<GlobalOrdinal> overlapNodes_;
  std::vector<std::int64_t> globalLinks_;
  std::vector<LocalOrdinal> linkNodesHost_;
  Incidence incidence_;
  std::vector<LocalStencil> stencils_;

  void buildIncidence();
};

/// The values of a rank's part in the distributed network's local order, which the run is
/// built from and then lets go (the network keeps only its shape): what the effects, the step
/// problem and the initial state read once.
struct NetworkValues {
  /// The initial positions of the overlap nodes (3 values a node, owned nodes first).
  std::vector<double> positions;
  /// The owned nodes' initial velocities (3 values a node) and masses.
  std::vector<double> velocities, masses;
  /// The local links' stiffnesses and rest lengths.
  std::vector<double> stiffness, restLength;
};

/// Collective: `part`'s values, for the network built from it; the ghosts' positions come from
/// their owners.
NetworkValues localValues(const DistributedNetwork& network, const NetworkPart& part);

}  // namespace hooke
