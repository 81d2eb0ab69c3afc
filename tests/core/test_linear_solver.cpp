// The Ifpack2 preconditioner factory Hooke registers keeps the symbolic set-up of a matrix
// whose graph is fixed: a second Newton iteration on the same matrix with new values must
// only recompute, and the result must be the preconditioner a fresh build gives for the new
// values. Hooke's choice of default solver follows its rule's thresholds, and the MueLu list it
// chooses is the preset file's.

#include "hooke/solvers/linear_solver.hpp"

#include <gtest/gtest.h>
#include <Ifpack2_Preconditioner.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Thyra_BelosLinearOpWithSolve_decl.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>

namespace {

using namespace hooke;
using Preconditioner = Ifpack2::Preconditioner<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

/// A tridiagonal SPD matrix on a fixed graph: diagonal `d`, off-diagonals -1.
Teuchos::RCP<CrsMatrix> tridiagonal(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, int n) {
  const auto map = Teuchos::rcp(new Map(n, 0, comm, Tpetra::GloballyDistributed));
  auto graph = Teuchos::rcp(new CrsGraph(map, 3));
  for (size_t k = 0; k < map->getNodeNumElements(); ++k) {
    const GlobalOrdinal i = map->getGlobalElement(k);
    std::vector<GlobalOrdinal> cols;
    for (GlobalOrdinal j = i - 1; j <= i + 1; ++j)
      if (j >= 0 && j < n) cols.push_back(j);
    graph->insertGlobalIndices(i, cols.size(), cols.data());
  }
  graph->fillComplete();
  return Teuchos::rcp(new CrsMatrix(graph));
}

void setValues(CrsMatrix& A, double diagonal) {
  A.resumeFill();
  const auto& map = *A.getRowMap();
  for (size_t k = 0; k < map.getNodeNumElements(); ++k) {
    const GlobalOrdinal i = map.getGlobalElement(k);
    for (GlobalOrdinal j = i - 1; j <= i + 1; ++j) {
      const double v = j == i ? diagonal : -1.0;
      A.replaceGlobalValues(i, 1, &v, &j);
    }
  }
  A.fillComplete();
}

Teuchos::ParameterList rilukSolver(bool reuse) {
  Teuchos::ParameterList params = *defaultLinearSolverParameters();
  params.set("Preconditioner Type", "Ifpack2");
  auto& ifpack2 = params.sublist("Preconditioner Types").sublist("Ifpack2");
  ifpack2.set("Prec Type", "RILUK");
  ifpack2.remove("Ifpack2 Settings", false);
  ifpack2.sublist("Ifpack2 Settings").set("fact: iluk level-of-fill", 1);
  ifpack2.set("Reuse Symbolic Setup", reuse);
  return params;
}

/// The Ifpack2 preconditioner of a Belos solve Stratimikos initialised once for each of
/// `diagonals` in turn, on the same matrix object (as Newton does).
Teuchos::RCP<const Preconditioner> builtFor(CrsMatrix& A, bool reuse,
                                            std::initializer_list<double> diagonals) {
  const auto comm = A.getMap()->getComm();
  const auto factory = buildLinearSolverFactory(rilukSolver(reuse), *comm);
  const auto lows = factory->createOp();
  const auto thyraA = Thyra::createConstLinearOp(
      Teuchos::rcp_implicit_cast<
          const Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>>(
          Teuchos::rcpFromRef(A)));
  for (double d : diagonals) {
    setValues(A, d);
    Thyra::initializeOp(*factory, thyraA, lows.ptr());
  }
  // extract_prec() takes the preconditioner out of the solve: only at the end.
  auto& belos = dynamic_cast<Thyra::BelosLinearOpWithSolve<double>&>(*lows);
  const auto op = Teuchos::rcp_dynamic_cast<
      const Thyra::TpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>>(
      belos.extract_prec()->getUnspecifiedPrecOp(), true);
  return Teuchos::rcp_dynamic_cast<const Preconditioner>(op->getConstTpetraOperator(), true);
}

TEST(ReusingIfpack2Factory, NewValuesOnTheSameGraphOnlyRecompute) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const auto A = tridiagonal(comm, 200);
  for (const bool reuse : {true, false}) {
    const auto kept = builtFor(*A, reuse, {4.0, 2.5});
    EXPECT_EQ(kept->getNumInitialize(), 1);
    EXPECT_EQ(kept->getNumCompute(), reuse ? 2 : 1);
    // What it applies is what a fresh build for the new values applies, and not what one for
    // the old values does (so that the comparison can tell them apart).
    const auto fresh = builtFor(*A, false, {2.5});
    const auto old = builtFor(*A, false, {4.0});
    Vector x(A->getRowMap()), y(A->getRowMap()), z(A->getRowMap());
    x.randomize();
    kept->apply(x, y);
    fresh->apply(x, z);
    z.update(-1.0, y, 1.0);
    EXPECT_LT(z.normInf(), 1e-14 * y.normInf());
    old->apply(x, z);
    z.update(-1.0, y, 1.0);
    EXPECT_GT(z.normInf(), 1e-3 * y.normInf());
  }
}

TEST(LinearSolverChoice, TheMueLuListIsThePresetFile) {
  const auto file =
      Teuchos::getParametersFromXmlFile(HOOKE_PARAMS_DIR "/linear-solver/cg-muelu-unsmoothed.xml");
  EXPECT_TRUE(Teuchos::haveSameValuesSorted(*file, *mueLuLinearSolverParameters(), true))
      << *file << *mueLuLinearSolverParameters();
}

TEST(LinearSolverChoice, MueLuOnlyWhereEveryTermReachesItsThreshold) {
  int estimates = 0;
  const auto ratio = [&estimates](double r) {
    return [&estimates, r] {
      ++estimates;
      return r;
    };
  };
  const auto preconditioner = [](const LinearSolverChoice& c) {
    return c.params->get<std::string>("Preconditioner Type");
  };
  const auto mentions = [](const LinearSolverChoice& c, const std::string& text) {
    return c.reason.find(text) != std::string::npos;
  };
  const auto few = chooseLinearSolver(kMueLuNodes - 1, 1000, ratio(1000));
  EXPECT_EQ(preconditioner(few), "Block Gauss-Seidel");
  EXPECT_TRUE(mentions(few, "19999 nodes")) << few.reason;
  const auto narrow = chooseLinearSolver(1000000, 0.99 * kMueLuScale, ratio(1000));
  EXPECT_EQ(preconditioner(narrow), "Block Gauss-Seidel");
  EXPECT_TRUE(mentions(narrow, "17.82 links across")) << narrow.reason;
  // Neither needed the step's tangent.
  EXPECT_EQ(estimates, 0);
  EXPECT_EQ(few.stepRatio, 0);
  const auto brief = chooseLinearSolver(1000000, 1000, ratio(0.99 * kMueLuScale));
  EXPECT_EQ(preconditioner(brief), "Block Gauss-Seidel");
  EXPECT_EQ(brief.stepRatio, 0.99 * kMueLuScale);
  EXPECT_TRUE(mentions(brief, "17.82 times the explicit limit")) << brief.reason;
  // Each term above the threshold, together below it: (20^-2 + 20^-2)^(-1/2) = 14.14.
  const auto both = chooseLinearSolver(1000000, 20, ratio(20));
  EXPECT_EQ(preconditioner(both), "Block Gauss-Seidel");
  EXPECT_TRUE(mentions(both, "scale 14.14")) << both.reason;
  const auto large = chooseLinearSolver(kMueLuNodes, 100, ratio(100));
  EXPECT_EQ(preconditioner(large), "MueLu");
  EXPECT_TRUE(mentions(large, "scale 70.71")) << large.reason;
  EXPECT_TRUE(Teuchos::haveSameValues(*large.params, *mueLuLinearSolverParameters()));
  EXPECT_EQ(estimates, 3);
}

}  // namespace
