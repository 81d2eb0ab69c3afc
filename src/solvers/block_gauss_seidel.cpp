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

BlockGaussSeidel::BlockGaussSeidel(Teuchos::RCP<const Matrix> matrix)
    : op_(matrix), matrix_(std::move(matrix)) {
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
  columnMap_ = matrix_->getColMap();
  importer_ = matrix_->getGraph()->getImporter();
  nodes_ = numRows / kDim;
  blocks_.start = HostOrdinals("hooke::BlockGaussSeidel::start", nodes_ + 1);
  blocks_.lower = HostOrdinals("hooke::BlockGaussSeidel::lower", nodes_);
  ghostFirst_ = HostOrdinals("hooke::BlockGaussSeidel::ghostFirst", nodes_);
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
    LocalOrdinal diagonal = -1;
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
      if (first == kDim * k) diagonal = c;
      if (first >= numRows && ghostFirst_(k) == blocks) ghostFirst_(k) = c;
    }
    if (diagonal < 0) fail("node " + std::to_string(k) + " has no diagonal block");
    blocks_.lower(k) = diagonal;
    blocks_.start(k + 1) = blocks_.start(k) + diagonal + blocks - ghostFirst_(k);
  }
  blocks_.column = HostOrdinals("hooke::BlockGaussSeidel::column", blocks_.start(nodes_));
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    LocalOrdinal e = blocks_.start(k);
    const auto blocks = static_cast<LocalOrdinal>((rows(kDim * k + 1) - rows(kDim * k)) / kDim);
    for (LocalOrdinal c = 0; c < blocks; ++c)
      if (c < blocks_.lower(k) || c >= ghostFirst_(k))
        blocks_.column(e++) = columns(rows(kDim * k) + kDim * c);
  }
  blocks_.diagonal =
      HostValues("hooke::BlockGaussSeidel::diagonal", kBlock * static_cast<size_t>(nodes_));
  blocks_.values = HostValues("hooke::BlockGaussSeidel::values",
                              kBlock * static_cast<size_t>(blocks_.start(nodes_)));
  inverse_ = HostValues("hooke::BlockGaussSeidel::inverse", kBlock * static_cast<size_t>(nodes_));
  scatter_.resize(static_cast<size_t>(numRows));
}

BlockGaussSeidel::BlockGaussSeidel(Teuchos::RCP<const BlockJacobian> jacobian, InPlace)
    : op_(jacobian),
      columnMap_(jacobian->columnMap()),
      importer_(jacobian->importer()),
      nodes_(static_cast<LocalOrdinal>(jacobian->blocks().lower.extent(0))),
      blocks_(jacobian->blocks()),
      inverse_("hooke::BlockGaussSeidel::inverse", kBlock * static_cast<size_t>(nodes_)) {
  scatter_.resize(kDim * static_cast<size_t>(nodes_));
}

void BlockGaussSeidel::compute() {
  computed_ = false;
  if (!matrix_.is_null()) {
    const auto local = matrix_->getLocalMatrixHost();
    const auto rows = local.graph.row_map;
    const auto values = local.values;
    for (LocalOrdinal k = 0; k < nodes_; ++k) {
      LocalOrdinal e = blocks_.start(k);
      const auto blocks = static_cast<LocalOrdinal>((rows(kDim * k + 1) - rows(kDim * k)) / kDim);
      for (LocalOrdinal c = 0; c < blocks; ++c) {
        if (c > blocks_.lower(k) && c < ghostFirst_(k)) continue;
        double* to = c == blocks_.lower(k) ? &blocks_.diagonal(kBlock * static_cast<size_t>(k))
                                           : &blocks_.values(kBlock * static_cast<size_t>(e++));
        for (int a = 0; a < kDim; ++a)
          for (int b = 0; b < kDim; ++b)
            to[kDim * a + b] = values(rows(kDim * k + a) + kDim * c + b);
      }
    }
  }
  GlobalOrdinal singular = std::numeric_limits<GlobalOrdinal>::max();
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    const double* D = diagonalBlock(k);
    double d[kDim][kDim];
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b) d[a][b] = D[kDim * a + b];
    const double c00 = d[1][1] * d[2][2] - d[1][2] * d[2][1];
    const double c01 = d[1][2] * d[2][0] - d[1][0] * d[2][2];
    const double c02 = d[1][0] * d[2][1] - d[1][1] * d[2][0];
    const double det = d[0][0] * c00 + d[0][1] * c01 + d[0][2] * c02;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) {
      const GlobalOrdinal node = op_->getRangeMap()->getGlobalElement(kDim * k) / kDim;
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
  Teuchos::reduceAll(*op_->getRangeMap()->getComm(), Teuchos::REDUCE_MIN, singular,
                     Teuchos::outArg(first));
  if (first != std::numeric_limits<GlobalOrdinal>::max())
    throw std::runtime_error("Block Gauss-Seidel: the diagonal block of node " +
                             std::to_string(first) + " is singular");
  computed_ = true;
}

void BlockGaussSeidel::forward(const double* b, const double* t, const double* ghosts,
                               double* y) const {
  const double* values = blocks_.values.data();
  const LocalOrdinal* columns = blocks_.column.data();
  for (LocalOrdinal k = 0; k < nodes_; ++k) {
    const LocalOrdinal ghost = blocks_.start(k) + blocks_.lower(k);
    double s[kDim] = {b[kDim * k], b[kDim * k + 1], b[kDim * k + 2]};
    double p[kDim];
    if (t) {
      multiply(diagonalBlock(k), t + kDim * k, p);
      for (int a = 0; a < kDim; ++a) s[a] -= p[a];
    }
    if (ghosts)
      for (LocalOrdinal g = ghost; g < blocks_.start(k + 1); ++g) {
        multiply(values + kBlock * static_cast<size_t>(g), ghosts + columns[g], p);
        for (int a = 0; a < kDim; ++a) s[a] += p[a];
      }
    for (LocalOrdinal e = blocks_.start(k); e < ghost; ++e) {
      multiply(values + kBlock * static_cast<size_t>(e), y + columns[e], p);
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
    scatterTransposed(blocks_.values.data(), blocks_.column.data(), blocks_.start(k),
                      blocks_.start(k) + blocks_.lower(k), t + kDim * k, sum);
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
    scatterTransposed(blocks_.values.data(), blocks_.column.data(), blocks_.start(k),
                      blocks_.start(k) + blocks_.lower(k), z + kDim * k, sum);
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
      multiply(diagonalBlock(k), x + kDim * k, y + kDim * k);
  });
}

void BlockGaussSeidel::transformedProduct(const MV& X, MV& Y) const {
  if (!computed_) throw std::logic_error("BlockGaussSeidel: applied before compute()");
  const auto& importer = importer_;
  if (owned_.is_null() || owned_->getNumVectors() != X.getNumVectors()) {
    owned_ = Teuchos::rcp(new MV(op_->getDomainMap(), X.getNumVectors(), false));
    if (!importer.is_null()) overlap_ = Teuchos::rcp(new MV(columnMap_, X.getNumVectors(), false));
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
