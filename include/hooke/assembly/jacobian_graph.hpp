#pragma once
// The Newton matrix's sparsity: one 3x3 block for each owned node and each node it is coupled to,
// by a link or by a stencil's group (network/stencil.hpp). Built once per network; each Newton
// iteration only refills the values.

#include "hooke/assembly/block_layout.hpp"
#include "hooke/network/distribution.hpp"

#include <Tpetra_CrsGraph_decl.hpp>

namespace hooke {

struct JacobianGraph {
  /// Where the blocks are in a Tpetra::CrsMatrix's values (point rows: every block stored).
  BlockLayout layout;
  /// Where they are in a BlockJacobian's store (lower blocks: left of the diagonal, diagonal,
  /// ghost columns; assembly/block_jacobian.hpp), and how many blocks that store holds.
  BlockLayout lowerLayout;
  size_t lowerBlocks = 0;
  /// Every block couples a node to itself or to a link neighbour: what an effect over all the
  /// links writes (Effect::writesLinkBlocks) is then the whole of the owned rows.
  bool linkBlocksOnly = true;
  /// The rows (owned dofs) and columns (overlap dofs, owned first in row order).
  Teuchos::RCP<const Map> rowMap, columnMap;
  /// rowMap -> columnMap: the ghost columns' values from their owners.
  Teuchos::RCP<const Import> importer;

  /// The point graph of a Tpetra::CrsMatrix (fill-complete; rows = owned dofs, columns =
  /// overlap dofs), built when first asked for: a run whose Newton matrix is a BlockJacobian
  /// never holds it (a 4-byte column index a matrix entry).
  Teuchos::RCP<const CrsGraph> pointGraph() const;

  /// The index, among owned node k's blocks, of the block of overlap node n (host; for effects
  /// that precompute where their stencils' blocks are). Throws std::logic_error when there is
  /// no such block.
  LocalOrdinal blockOffset(LocalOrdinal k, LocalOrdinal n) const;

  /// Host views of layout.firstBlock and layout.columnNode (the same arrays on a host backend).
  Kokkos::View<size_t*, DeviceType>::HostMirror firstBlock;
  OrdinalView::HostMirror columnNode;

 private:
  mutable Teuchos::RCP<const CrsGraph> pointGraph_;
};

/// Builds the block pattern (rows the owned nodes, columns the overlap nodes in overlap order)
/// and both block layouts for the network's local links and stencils.
JacobianGraph buildJacobianGraph(const DistributedNetwork& network);

/// A stencil laid out for kernels over owned nodes that gather the terms of each node's groups,
/// as Springs gathers its links: every row written by one thread, in group order, so sums are the
/// same on any partition and need no atomics.
struct StencilLayout {
  int arity = 0;
  /// Per owned node k, its memberships start(k) ... start(k + 1) - 1.
  OrdinalView start;
  /// Per membership: the local group and k's place in it.
  OrdinalView group, role;
  /// (local group, a): the overlap node at place a.
  Kokkos::View<LocalOrdinal**, DeviceType> nodes;
  /// (membership, a): the index, among k's blocks, of the block of the node at place a.
  Kokkos::View<LocalOrdinal**, DeviceType> blocks;
};

StencilLayout buildStencilLayout(const DistributedNetwork::LocalStencil& stencil,
                                 const JacobianGraph& graph);

}  // namespace hooke
