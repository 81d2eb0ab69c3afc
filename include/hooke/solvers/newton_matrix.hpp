#pragma once
// The Newton matrix NOX's group solves with, a Tpetra::CrsMatrix or a BlockJacobian
// (StepProblem::JacobianStorage), and what Hooke's own solvers ask of it: the trust region and
// the saddle probe assemble, apply and scale by it; the indefinite fallbacks (KLU2, GMRES) need
// a CrsMatrix, which a run on lower blocks builds only when one of them first runs.

#include "hooke/core/tpetra.hpp"

#include <Tpetra_Operator.hpp>

namespace hooke {

class BlockJacobian;
class StepProblem;

/// w_i = sum_j |J_ij|: positive where J's row is not empty, the scale its curvature is
/// measured against.
void absoluteRowSums(const CrsMatrix& jacobian, Vector& w);

class NewtonMatrix {
 public:
  using Operator = Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

  /// `W` is the group's matrix (a CrsMatrix or a BlockJacobian of `problem`'s).
  NewtonMatrix(const StepProblem& problem, const Teuchos::RCP<Operator>& W);

  /// r(x) into `residual` (may be null) and J(x) into the group's matrix.
  void assemble(const Vector& x, Vector* residual) const;
  /// y = J x, J the group's matrix as last assembled.
  void apply(const Vector& x, Vector& y) const;
  /// J's diagonal entries.
  void diagonal(Vector& d) const;
  /// w_i = sum_j |J_ij|.
  void absoluteRowSums(Vector& w) const;
  /// The group's J at x (the group's iterate, where its matrix was last assembled) as a
  /// CrsMatrix: the matrix itself, or for lower blocks one point matrix, the same object at
  /// every call, built on the first and assembled at x at each.
  Teuchos::RCP<CrsMatrix> points(const Vector& x);

 private:
  const StepProblem& problem_;
  Teuchos::RCP<Operator> op_;
  Teuchos::RCP<CrsMatrix> crs_;         ///< op_, when it is a CrsMatrix
  Teuchos::RCP<BlockJacobian> blocks_;  ///< op_, when it is a BlockJacobian
  Teuchos::RCP<CrsMatrix> pointCopy_;   ///< with blocks_: the indefinite fallbacks' matrix
};

}  // namespace hooke
