// The hard path is real: on the all-compressed case the exact Newton matrix at the first
// iterate is indefinite (a negative Rayleigh quotient, found here from its smallest eigenpair),
// so CG with the exact tangent must fail there, while the projected tangent is positive
// definite. tests/CMakeLists.txt then runs the case with Tangent = Exact (which must fail,
// cleanly) and with the default On Demand (which must pass). The direct solve that takes such
// a J, gathered on rank 0, is exact on any number of ranks.

#include "hooke/problem/discretize.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/root_direct_solver.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace hooke;

/// The smallest eigenvalue of J (dense, on one rank) and J's Rayleigh quotient at its
/// eigenvector, computed with a distributed apply.
std::pair<double, double> smallestEigenpair(CrsMatrix& J) {
  const auto map = J.getRowMap();
  const int n = static_cast<int>(map->getGlobalNumElements());
  std::vector<double> dense(static_cast<size_t>(n) * n, 0.0);
  Vector unit(map), column(map);
  for (int c = 0; c < n; ++c) {
    unit.putScalar(0.0);
    unit.replaceGlobalValue(c, 1.0);
    J.apply(unit, column);
    const auto all = test::gatherAll(column);
    for (int r = 0; r < n; ++r) dense[static_cast<size_t>(c) * n + r] = all[r];
  }
  std::vector<double> eigenvalues(n), work(3 * n);
  int info = 0;
  Teuchos::LAPACK<int, double>().SYEV('V', 'U', n, dense.data(), n, eigenvalues.data(), work.data(),
                                      static_cast<int>(work.size()), &info);
  EXPECT_EQ(info, 0);
  Vector v(map), Jv(map);
  for (size_t i = 0; i < map->getNodeNumElements(); ++i)
    v.replaceLocalValue(static_cast<LocalOrdinal>(i), dense[map->getGlobalElement(i)]);
  J.apply(v, Jv);
  return {eigenvalues[0], v.dot(Jv) / v.dot(v)};
}

/// The all-compressed case's problem at its first Newton iterate, and that iterate.
struct FirstIterate {
  FirstIterate()
      : comm(Teuchos::DefaultComm<int>::getComm()),
        scene(loadScene(HOOKE_TESTS_DIR "/hard/all_compressed/scene.xml", SceneOptions(), *comm)),
        // Its vertex and spring files reach the ranks as blocks.
        discretization(discretize(NetworkBlock(scene.block.value()), Teuchos::ParameterList(), comm,
                                  scene.directory, scene.path)),
        x(discretization.network->dofMap()) {
    // The owned dofs in order are the first values of the network's positions.
    const auto& initial = discretization.values.positions;
    for (size_t i = 0; i < discretization.network->dofMap()->getNodeNumElements(); ++i)
      x.replaceLocalValue(static_cast<LocalOrdinal>(i), initial[i]);
    const double dt = scene.params->sublist("Time Integration").get<double>("Time Step");
    // at rest: Z = Y = X^n, Newton's first iterate
    discretization.problem->setStep(x, x, {dt * dt, 1 / dt, dt});
  }
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  Scene scene;
  Discretization discretization;
  Vector x;
};

TEST(HardPath, CompressedCaseHasAnIndefiniteExactTangentAndASafeProjectedOne) {
  FirstIterate first;
  StepProblem& problem = *first.discretization.problem;
  const Vector& x = first.x;
  const auto J = problem.createMatrix();

  problem.evaluate(x, nullptr, J.get());
  const auto [lambda, rayleigh] = smallestEigenpair(*J);
  EXPECT_LT(lambda, 0.0);
  EXPECT_LT(rayleigh, 0.0) << "an eigenvector of J with v^T J v < 0";
  EXPECT_NEAR(rayleigh, lambda, 1e-8 * std::abs(lambda));

  problem.setProjectedTangent(true);
  problem.evaluate(x, nullptr, J.get());
  EXPECT_GT(smallestEigenpair(*J).first, 0.0) << "the projected tangent is positive definite";
}

// Amesos2 13.2's KLU2 is 0.69 off on a 1-D Laplacian distributed over 2 ranks; gathered on
// rank 0 it solves the indefinite J to round-off on 1 and 2 ranks alike.
TEST(HardPath, GatheredDirectSolveIsExactOnAnyNumberOfRanks) {
  FirstIterate first;
  StepProblem& problem = *first.discretization.problem;
  const auto J = problem.createMatrix();
  problem.evaluate(first.x, nullptr, J.get());
  const auto& map = J->getRangeMap();
  Vector exact(map), b(map), x(map);
  for (size_t i = 0; i < map->getNodeNumElements(); ++i)
    exact.replaceLocalValue(static_cast<LocalOrdinal>(i),
                            std::sin(0.7 * static_cast<double>(map->getGlobalElement(i)) + 0.3));
  J->apply(exact, b);
  RootDirectSolver direct(J, buildIndefiniteSolverFactory(Teuchos::ParameterList(), true, 1e-10));
  direct.factor();
  direct.solve(b, x);
  x.update(-1.0, exact, 1.0);
  EXPECT_LT(x.normInf(), 1e-10 * exact.normInf());
  // New values on the same graph (the projected tangent) are factored again.
  problem.setProjectedTangent(true);
  problem.evaluate(first.x, nullptr, J.get());
  J->apply(exact, b);
  direct.factor();
  direct.solve(b, x);
  x.update(-1.0, exact, 1.0);
  EXPECT_LT(x.normInf(), 1e-10 * exact.normInf());
}

}  // namespace
