#pragma once
// A direct solve of a distributed matrix on one rank. Amesos2 13.2 returns wrong solutions for a
// matrix distributed over several ranks (KLU2 0.69 off on a 1-D Laplacian on 2 ranks) and right
// ones on one, so the matrix and each right-hand side are gathered to rank 0, solved there by
// the factory's solver on a one-rank communicator, and the solution is scattered back. The
// answer is then the same on any number of ranks. Meant for the small systems the Newton
// solver takes directly (the indefinite solve of a network of up to 20000 nodes).

#include "hooke/core/tpetra.hpp"

#include <Teuchos_RCP.hpp>

namespace Thyra {
template <class Scalar>
class LinearOpWithSolveBase;
template <class Scalar>
class LinearOpWithSolveFactoryBase;
template <class Scalar>
class VectorSpaceBase;
}  // namespace Thyra

namespace hooke {

class RootDirectSolver {
 public:
  /// `matrix`'s values are read at every factor(); its row Map numbers the rows 0..N-1.
  /// `factory` is a direct solver's (Amesos2 KLU2), used on rank 0 alone.
  RootDirectSolver(Teuchos::RCP<const CrsMatrix> matrix,
                   Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> factory);
  ~RootDirectSolver();

  /// Gathers the matrix's current values and factors them. Collective; a failure of the
  /// factorisation (a singular matrix) is raised on every rank as a SolverError.
  void factor();
  /// x = A^{-1} b with the last factors, b and x on the matrix's range Map. Collective.
  void solve(const Vector& b, Vector& x) const;

 private:
  Teuchos::RCP<const CrsMatrix> matrix_;
  Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> factory_;
  Teuchos::RCP<const Map> rootMap_;    ///< every row on rank 0
  Teuchos::RCP<const Import> gather_;  ///< matrix_'s rows -> rootMap_
  Teuchos::RCP<CrsMatrix> gathered_;   ///< the matrix on rootMap_ (viewed by local_)
  // Rank 0 only: the gathered matrix on a one-rank communicator, and its solver.
  Teuchos::RCP<const Comm> self_;
  Teuchos::RCP<const Map> localMap_;
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> space_;
  Teuchos::RCP<CrsMatrix> local_;
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<double>> solver_;
};

}  // namespace hooke
