#pragma once
// The Newton matrix as CG with block SGS by Eisenstat's trick reads it, and no more: per owned
// node, its diagonal block, its 3x3 blocks left of the diagonal and its blocks of ghost columns
// (JacobianGraph::lowerLayout). The blocks right of the diagonal are the transposes of those
// left of it, since every effect's tangent is symmetric where the step problem uses this
// matrix (StepProblem::setJacobianStorage).
//
// Why: with the default solver CG never multiplies by J itself, only by Eisenstat's transformed
// matrix, whose product is the two passes of the sweep over these blocks. A Tpetra::CrsMatrix
// beside them held every block a second time with a 4-byte column index an entry: 261 of the
// 576 MB of heap of a 1-rank run on the peers' 50^3 lattice (docs/performance.md, Memory).
// Its product (for Newton's and NOX's checks of r + J d) is one pass over the same blocks.

#include "hooke/assembly/jacobian_graph.hpp"
#include "hooke/core/tpetra.hpp"

#include <Tpetra_Operator.hpp>

namespace hooke {

/// The blocks of a lower-block store as the sweeps read them: host views of its arrays.
struct LowerBlocks {
  using HostOrdinals = Kokkos::View<LocalOrdinal*, Kokkos::HostSpace>;
  using HostValues = Kokkos::View<double*, Kokkos::HostSpace>;
  /// Per owned node k: its diagonal block, 9 values from 9 k, row-major.
  HostValues diagonal;
  /// Per owned node k, and one past the last: its first off-diagonal block.
  HostOrdinals start;
  /// Per owned node: how many of its off-diagonal blocks are left of the diagonal; the blocks
  /// of its ghost columns follow them, up to start(k + 1).
  HostOrdinals lower;
  /// Per off-diagonal block: the first dof of its column node (a local index of the column map).
  HostOrdinals column;
  /// Per off-diagonal block: its 9 values, row-major.
  HostValues values;
};

class BlockJacobian : public Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType> {
 public:
  /// A store for `graph`'s lower layout, zero until the assembly fills it.
  explicit BlockJacobian(const JacobianGraph& graph);

  /// The values the assembly writes, where graph.lowerLayout says.
  const ValuesView& values() const { return values_; }
  const LowerBlocks& blocks() const { return blocks_; }
  const Teuchos::RCP<const Map>& columnMap() const { return columnMap_; }
  /// The import of ghost-column values, or null where the rank has no ghosts.
  const Teuchos::RCP<const Import>& importer() const { return importer_; }

  Teuchos::RCP<const Map> getDomainMap() const override { return rowMap_; }
  Teuchos::RCP<const Map> getRangeMap() const override { return rowMap_; }
  bool hasTransposeApply() const override { return true; }  // symmetric

  /// Y = beta Y + alpha J X.
  void apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             Scalar alpha = Teuchos::ScalarTraits<Scalar>::one(),
             Scalar beta = Teuchos::ScalarTraits<Scalar>::zero()) const override;

  /// w_i = sum_j |J_ij| over every row (the blocks right of the diagonal included).
  void absoluteRowSums(Vector& w) const;

 private:
  Teuchos::RCP<const Map> rowMap_, columnMap_;
  Teuchos::RCP<const Import> importer_;
  ValuesView values_;
  LowerBlocks blocks_;
  mutable Teuchos::RCP<MultiVector> overlap_;  ///< X on the column map, for the ghost blocks
};

}  // namespace hooke
