#include "hooke/solvers/newton_matrix.hpp"

#include "hooke/assembly/block_jacobian.hpp"
#include "hooke/problem/step_problem.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <stdexcept>

namespace hooke {

void absoluteRowSums(const CrsMatrix& jacobian, Vector& w) {
  const auto matrix = jacobian.getLocalMatrixDevice();
  const auto rows = matrix.graph.row_map;
  const auto values = matrix.values;
  const auto v =
      Kokkos::subview(w.getLocalViewDevice(Tpetra::Access::OverwriteAll), Kokkos::ALL(), 0);
  Kokkos::parallel_for(
      "hooke::absoluteRowSums", Kokkos::RangePolicy<ExecutionSpace>(0, v.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i) {
        double sum = 0;
        for (auto e = rows(i); e < rows(i + 1); ++e) sum += Kokkos::Experimental::fabs(values(e));
        v(i) = sum;
      });
}

NewtonMatrix::NewtonMatrix(const StepProblem& problem, const Teuchos::RCP<Operator>& W)
    : problem_(problem),
      op_(W),
      crs_(Teuchos::rcp_dynamic_cast<CrsMatrix>(W)),
      blocks_(Teuchos::rcp_dynamic_cast<BlockJacobian>(W)) {
  if (crs_.is_null() && blocks_.is_null())
    throw std::logic_error("hooke: the Newton matrix is neither a CrsMatrix nor a BlockJacobian");
}

void NewtonMatrix::assemble(const Vector& x, Vector* residual) const {
  if (crs_.is_null())
    problem_.evaluate(x, residual, *blocks_);
  else
    problem_.evaluate(x, residual, crs_.get());
}

void NewtonMatrix::apply(const Vector& x, Vector& y) const { op_->apply(x, y); }

void NewtonMatrix::diagonal(Vector& d) const {
  if (!crs_.is_null()) {
    crs_->getLocalDiagCopy(d);
    return;
  }
  const auto& b = blocks_->blocks();
  const auto out = d.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t k = 0; k < b.lower.extent(0); ++k)
    for (int a = 0; a < kDim; ++a)
      out(kDim * k + a, 0) = b.diagonal(kDim * kDim * k + (kDim + 1) * a);
}

void NewtonMatrix::absoluteRowSums(Vector& w) const {
  if (crs_.is_null())
    blocks_->absoluteRowSums(w);
  else
    hooke::absoluteRowSums(*crs_, w);
}

Teuchos::RCP<CrsMatrix> NewtonMatrix::points(const Vector& x) {
  if (!crs_.is_null()) return crs_;
  if (pointCopy_.is_null()) pointCopy_ = problem_.createMatrix();
  problem_.evaluate(x, nullptr, pointCopy_.get());
  return pointCopy_;
}

}  // namespace hooke
