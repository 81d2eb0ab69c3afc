#pragma once
// The Newton matrix's sparsity: one 3x3 block for each owned node and each of its link
// neighbours. Built once per network; each Newton iteration only refills the values.

#include "hooke/assembly/block_layout.hpp"
#include "hooke/network/distribution.hpp"

#include <Tpetra_CrsGraph_decl.hpp>
#include <Tpetra_CrsMatrix_decl.hpp>

namespace hooke {

using CrsGraph = Tpetra::CrsGraph<LocalOrdinal, GlobalOrdinal, NodeType>;
using CrsMatrix = Tpetra::CrsMatrix<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

struct JacobianGraph {
  Teuchos::RCP<const CrsGraph> graph;  ///< fill-complete; rows = owned dofs, columns = overlap dofs
  BlockLayout layout;
};

/// Builds the graph (rows owned dofs, columns the overlap dofs in overlap order) and the block
/// layout for the network's local links.
JacobianGraph buildJacobianGraph(const DistributedNetwork& network);

}  // namespace hooke
