// Hooke's block Gauss-Seidel preconditioner against its definition: z = M^-1 b with
// M = (D + L) D^-1 (D + U) over 3x3 node blocks of each rank's own rows. M z is rebuilt here
// from the matrix rows (D^-1 by Gaussian elimination, not the preconditioner's cofactors), on a
// Newton matrix of a random network in tension (its 3x3 blocks well conditioned, so round-off
// stays small), with pins and ghosts (1 and 2 ranks). Then Eisenstat's trick: its products
// against the same rebuilt triangles and Tpetra's product with A, and CG through it against CG
// with the sweep as Belos's preconditioner. Last, the lower blocks a run on them keeps
// (assembly/block_jacobian.hpp) against the point matrix: the same blocks bit for bit, its
// product, row sums and bound, and the same sweeps in place as on the point matrix's copy.

#include "hooke/network/network_block.hpp"
#include "hooke/problem/discretize.hpp"
#include "hooke/solvers/block_gauss_seidel.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_matrix.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <utility>

namespace {

using namespace hooke;
using Block = std::array<std::array<double, 3>, 3>;

/// x = B^-1 w by elimination with partial pivoting.
std::array<double, 3> solveBlock(Block B, std::array<double, 3> w) {
  for (int c = 0; c < 3; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::abs(B[r][c]) > std::abs(B[pivot][c])) pivot = r;
    std::swap(B[c], B[pivot]);
    std::swap(w[c], w[pivot]);
    for (int r = c + 1; r < 3; ++r) {
      const double f = B[r][c] / B[c][c];
      for (int k = c; k < 3; ++k) B[r][k] -= f * B[c][k];
      w[r] -= f * w[c];
    }
  }
  std::array<double, 3> x{};
  for (int r = 2; r >= 0; --r) {
    double s = w[r];
    for (int k = r + 1; k < 3; ++k) s -= B[r][k] * x[k];
    x[r] = s / B[r][r];
  }
  return x;
}

/// (D + U) x, (D + L) x or D x on this rank's rows (ghost columns are not in this rank's M).
std::vector<double> part(const CrsMatrix& J, const std::vector<double>& x, bool upper, bool lower) {
  const auto local = J.getLocalMatrixHost();
  const LocalOrdinal rows = local.numRows();
  std::vector<double> y(rows, 0.0);
  for (LocalOrdinal i = 0; i < rows; ++i)
    for (auto e = local.graph.row_map(i); e < local.graph.row_map(i + 1); ++e) {
      const LocalOrdinal c = local.graph.entries(e);
      if (c >= rows) continue;
      const bool inUpper = c / 3 > i / 3, inLower = c / 3 < i / 3;
      if ((inUpper && upper) || (inLower && lower) || c / 3 == i / 3)
        y[i] += local.values(e) * x[c];
    }
  return y;
}

/// M z on this rank's rows: w = (D + U) z, v = D^-1 w, then (D + L) v.
std::vector<double> applyM(const CrsMatrix& J, const std::vector<double>& z) {
  const auto local = J.getLocalMatrixHost();
  const LocalOrdinal rows = local.numRows(), nodes = rows / 3;
  const auto diagonal = [&](LocalOrdinal k) {
    Block D{};
    for (int a = 0; a < 3; ++a)
      for (auto e = local.graph.row_map(3 * k + a); e < local.graph.row_map(3 * k + a + 1); ++e)
        if (local.graph.entries(e) / 3 == k) D[a][local.graph.entries(e) % 3] = local.values(e);
    return D;
  };
  const auto w = part(J, z, true, false);
  std::vector<double> v(rows);
  for (LocalOrdinal k = 0; k < nodes; ++k) {
    const auto x = solveBlock(diagonal(k), {w[3 * k], w[3 * k + 1], w[3 * k + 2]});
    for (int a = 0; a < 3; ++a) v[3 * k + a] = x[a];
  }
  return part(J, v, false, true);
}

/// max |a - b| / max |b| over every rank.
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b,
                          const Teuchos::Comm<int>& comm) {
  double local[2] = {0, 0}, global[2];
  for (size_t i = 0; i < b.size(); ++i) {
    local[0] = std::max(local[0], std::abs(a[i] - b[i]));
    local[1] = std::max(local[1], std::abs(b[i]));
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 2, local, global);
  return global[0] / global[1];
}

std::vector<double> values(const Vector& v) {
  const auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}

class BlockGaussSeidelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    comm_ = Teuchos::DefaultComm<int>::getComm();
    dir_ = std::make_unique<test::ScratchDir>("block-gauss-seidel", *comm_);
    const auto xml = dir_->write("scene.xml", test::sceneXml(R"xml(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Random Network"/>
        <Parameter name="Number of Nodes" type="int" value="80"/>
        <Parameter name="Neighbours" type="int" value="6"/>
        <Parameter name="Stiffness" type="double" value="10"/>
        <Parameter name="Maximum Stiffness" type="double" value="1000"/>
        <Parameter name="Rest Length Factor" type="double" value="0.8"/>
        <Parameter name="Position Jitter" type="double" value="0.2"/>
        <Parameter name="Seed" type="int" value="5"/>
      </ParameterList>
      <Parameter name="Node Mass" type="double" value="0.01"/>
      <ParameterList name="Effects">
        <ParameterList name="Pinned Nodes">
          <Parameter name="Nodes" type="Array(int)" value="{0, 41, 79}"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>)xml"));
    scene_ = std::make_unique<Scene>(loadScene(xml, SceneOptions(), *comm_));
    Discretization discretization =
        discretize(NetworkBlock(*scene_->block),
                   scene_->params->sublist("Scene").sublist("Effects"), comm_, dir_->path(), xml);
    network_ = std::move(discretization.network);
    problem_ = discretization.problem;
    x_ = Teuchos::rcp(new Vector(network_->dofMap()));
    // The owned dofs in order are the first values of the network's positions.
    for (size_t i = 0; i < network_->dofMap()->getNodeNumElements(); ++i)
      x_->replaceLocalValue(static_cast<LocalOrdinal>(i), discretization.values.positions[i]);
    problem_->setStep(*x_, *x_, {0.05 * 0.05, 20.0, 0.05});  // h^2 S / M up to 250
    J_ = problem_->createMatrix();
    problem_->evaluate(*x_, nullptr, J_.get());
  }

  /// A vector that differs between ranks and seeds.
  Vector wave(double seed) const {
    Vector b(network_->dofMap());
    const auto& map = *network_->dofMap();
    for (size_t i = 0; i < map.getNodeNumElements(); ++i)
      b.replaceLocalValue(static_cast<LocalOrdinal>(i),
                          std::sin(seed * static_cast<double>(map.getGlobalElement(i)) + 1));
    return b;
  }

  /// J x = b by the default solver, the trick on or off, from x (zero unless given) to
  /// `tolerance` relative to ||b|| (or to ||b - J x0|| when `fromInitial`).
  struct Solved {
    Thyra::SolveStatus<double> status;
    double residual;  ///< ||b - J x|| over that norm
    int iterations;
  };
  Solved solve(bool eisenstat, double tolerance, const Vector& b, Vector& x,
               bool fromInitial = false) const {
    auto params = *defaultLinearSolverParameters();
    params.sublist("Preconditioner Types")
        .sublist("Block Gauss-Seidel")
        .set("Eisenstat Trick", eisenstat);
    const auto factory = buildLinearSolverFactory(params, *comm_);
    const auto lows = factory->createOp();
    const auto op = Thyra::createConstLinearOp(
        Teuchos::rcp_implicit_cast<const BlockGaussSeidel::Operator>(J_.getConst()));
    Thyra::initializeOp(*factory, op, lows.ptr());
    Vector r(b, Teuchos::Copy);
    J_->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
    const double scale = fromInitial ? r.norm2() : b.norm2();
    const Thyra::SolveCriteria<double> criteria(
        Thyra::SolveMeasureType(
            Thyra::SOLVE_MEASURE_NORM_RESIDUAL,
            fromInitial ? Thyra::SOLVE_MEASURE_NORM_INIT_RESIDUAL : Thyra::SOLVE_MEASURE_NORM_RHS),
        tolerance);
    Solved solved;
    solved.status = Thyra::solve<double>(
        *lows, Thyra::NOTRANS, *Thyra::createConstVector(Teuchos::rcpFromRef(b).getConst()),
        Thyra::createVector(Teuchos::rcpFromRef(x)).ptr(), Teuchos::constPtr(criteria));
    Tpetra::deep_copy(r, b);
    J_->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
    solved.residual = r.norm2() / scale;
    solved.iterations = solved.status.extraParameters->get("Iteration Count", -1);
    return solved;
  }

  /// Tpetra's operator contract for P, given `Px` = P x: Y = beta Y + alpha P X, and X may
  /// be Y.
  static void expectScaledAndAliasedApply(const BlockGaussSeidel::Operator& P, const Vector& x,
                                          const Vector& Px, const Vector& other) {
    Vector y(other, Teuchos::Copy);
    P.apply(x, y, Teuchos::NO_TRANS, 2.0, -3.0);
    y.update(-2.0, Px, 3.0, other, 1.0);
    EXPECT_LT(y.normInf(), 1e-12 * Px.normInf());
    Tpetra::deep_copy(y, x);
    P.apply(y, y);
    y.update(-1.0, Px, 1.0);
    EXPECT_LT(y.normInf(), 1e-14 * Px.normInf());
  }

  /// max |M (M^-1 b) - b| / max |b| for a b that differs between ranks and calls.
  double identityError(const BlockGaussSeidel& sgs, double seed) const {
    Vector b = wave(seed), z(network_->dofMap());
    sgs.apply(b, z);
    const auto Mz = applyM(*J_, values(z));
    const auto bv = values(b);
    double error = 0, size = 0;
    for (size_t i = 0; i < bv.size(); ++i) {
      error = std::max(error, std::abs(Mz[i] - bv[i]));
      size = std::max(size, std::abs(bv[i]));
    }
    return error / size;
  }

  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  std::unique_ptr<test::ScratchDir> dir_;
  std::unique_ptr<Scene> scene_;
  std::shared_ptr<const DistributedNetwork> network_;
  Teuchos::RCP<StepProblem> problem_;
  Teuchos::RCP<Vector> x_;
  Teuchos::RCP<CrsMatrix> J_;
};

TEST_F(BlockGaussSeidelTest, InvertsItsDefinition) {
  BlockGaussSeidel sgs(J_);
  sgs.compute();
  EXPECT_LT(identityError(sgs, 0.37), 1e-12);
  EXPECT_LT(identityError(sgs, 1.91), 1e-12);
}

TEST_F(BlockGaussSeidelTest, IsSymmetricPositiveAndScales) {
  BlockGaussSeidel sgs(J_);
  sgs.compute();
  Vector a(network_->dofMap()), b(network_->dofMap()), Ma(network_->dofMap()),
      Mb(network_->dofMap());
  a.randomize();
  b.randomize();
  sgs.apply(a, Ma);
  sgs.apply(b, Mb);
  EXPECT_NEAR(a.dot(Mb), b.dot(Ma), 1e-12 * std::abs(a.dot(Mb)));
  EXPECT_GT(a.dot(Ma), 0);
  expectScaledAndAliasedApply(sgs, a, Ma, b);
}

TEST_F(BlockGaussSeidelTest, ComputeFollowsNewValuesOnTheSameGraph) {
  BlockGaussSeidel sgs(J_);
  sgs.compute();
  Vector moved(*x_, Teuchos::Copy);
  {
    const auto h = moved.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (size_t i = 0; i < h.extent(0); ++i) h(i, 0) += 0.02 * std::cos(3.0 * i);
  }
  problem_->evaluate(moved, nullptr, J_.get());
  EXPECT_GT(identityError(sgs, 0.37), 1e-6);  // the old inverses no longer fit
  sgs.compute();
  EXPECT_LT(identityError(sgs, 0.37), 1e-12);
}

TEST_F(BlockGaussSeidelTest, RefusesOtherLayoutsAndSingularBlocks) {
  // A point matrix whose rows are not in node triplets.
  const auto map =
      Teuchos::rcp(new Map(4 * comm_->getSize(), 0, comm_, Tpetra::GloballyDistributed));
  auto graph = Teuchos::rcp(new CrsGraph(map, 1));
  for (size_t k = 0; k < map->getNodeNumElements(); ++k) {
    const GlobalOrdinal i = map->getGlobalElement(k);
    graph->insertGlobalIndices(i, 1, &i);
  }
  graph->fillComplete();
  const auto point = Teuchos::rcp(new CrsMatrix(graph));
  EXPECT_THROW(BlockGaussSeidel{point}, std::invalid_argument);

  J_->resumeFill();
  J_->setAllToScalar(0.0);
  J_->fillComplete();
  BlockGaussSeidel sgs(J_);
  EXPECT_THROW(sgs.compute(), std::runtime_error);
  Vector b(network_->dofMap()), z(network_->dofMap());
  EXPECT_THROW(sgs.apply(b, z), std::logic_error);
}

TEST_F(BlockGaussSeidelTest, EisenstatProductsInvertTheirTrianglesAndSplitA) {
  BlockGaussSeidel sgs(J_);
  sgs.compute();
  const Vector v = wave(0.53);
  Vector t(network_->dofMap()), w(network_->dofMap()), At(network_->dofMap());
  sgs.upperSolve(v, t);
  EXPECT_LT(relativeDifference(part(*J_, values(t), true, false), values(v), *comm_), 1e-13);
  sgs.lowerSolve(v, w);
  EXPECT_LT(relativeDifference(part(*J_, values(w), false, true), values(v), *comm_), 1e-13);
  sgs.diagonalProduct(v, w);
  EXPECT_LT(relativeDifference(values(w), part(*J_, values(v), false, false), *comm_), 1e-15);
  // Â v = (D + L)^-1 A (D + U)^-1 v, A's product by Tpetra, with the ghost columns.
  J_->apply(t, At);
  Vector expected(network_->dofMap()), transformed(network_->dofMap());
  sgs.lowerSolve(At, expected);
  BlockGaussSeidelProduct product(Teuchos::rcpFromRef(sgs),
                                  BlockGaussSeidelProduct::Kind::Transformed);
  product.apply(v, transformed);
  EXPECT_LT(relativeDifference(values(transformed), values(expected), *comm_), 1e-12);
  // Symmetric, as CG needs: u . Â v = v . Â u.
  const Vector u = wave(1.37);
  Vector transformedU(network_->dofMap());
  product.apply(u, transformedU);
  EXPECT_NEAR(u.dot(transformed), v.dot(transformedU), 1e-12 * std::abs(u.dot(transformed)));
  expectScaledAndAliasedApply(product, v, transformed, u);
}

TEST_F(BlockGaussSeidelTest, CgWithTheTrickMeetsItsToleranceOnAInTheSweepsIterations) {
  const Vector b = wave(0.71);
  for (const double tolerance : {1e-4, 1e-10}) {
    Vector x(network_->dofMap()), plainX(network_->dofMap());
    const auto trick = solve(true, tolerance, b, x);
    const auto plain = solve(false, tolerance, b, plainX);
    EXPECT_EQ(trick.status.solveStatus, Thyra::SOLVE_STATUS_CONVERGED);
    EXPECT_LE(trick.residual, tolerance);
    // It reports ||b - A x|| / ||b||, not the transformed system's residual.
    EXPECT_NEAR(trick.status.achievedTol, trick.residual, 1e-6 * trick.residual);
    EXPECT_GT(trick.iterations, 0);
    EXPECT_LE(std::abs(trick.iterations - plain.iterations), 2 + plain.iterations / 10)
        << trick.iterations << " against " << plain.iterations;
  }
}

TEST_F(BlockGaussSeidelTest, CgWithTheTrickStartsFromTheGuessItIsGiven) {
  const Vector b = wave(0.29);
  Vector x = wave(2.3);
  const auto solved = solve(true, 1e-8, b, x, true);
  EXPECT_EQ(solved.status.solveStatus, Thyra::SOLVE_STATUS_CONVERGED);
  EXPECT_LE(solved.residual, 1e-8);
  EXPECT_NEAR(solved.status.achievedTol, solved.residual, 1e-6 * solved.residual);
}

TEST_F(BlockGaussSeidelTest, TheLowerBlocksAreThePointMatrixsBlocks) {
  const auto blocks = problem_->createBlockJacobian();
  problem_->evaluate(*x_, nullptr, *blocks);
  const auto local = J_->getLocalMatrixHost();
  const auto& b = blocks->blocks();
  const LocalOrdinal nodes = local.numRows() / 3;
  ASSERT_EQ(b.lower.extent(0), static_cast<size_t>(nodes));
  // entry(k, a, column) of the point matrix, or NaN where it has no such entry.
  const auto point = [&](LocalOrdinal row, LocalOrdinal column) {
    for (auto e = local.graph.row_map(row); e < local.graph.row_map(row + 1); ++e)
      if (local.graph.entries(e) == column) return local.values(e);
    return std::nan("");
  };
  int mismatches = 0, ghosts = 0;
  double asymmetry = 0, largest = 0;
  size_t stored = 0, entries = 0;
  for (LocalOrdinal k = 0; k < nodes; ++k) {
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c)
        mismatches += !(b.diagonal(9 * k + 3 * a + c) == point(3 * k + a, 3 * k + c));
    for (LocalOrdinal e = b.start(k); e < b.start(k + 1); ++e, ++stored) {
      ghosts += b.column(e) >= local.numRows();
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
          const double value = b.values(9 * e + 3 * a + c);
          mismatches += !(value == point(3 * k + a, b.column(e) + c));
          // Left of the diagonal: the block right of it in the column's rows is its
          // transpose, to round-off (a link law's block is symmetric to an ulp or two).
          if (e < b.start(k) + b.lower(k))
            asymmetry = std::max(asymmetry, std::abs(value - point(b.column(e) + c, 3 * k + a)));
          largest = std::max(largest, std::abs(value));
        }
    }
    entries += local.graph.row_map(3 * k + 1) - local.graph.row_map(3 * k);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(largest, 0);
  EXPECT_LT(asymmetry, 1e-15 * largest);
  // Stored apart from the diagonal: the blocks left of it (half of the owned off-diagonal ones)
  // and the ghost columns'.
  EXPECT_EQ(2 * (stored - ghosts) + nodes + ghosts, entries / 3);
  if (comm_->getSize() > 1) {
    int anyGhosts = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, ghosts > 0 ? 1 : 0, Teuchos::outArg(anyGhosts));
    EXPECT_EQ(anyGhosts, 1);
  }

  // The product, Gershgorin's row sums and the bound from them, against the point matrix's.
  const Vector v = wave(0.83);
  Vector Jv(network_->dofMap()), Bv(network_->dofMap());
  J_->apply(v, Jv);
  blocks->apply(v, Bv);
  EXPECT_LT(relativeDifference(values(Bv), values(Jv), *comm_), 1e-14);
  const Vector other = wave(1.13);
  expectScaledAndAliasedApply(*blocks, v, Bv, other);
  Vector pointSums(network_->dofMap()), blockSums(network_->dofMap());
  absoluteRowSums(*J_, pointSums);
  blocks->absoluteRowSums(blockSums);
  EXPECT_LT(relativeDifference(values(blockSums), values(pointSums), *comm_), 1e-14);
  const double bound = problem_->frequencyBound(*J_);
  EXPECT_GT(bound, 0);
  EXPECT_NEAR(problem_->frequencyBound(*blocks), bound, 1e-14 * bound);

  // The sweeps in place on the store are the sweeps on the point matrix's copy, bit for bit.
  BlockGaussSeidel copied(J_), inPlace(blocks, BlockGaussSeidel::InPlace{});
  copied.compute();
  inPlace.compute();
  using Product = std::function<void(const BlockGaussSeidel&, Vector&)>;
  const auto same = [&](const char* what, const Product& product) {
    Vector z1(network_->dofMap()), z2(network_->dofMap());
    product(copied, z1);
    product(inPlace, z2);
    const auto a = values(z1), c = values(z2);
    int differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += !(a[i] == c[i]);
    EXPECT_EQ(differ, 0) << what;
  };
  same("sweep", [&](const BlockGaussSeidel& p, Vector& z) { p.apply(v, z); });
  same("lower solve", [&](const BlockGaussSeidel& p, Vector& z) { p.lowerSolve(v, z); });
  same("upper solve", [&](const BlockGaussSeidel& p, Vector& z) { p.upperSolve(v, z); });
  same("transformed product",
       [&](const BlockGaussSeidel& p, Vector& z) { p.transformedProduct(v, z); });
}

}  // namespace
