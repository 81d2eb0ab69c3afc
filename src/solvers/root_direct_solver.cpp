#include "hooke/solvers/root_direct_solver.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include <mpi.h>

namespace hooke {

RootDirectSolver::RootDirectSolver(
    Teuchos::RCP<const CrsMatrix> matrix,
    Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> factory)
    : matrix_(std::move(matrix)), factory_(std::move(factory)) {
  const auto& rows = matrix_->getRowMap();
  const auto comm = rows->getComm();
  const Tpetra::global_size_t n = rows->getGlobalNumElements();
  if (rows->getMinAllGlobalIndex() != 0 ||
      rows->getMaxAllGlobalIndex() != static_cast<GlobalOrdinal>(n) - 1)
    throw std::logic_error("RootDirectSolver: the matrix's rows are not numbered 0..N-1");
  const bool root = comm->getRank() == 0;
  rootMap_ = Teuchos::rcp(new Map(n, root ? n : 0, 0, comm));
  gather_ = Teuchos::rcp(new Import(rows, rootMap_));
  if (root) {
    self_ = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    localMap_ = Teuchos::rcp(new Map(n, 0, self_));
    space_ = Thyra::tpetraVectorSpace<double>(localMap_);
  }
}

RootDirectSolver::~RootDirectSolver() = default;

void RootDirectSolver::factor() {
  gathered_ =
      Tpetra::importAndFillCompleteCrsMatrix<CrsMatrix>(matrix_, *gather_, rootMap_, rootMap_);
  onRootOrThrow(*rootMap_->getComm(), [&] {
    // The same local rows and columns, seen from a communicator of one rank.
    const auto columns = gathered_->getColMap()->getNodeElementList();
    const auto colMap = Teuchos::rcp(
        new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), columns, 0, self_));
    local_ = Teuchos::rcp(
        new CrsMatrix(gathered_->getLocalMatrixDevice(), localMap_, colMap, localMap_, localMap_));
    if (!solver_) solver_ = factory_->createOp();
    try {
      Thyra::initializeOp<double>(
          *factory_,
          Thyra::tpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(
              space_, space_,
              Teuchos::rcp_implicit_cast<
                  Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>>(local_)),
          solver_.ptr());
    } catch (const std::runtime_error& e) {
      // Amesos2 reports a singular matrix so; a defect (logic error, bad_alloc) goes on up.
      throw SolverError(std::string("the direct factorisation failed: ") + e.what());
    }
  });
}

void RootDirectSolver::solve(const Vector& b, Vector& x) const {
  Vector rootB(rootMap_), rootX(rootMap_);
  rootB.doImport(b, *gather_, Tpetra::INSERT);
  onRootOrThrow(*rootMap_->getComm(), [&] {
    auto localB = Teuchos::rcp(new Vector(localMap_)), localX = Teuchos::rcp(new Vector(localMap_));
    Kokkos::deep_copy(localB->getLocalViewHost(Tpetra::Access::OverwriteAll),
                      rootB.getLocalViewHost(Tpetra::Access::ReadOnly));
    try {
      Thyra::solve<double>(
          *solver_, Thyra::NOTRANS,
          *Thyra::createConstVector(Teuchos::rcp_implicit_cast<const Vector>(localB), space_),
          Thyra::createVector(localX, space_).ptr());
    } catch (const std::runtime_error& e) {
      throw SolverError(std::string("the direct solve failed: ") + e.what());
    }
    Kokkos::deep_copy(rootX.getLocalViewHost(Tpetra::Access::OverwriteAll),
                      localX->getLocalViewHost(Tpetra::Access::ReadOnly));
  });
  x.doExport(rootX, *gather_, Tpetra::INSERT);
}

}  // namespace hooke
