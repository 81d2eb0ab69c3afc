#pragma once
// Hooke's default preconditioner: one symmetric Gauss-Seidel sweep over nodes, with each node's
// 3x3 diagonal block inverted (block SGS, M = (D + L) D^-1 (D + U), D, L, U by 3x3 node blocks).
//
// Why not Ifpack2's RELAXATION: in Trilinos 13.2 its symmetric sweep is two full passes over
// the matrix, each row a dependent chain of scalar multiply-adds, and cost about 8 sparse
// matrix-vector products a sweep on Hooke's lattices (a profile put 60-70 % of whole runs in
// `Ifpack2::Details::GaussSeidel::applyImpl`). Hooke's rows come in node triplets that share
// one column pattern (assembly/jacobian_graph), so a sweep here reads each 3x3 block once for
// three rows, and from a zero start the forward sweep needs only the blocks left of the
// diagonal and the backward sweep only those right of it: one pass over the matrix in all.
// CG takes the iterations of point SGS with it: 38, 111 and 157 against 38, 112 and 157 on a
// 15^3 copy of the peers' lattice at 10x, 100x and 1000x the explicit time step (a SciPy
// prototype), and 420 against 421 for three steps of Hooke on the 30^3 lattice at 10x.
//
// On several ranks each rank sweeps its own nodes only (ghost columns are left out), so M is
// block Jacobi over ranks with block SGS inside: symmetric, as CG needs.
// The sweep is a recurrence, run on the host in node order; it is the same on any Kokkos
// backend (with OpenMP threads it runs on one of them).
//
// Eisenstat's trick (S. C. Eisenstat, SIAM J. Sci. Stat. Comput. 2, 1981) uses the same
// splitting A = (D + L) + (D + U) - D + C, C the couplings to other ranks' nodes: CG with M on
// A is CG with the block diagonal D as preconditioner on  Â = (D + L)^-1 A (D + U)^-1
// (symmetric when A is, since U = L^T), and
//   Â v = t + (D + L)^-1 (v - D t + C t),  t = (D + U)^-1 v,
// is one backward and one forward pass over the blocks: the product with A comes free with the
// sweeps, one pass over the matrix an iteration where a product and a sweep make two.
// (solvers/eisenstat_solver.hpp maps the right-hand side and the solution in and out.)

#include "hooke/assembly/block_jacobian.hpp"
#include "hooke/core/tpetra.hpp"

#include <Tpetra_CrsMatrix_decl.hpp>
#include <Tpetra_Operator.hpp>

#include <vector>

namespace hooke {

class BlockGaussSeidel : public Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType> {
 public:
  using Operator = Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;
  using Matrix = CrsMatrix;
  using MV = MultiVector;
  using MapType = Map;

  /// Checks that `matrix` has Hooke's node-triplet layout (throws std::invalid_argument if not)
  /// and lays out a copy of its blocks left of the diagonal, on it and in ghost columns, which
  /// compute() fills. `compute()` must follow before the first apply.
  explicit BlockGaussSeidel(Teuchos::RCP<const Matrix> matrix);
  /// Sweeps `jacobian`'s own blocks, in place (the tag keeps Teuchos::RCP's converting
  /// constructor from making a CrsMatrix a candidate here).
  struct InPlace {};
  BlockGaussSeidel(Teuchos::RCP<const BlockJacobian> jacobian, InPlace);

  /// Inverts the diagonal blocks of the matrix's current values (copied first from a
  /// CrsMatrix); throws std::runtime_error naming the node whose block is singular or not finite.
  void compute();

  /// The matrix A the sweeps split.
  const Operator& op() const { return *op_; }

  Teuchos::RCP<const MapType> getDomainMap() const override { return op_->getDomainMap(); }
  Teuchos::RCP<const MapType> getRangeMap() const override { return op_->getRangeMap(); }
  bool hasTransposeApply() const override { return true; }  // M is symmetric when A is

  /// Y = beta Y + alpha M^-1 X.
  void apply(const MV& X, MV& Y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             Scalar alpha = Teuchos::ScalarTraits<Scalar>::one(),
             Scalar beta = Teuchos::ScalarTraits<Scalar>::zero()) const override;

  /// Eisenstat's trick, column by column (X and Y not aliased).
  /// Y = (D + L)^-1 X: the right-hand side of the transformed system.
  void lowerSolve(const MV& X, MV& Y) const;
  /// Y = (D + U)^-1 X: the transformed system's solution mapped back.
  void upperSolve(const MV& X, MV& Y) const;
  /// Y = Â X, with Â = (D + L)^-1 A (D + U)^-1.
  void transformedProduct(const MV& X, MV& Y) const;
  /// Y = D X.
  void diagonalProduct(const MV& X, MV& Y) const;

 private:
  using HostOrdinals = LowerBlocks::HostOrdinals;
  using HostValues = LowerBlocks::HostValues;

  const double* diagonalBlock(LocalOrdinal k) const {
    return &blocks_.diagonal(kDim * kDim * static_cast<size_t>(k));
  }
  /// z = M^-1 b for one column, z and b of length 3 n (not aliased).
  void sweep(const double* b, double* z) const;
  /// y = (D + L)^-1 (b - D t + (C t)), the terms in t left out where t is null.
  void forward(const double* b, const double* t, const double* ghosts, double* y) const;
  /// t = (D + U)^-1 v.
  void backward(const double* v, double* t) const;
  /// Calls `each(X's column, Y's column)` for every column, after checking `computed_`.
  template <class Each>
  void columns(const MV& X, MV& Y, Each each) const;

  Teuchos::RCP<const Operator> op_;
  /// The CrsMatrix whose blocks compute() copies, or null when the blocks are a
  /// BlockJacobian's. A copy, since in sweep order the sweeps read half the matrix's bytes:
  /// reading the blocks in place from the matrix's three rows a node saved 13 % of the peak
  /// memory (536 against 619 MiB on the peers' 50^3 lattice) but took 1.2-1.6x the solve time
  /// (the rows' upper halves come along in the same cache lines).
  Teuchos::RCP<const CrsMatrix> matrix_;
  Teuchos::RCP<const Map> columnMap_;
  Teuchos::RCP<const Import> importer_;  ///< null where the rank has no ghost columns
  LocalOrdinal nodes_ = 0;
  LowerBlocks blocks_;
  HostOrdinals ghostFirst_;  ///< with a copy, per node: its first ghost column's block in its rows
  HostValues inverse_;       ///< per node: D_k^-1, 9 values, row-major
  mutable std::vector<double> scatter_;  ///< the backward sweep's sums (U z)_k
  /// The transformed product's t = (D + U)^-1 v, and t on the column map for C t (only where
  /// the rank has ghosts).
  mutable Teuchos::RCP<MV> owned_, overlap_;
  bool computed_ = false;
};

/// A product of Eisenstat's trick as an operator Belos can apply: the transformed matrix Â, or
/// the block diagonal D (CG's preconditioner on Â). Both are symmetric when A is.
class BlockGaussSeidelProduct : public BlockGaussSeidel::Operator {
 public:
  enum class Kind { Transformed, Diagonal };
  BlockGaussSeidelProduct(Teuchos::RCP<const BlockGaussSeidel> sgs, Kind kind);

  Teuchos::RCP<const Map> getDomainMap() const override { return sgs_->getDomainMap(); }
  Teuchos::RCP<const Map> getRangeMap() const override { return sgs_->getRangeMap(); }
  bool hasTransposeApply() const override { return true; }

  /// Y = beta Y + alpha P X, P = Â or D.
  void apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             Scalar alpha = Teuchos::ScalarTraits<Scalar>::one(),
             Scalar beta = Teuchos::ScalarTraits<Scalar>::zero()) const override;

 private:
  Teuchos::RCP<const BlockGaussSeidel> sgs_;
  Kind kind_;
};

}  // namespace hooke
