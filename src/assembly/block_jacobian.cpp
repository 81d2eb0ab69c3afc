#include "hooke/assembly/block_jacobian.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>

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
  const LocalOrdinal nodes = static_cast<LocalOrdinal>(graph.firstBlock.extent(0)) - 1;
  const auto base = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), layout.base);
  const auto diagonal = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), layout.diagonal);
  const auto kept = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), layout.kept);
  blocks_.start = LowerBlocks::HostOrdinals("hooke::BlockJacobian::start", nodes + 1);
  blocks_.lower = LowerBlocks::HostOrdinals("hooke::BlockJacobian::lower", nodes);
  blocks_.column = LowerBlocks::HostOrdinals("hooke::BlockJacobian::column", graph.lowerBlocks);
  blocks_.values = Kokkos::create_mirror_view(Kokkos::HostSpace(), values_);
  for (LocalOrdinal k = 0; k < nodes; ++k) {
    blocks_.start(k) = static_cast<LocalOrdinal>(base(k) / kBlock);
    blocks_.lower(k) = diagonal(k);
    LocalOrdinal e = blocks_.start(k);
    const auto count = static_cast<LocalOrdinal>(graph.firstBlock(k + 1) - graph.firstBlock(k));
    for (LocalOrdinal c = 0; c < count; ++c)
      if (c <= diagonal(k) || c >= kept(k))
        blocks_.column(e++) = kDim * graph.columnNode(graph.firstBlock(k) + c);
  }
  blocks_.start(nodes) = static_cast<LocalOrdinal>(graph.lowerBlocks);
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
        const LocalOrdinal diagonal = b.start(k) + b.lower(k);
        double sum[kDim] = {0, 0, 0};
        for (LocalOrdinal e = b.start(k); e < b.start(k + 1); ++e) {
          const double* B = &b.values(kBlock * static_cast<size_t>(e));
          const LocalOrdinal c = b.column(e);
          const double* in = e > diagonal ? &halo(c, j) : &x(c, j);
          for (int a = 0; a < kDim; ++a)
            sum[a] += B[kDim * a] * in[0] + B[kDim * a + 1] * in[1] + B[kDim * a + 2] * in[2];
          // A block left of the diagonal, transposed, is the one right of it in row c.
          if (e < diagonal)
            for (int a = 0; a < kDim; ++a)
              y(c + a, j) += B[a] * x(kDim * k, j) + B[kDim + a] * x(kDim * k + 1, j) +
                             B[2 * kDim + a] * x(kDim * k + 2, j);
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
  for (LocalOrdinal k = 0; k < nodes; ++k)
    for (LocalOrdinal e = b.start(k); e < b.start(k + 1); ++e) {
      const double* B = &b.values(kBlock * static_cast<size_t>(e));
      for (int a = 0; a < kDim; ++a)
        for (int c = 0; c < kDim; ++c) {
          out(kDim * k + a, 0) += std::abs(B[kDim * a + c]);
          if (e < b.start(k) + b.lower(k)) out(b.column(e) + c, 0) += std::abs(B[kDim * a + c]);
        }
    }
}

}  // namespace hooke
