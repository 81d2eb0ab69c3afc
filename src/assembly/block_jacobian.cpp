#include "hooke/assembly/block_jacobian.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <utility>

namespace hooke {

// The sweeps read the store through host views of the arrays the assembly writes: the same
// memory on the host backends Hooke is built for, which a device backend would not give.
static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, DeviceType::memory_space>::accessible,
              "BlockJacobian's blocks are read on the host where the assembly writes them");

namespace {
constexpr int kBlock = kDim * kDim;
}  // namespace

BlockJacobian::BlockJacobian(const JacobianGraph& graph)
    : rowMap_(graph.rowMap),
      columnMap_(graph.columnMap),
      values_("hooke::BlockJacobian::values", kBlock * graph.lowerBlocks) {
  if (columnMap_->getNodeNumElements() > rowMap_->getNodeNumElements()) importer_ = graph.importer;
  const BlockLayout& layout = graph.lowerLayout;
  const auto nodes = static_cast<LocalOrdinal>(graph.firstBlock.extent(0)) - 1;
  const auto diagonal = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), layout.diagonal);
  const auto kept = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), layout.kept);
  const auto all = Kokkos::create_mirror_view(Kokkos::HostSpace(), values_);
  const size_t offDiagonal = graph.lowerBlocks - nodes;
  using Range = std::pair<size_t, size_t>;
  blocks_.diagonal = Kokkos::subview(all, Range(0, kBlock * nodes));
  blocks_.values = Kokkos::subview(all, Range(kBlock * nodes, kBlock * graph.lowerBlocks));
  blocks_.start = LowerBlocks::HostOrdinals("hooke::BlockJacobian::start", nodes + 1);
  blocks_.lower = LowerBlocks::HostOrdinals("hooke::BlockJacobian::lower", nodes);
  blocks_.column = LowerBlocks::HostOrdinals("hooke::BlockJacobian::column", offDiagonal);
  LocalOrdinal e = 0;
  for (LocalOrdinal k = 0; k < nodes; ++k) {
    blocks_.start(k) = e;
    blocks_.lower(k) = diagonal(k);
    const auto count = static_cast<LocalOrdinal>(graph.firstBlock(k + 1) - graph.firstBlock(k));
    for (LocalOrdinal c = 0; c < count; ++c)
      if (c < diagonal(k) || c >= kept(k))
        blocks_.column(e++) = kDim * graph.columnNode(graph.firstBlock(k) + c);
  }
  blocks_.start(nodes) = e;
}

void BlockJacobian::apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp, Scalar alpha,
                          Scalar beta) const {
  const bool ghosts = !importer_.is_null();
  if (ghosts) {
    if (overlap_.is_null() || overlap_->getNumVectors() != X.getNumVectors())
      overlap_ = Teuchos::rcp(new MultiVector(columnMap_, X.getNumVectors(), false));
    overlap_->doImport(X, *importer_, Tpetra::INSERT);
  }
  MultiVector product(Y.getMap(), Y.getNumVectors(), true);
  {
    const auto x = X.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto halo = ghosts ? overlap_->getLocalViewHost(Tpetra::Access::ReadOnly) : x;
    const auto y = product.getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto& b = blocks_;
    const LocalOrdinal nodes = static_cast<LocalOrdinal>(b.lower.extent(0));
    for (size_t j = 0; j < X.getNumVectors(); ++j)
      for (LocalOrdinal k = 0; k < nodes; ++k) {
        const LocalOrdinal ghost = b.start(k) + b.lower(k);
        const double* D = &b.diagonal(kBlock * static_cast<size_t>(k));
        const double* xk = &x(kDim * k, j);
        double sum[kDim];
        for (int a = 0; a < kDim; ++a)
          sum[a] = D[kDim * a] * xk[0] + D[kDim * a + 1] * xk[1] + D[kDim * a + 2] * xk[2];
        for (LocalOrdinal e = b.start(k); e < b.start(k + 1); ++e) {
          const double* B = &b.values(kBlock * static_cast<size_t>(e));
          const LocalOrdinal c = b.column(e);
          const double* in = e >= ghost ? &halo(c, j) : &x(c, j);
          for (int a = 0; a < kDim; ++a)
            sum[a] += B[kDim * a] * in[0] + B[kDim * a + 1] * in[1] + B[kDim * a + 2] * in[2];
          // A block left of the diagonal, transposed, is the one right of it in row c.
          if (e < ghost)
            for (int a = 0; a < kDim; ++a)
              y(c + a, j) += B[a] * xk[0] + B[kDim + a] * xk[1] + B[2 * kDim + a] * xk[2];
        }
        for (int a = 0; a < kDim; ++a) y(kDim * k + a, j) += sum[a];
      }
  }
  Y.update(alpha, product, beta);
}

void BlockJacobian::absoluteRowSums(Vector& w) const {
  w.putScalar(0.0);
  const auto out = w.getLocalViewHost(Tpetra::Access::ReadWrite);
  const auto& b = blocks_;
  const LocalOrdinal nodes = static_cast<LocalOrdinal>(b.lower.extent(0));
  for (LocalOrdinal k = 0; k < nodes; ++k) {
    for (int a = 0; a < kDim; ++a)
      for (int c = 0; c < kDim; ++c)
        out(kDim * k + a, 0) +=
            std::abs(b.diagonal(kBlock * static_cast<size_t>(k) + kDim * a + c));
    for (LocalOrdinal e = b.start(k); e < b.start(k + 1); ++e) {
      const double* B = &b.values(kBlock * static_cast<size_t>(e));
      for (int a = 0; a < kDim; ++a)
        for (int c = 0; c < kDim; ++c) {
          out(kDim * k + a, 0) += std::abs(B[kDim * a + c]);
          if (e < b.start(k) + b.lower(k)) out(b.column(e) + c, 0) += std::abs(B[kDim * a + c]);
        }
    }
  }
}

}  // namespace hooke
