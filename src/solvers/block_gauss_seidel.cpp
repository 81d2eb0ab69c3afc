#include "hooke/solvers/block_gauss_seidel.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hooke {

namespace {
constexpr int kBlock = kDim * kDim;

/// out = B in, B a row-major 3x3 block.
inline void multiply(const double* B, const double* in, double* out) {
  for (int a = 0; a < kDim; ++a)
    out[a] = B[kDim * a] * in[0] + B[kDim * a + 1] * in[1] + B[kDim * a + 2] * in[2];
}

/// The sums (U x)_j of the rows j left of a node gain its terms, given its x_k: U = L^T, so its
/// blocks left of the diagonal (blocks[9 e], columns[e] for e in [first, last)), transposed,
/// carry x_k to those rows. Both backward passes go up the nodes this way.
inline void scatterTransposed(const double* blocks, const LocalOrdinal* columns, LocalOrdinal first,
                              LocalOrdinal last, const double* xk, double* sum) {
  for (LocalOrdinal e = first; e < last; ++e) {
    const double* w = blocks + kBlock * static_cast<size_t>(e);
    double* sj = sum + columns[e];
    for (int c = 0; c < kDim; ++c) sj[c] += w[c] * xk[0] + w[3 + c] * xk[1] + w[6 + c] * xk[2];
  }
}
}  // namespace

BlockGaussSeidel::BlockGaussSeidel(Teuchos::RCP<const Matrix> matrix) : matrix_(std::move(matrix)) {
  const auto fail = [](const std::string& why) {
    throw std::invalid_argument(
        "Block Gauss-Seidel needs Hooke's matrix layout (three rows a node, one column pattern "
        "in 3x3 blocks): " +
        why);
  };
  if (!matrix_->isFillComplete()) fail("the matrix is not fill-complete");
  const auto local = matrix_->getLocalMatrixHost();
  const auto rows = local.graph.row_map;
  const auto columns = local.graph.entries;
  const LocalOrdinal numRows = local.numRows();
  if (numRows % kDim != 0) fail(std::to_string(numRows) + " rows on a rank");
  const auto& rowMap = *matrix_->getRowMap();
  if (!rowMap.isSameAs(*matrix_->getDomainMap())) fail("row and domain maps differ");
  const auto& columnMap = *matrix_->getColMap();
  for (LocalOrdinal i = 0; i < numRows; ++i)
    if (columnMap.getGlobalElement(i) != rowMap.getGlobalElement(i))
      fail("the column map does not begin with the rows, in their order");
  nodes_ = numRows / kDim;
  diagonal_ = HostOrdinals("hooke::BlockGaussSeidel::diagonal", nodes_);
  lowerStart_ = HostOrdinals("hooke::BlockGaussSeidel::lowerStart", nodes_ + 1);
  ghostFirst_ = HostOrdinals("hooke::BlockGaussSeidel::ghostFirst", nodes_);
  ghostStart_ = HostOrdinals("hooke::BlockGaussSeidel::ghostStart", nodes_ + 1);
  // The owned dofs come first in the column map, in row order (checked above): a column below
  // numRows is the row of the same local index, and the ghost columns come after them.
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    const auto start = rows(kDim * k);
    const auto length = rows(kDim * k + 1) - start;
    if (length % kDim != 0) fail("row " + std::to_string(kDim * k) + " is not in 3x3 blocks");
    for (int a = 1; a < kDim; ++a)
      if (rows(kDim * k + a + 1) - rows(kDim * k + a) != length)
        fail("node " + std::to_string(k) + "'s rows differ in length");
    const LocalOrdinal blocks = static_cast<LocalOrdinal>(length / kDim);
    diagonal_(k) = -1;
    ghostFirst_(k) = blocks;
    LocalOrdinal previous = -1;
    for (LocalOrdinal c = 0; c < blocks; ++c) {
      const LocalOrdinal first = columns(start + kDim * c);
      if (first % kDim != 0 || first <= previous)
        fail("node " + std::to_string(k) + "'s blocks are not aligned and sorted");
      previous = first;
      for (int a = 0; a < kDim; ++a)
        for (int b = 0; b < kDim; ++b)
          if (columns(rows(kDim * k + a) + kDim * c + b) != first + b)
            fail("node " + std::to_string(k) + "'s rows have different column patterns");
      if (first == kDim * k) diagonal_(k) = c;
      if (first >= numRows && ghostFirst_(k) == blocks) ghostFirst_(k) = c;
    }
    if (diagonal_(k) < 0) fail("node " + std::to_string(k) + " has no diagonal block");
    lowerStart_(k + 1) = lowerStart_(k) + diagonal_(k);
    ghostStart_(k + 1) = ghostStart_(k) + blocks - ghostFirst_(k);
  }
  ghostColumn_ = HostOrdinals("hooke::BlockGaussSeidel::ghostColumn", ghostStart_(nodes_));
  for (LocalOrdinal k = 0; k < nodes_; ++k)
    for (LocalOrdinal g = ghostStart_(k); g < ghostStart_(k + 1); ++g)
      ghostColumn_(g) = columns(rows(kDim * k) + kDim * (ghostFirst_(k) + g - ghostStart_(k)));
  ghost_ = HostValues("hooke::BlockGaussSeidel::ghost",
                      kBlock * static_cast<size_t>(ghostStart_(nodes_)));
  lowerColumn_ = HostOrdinals("hooke::BlockGaussSeidel::lowerColumn", lowerStart_(nodes_));
  for (LocalOrdinal k = 0; k < nodes_; ++k)
    for (LocalOrdinal c = 0; c < diagonal_(k); ++c)
      lowerColumn_(lowerStart_(k) + c) = columns(rows(kDim * k) + kDim * c);
  lower_ = HostValues("hooke::BlockGaussSeidel::lower",
                      kBlock * static_cast<size_t>(lowerStart_(nodes_)));
  inverse_ = HostValues("hooke::BlockGaussSeidel::inverse", kBlock * static_cast<size_t>(nodes_));
  block_ = HostValues("hooke::BlockGaussSeidel::block", kBlock * static_cast<size_t>(nodes_));
  scatter_.resize(static_cast<size_t>(numRows));
}

void BlockGaussSeidel::compute() {
  computed_ = false;
  GlobalOrdinal singular = std::numeric_limits<GlobalOrdinal>::max();
  const auto local = matrix_->getLocalMatrixHost();
  const auto rows = local.graph.row_map;
  const auto values = local.values;
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    for (LocalOrdinal c = 0; c < diagonal_(k); ++c)
      for (int a = 0; a < kDim; ++a)
        for (int b = 0; b < kDim; ++b)
          lower_(kBlock * static_cast<size_t>(lowerStart_(k) + c) + kDim * a + b) =
              values(rows(kDim * k + a) + kDim * c + b);
    for (LocalOrdinal g = ghostStart_(k); g < ghostStart_(k + 1); ++g)
      for (int a = 0; a < kDim; ++a)
        for (int b = 0; b < kDim; ++b)
          ghost_(kBlock * static_cast<size_t>(g) + kDim * a + b) =
              values(rows(kDim * k + a) + kDim * (ghostFirst_(k) + g - ghostStart_(k)) + b);
    double d[kDim][kDim];
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b) {
        d[a][b] = values(rows(kDim * k + a) + kDim * diagonal_(k) + b);
        block_(kBlock * static_cast<size_t>(k) + kDim * a + b) = d[a][b];
      }
    const double c00 = d[1][1] * d[2][2] - d[1][2] * d[2][1];
    const double c01 = d[1][2] * d[2][0] - d[1][0] * d[2][2];
    const double c02 = d[1][0] * d[2][1] - d[1][1] * d[2][0];
    const double det = d[0][0] * c00 + d[0][1] * c01 + d[0][2] * c02;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) {
      const GlobalOrdinal node = matrix_->getRowMap()->getGlobalElement(kDim * k) / kDim;
      singular = std::min(singular, node);
      continue;
    }
    double* inv = &inverse_(kBlock * static_cast<size_t>(k));
    inv[0] = c00 / det;
    inv[1] = (d[0][2] * d[2][1] - d[0][1] * d[2][2]) / det;
    inv[2] = (d[0][1] * d[1][2] - d[0][2] * d[1][1]) / det;
    inv[3] = c01 / det;
    inv[4] = (d[0][0] * d[2][2] - d[0][2] * d[2][0]) / det;
    inv[5] = (d[0][2] * d[1][0] - d[0][0] * d[1][2]) / det;
    inv[6] = c02 / det;
    inv[7] = (d[0][1] * d[2][0] - d[0][0] * d[2][1]) / det;
    inv[8] = (d[0][0] * d[1][1] - d[0][1] * d[1][0]) / det;
  }
  // Every rank learns of a singular block, so that all of them fail the solve (one rank alone
  // throwing left the others waiting in the next collective).
  GlobalOrdinal first = singular;
  Teuchos::reduceAll(*matrix_->getComm(), Teuchos::REDUCE_MIN, singular, Teuchos::outArg(first));
  if (first != std::numeric_limits<GlobalOrdinal>::max())
    throw std::runtime_error("Block Gauss-Seidel: the diagonal block of node " +
                             std::to_string(first) + " is singular");
  computed_ = true;
}

void BlockGaussSeidel::forward(const double* b, const double* t, const double* ghosts,
                               double* y) const {
  const double* blocks = lower_.data();
  const LocalOrdinal* columns = lowerColumn_.data();
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    double s[kDim] = {b[kDim * k], b[kDim * k + 1], b[kDim * k + 2]};
    double p[kDim];
    if (t) {
      multiply(&block_(kBlock * static_cast<size_t>(k)), t + kDim * k, p);
      for (int a = 0; a < kDim; ++a) s[a] -= p[a];
    }
    if (ghosts)
      for (LocalOrdinal g = ghostStart_(k); g < ghostStart_(k + 1); ++g) {
        multiply(&ghost_(kBlock * static_cast<size_t>(g)), ghosts + ghostColumn_(g), p);
        for (int a = 0; a < kDim; ++a) s[a] += p[a];
      }
    for (LocalOrdinal e = lowerStart_(k); e < lowerStart_(k + 1); ++e) {
      multiply(blocks + kBlock * static_cast<size_t>(e), y + columns[e], p);
      for (int a = 0; a < kDim; ++a) s[a] -= p[a];
    }
    multiply(&inverse_(kBlock * static_cast<size_t>(k)), s, y + kDim * k);
  }
}

void BlockGaussSeidel::backward(const double* v, double* t) const {
  double* sum = scatter_.data();
  std::fill(scatter_.begin(), scatter_.end(), 0.0);
  for (LocalOrdinal k = nodes_ - 1; k >= 0; --k) {
    const double s[kDim] = {v[kDim * k] - sum[kDim * k], v[kDim * k + 1] - sum[kDim * k + 1],
                            v[kDim * k + 2] - sum[kDim * k + 2]};
    multiply(&inverse_(kBlock * static_cast<size_t>(k)), s, t + kDim * k);
    scatterTransposed(lower_.data(), lowerColumn_.data(), lowerStart_(k), lowerStart_(k + 1),
                      t + kDim * k, sum);
  }
}

void BlockGaussSeidel::sweep(const double* b, double* z) const {
  forward(b, nullptr, nullptr, z);  // (D + L) y = b, y kept in z
  // Backward: (D + U) z = D y, that is z_k = y_k - D_k^-1 (U z)_k (one product with D less
  // than backward(D y)).
  double* sum = scatter_.data();
  std::fill(scatter_.begin(), scatter_.end(), 0.0);
  for (LocalOrdinal k = nodes_ - 1; k >= 0; --k) {
    double correction[kDim];
    multiply(&inverse_(kBlock * static_cast<size_t>(k)), sum + kDim * k, correction);
    for (int a = 0; a < kDim; ++a) z[kDim * k + a] -= correction[a];
    scatterTransposed(lower_.data(), lowerColumn_.data(), lowerStart_(k), lowerStart_(k + 1),
                      z + kDim * k, sum);
  }
}

void BlockGaussSeidel::apply(const MV& X, MV& Y, Teuchos::ETransp, Scalar alpha,
                             Scalar beta) const {
  if (!computed_) throw std::logic_error("BlockGaussSeidel::apply before compute()");
  // The sweep reads b[k] before it writes z[k], so X and Y may be the same vectors.
  const auto into = [&](MV& z) {
    const auto x = X.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto out = z.getLocalViewHost(Tpetra::Access::ReadWrite);
    if (nodes_ > 0)
      for (size_t j = 0; j < X.getNumVectors(); ++j) sweep(&x(0, j), &out(0, j));
  };
  if (alpha == 1.0 && beta == 0.0) {
    into(Y);
  } else {
    MV z(Y.getMap(), Y.getNumVectors(), false);
    into(z);
    Y.update(alpha, z, beta);
  }
}

template <class Each>
void BlockGaussSeidel::columns(const MV& X, MV& Y, Each each) const {
  if (!computed_) throw std::logic_error("BlockGaussSeidel: applied before compute()");
  const auto x = X.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto y = Y.getLocalViewHost(Tpetra::Access::ReadWrite);
  if (nodes_ > 0)
    for (size_t j = 0; j < X.getNumVectors(); ++j) each(&x(0, j), &y(0, j));
}

void BlockGaussSeidel::lowerSolve(const MV& X, MV& Y) const {
  columns(X, Y, [&](const double* b, double* out) { forward(b, nullptr, nullptr, out); });
}

void BlockGaussSeidel::upperSolve(const MV& X, MV& Y) const {
  columns(X, Y, [&](const double* v, double* out) { backward(v, out); });
}

void BlockGaussSeidel::diagonalProduct(const MV& X, MV& Y) const {
  columns(X, Y, [&](const double* x, double* y) {
    for (LocalOrdinal k = 0; k < nodes_; ++k)
      multiply(&block_(kBlock * static_cast<size_t>(k)), x + kDim * k, y + kDim * k);
  });
}

void BlockGaussSeidel::transformedProduct(const MV& X, MV& Y) const {
  if (!computed_) throw std::logic_error("BlockGaussSeidel: applied before compute()");
  const auto importer = matrix_->getGraph()->getImporter();
  if (owned_.is_null() || owned_->getNumVectors() != X.getNumVectors()) {
    owned_ = Teuchos::rcp(new MV(matrix_->getRowMap(), X.getNumVectors(), false));
    if (!importer.is_null())
      overlap_ = Teuchos::rcp(new MV(matrix_->getColMap(), X.getNumVectors(), false));
  }
  upperSolve(X, *owned_);
  // C t needs t at the ghost nodes: the one halo exchange of an iteration, as in a product
  // with A.
  if (!importer.is_null()) overlap_->doImport(*owned_, *importer, Tpetra::INSERT);
  const auto x = X.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto t = owned_->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto halo =
      importer.is_null() ? decltype(t)() : overlap_->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto y = Y.getLocalViewHost(Tpetra::Access::ReadWrite);
  if (nodes_ == 0) return;
  for (size_t j = 0; j < X.getNumVectors(); ++j) {
    forward(&x(0, j), &t(0, j), importer.is_null() ? nullptr : &halo(0, j), &y(0, j));
    for (LocalOrdinal i = 0; i < kDim * nodes_; ++i) y(i, j) += t(i, j);
  }
}

BlockGaussSeidelProduct::BlockGaussSeidelProduct(Teuchos::RCP<const BlockGaussSeidel> sgs,
                                                 Kind kind)
    : sgs_(std::move(sgs)), kind_(kind) {}

void BlockGaussSeidelProduct::apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp,
                                    Scalar alpha, Scalar beta) const {
  const auto into = [&](MultiVector& out) {
    if (kind_ == Kind::Transformed)
      sgs_->transformedProduct(X, out);
    else
      sgs_->diagonalProduct(X, out);
  };
  if (alpha == 1.0 && beta == 0.0 && &X != &Y) {
    into(Y);
  } else {
    MultiVector z(Y.getMap(), Y.getNumVectors(), false);
    into(z);
    Y.update(alpha, z, beta);
  }
}

}  // namespace hooke
