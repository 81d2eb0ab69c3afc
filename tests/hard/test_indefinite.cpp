// The hard path is real: on the all-compressed case the exact Newton matrix at the first
// iterate is indefinite (a negative Rayleigh quotient, found here from its smallest eigenpair),
// so CG with the exact tangent must fail there, while the projected tangent is positive
// definite. tests/CMakeLists.txt then runs the case with Tangent = Exact (which must fail,
// cleanly) and with the default On Demand (which must pass).

#include "hooke/problem/step_problem.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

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

TEST(HardPath, CompressedCaseHasAnIndefiniteExactTangentAndASafeProjectedOne) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const Scene scene =
      loadScene(HOOKE_TESTS_DIR "/hard/all_compressed/scene.xml", SceneOptions(), *comm);
  const Network& global = scene.network;
  const Discretization discretization =
      discretize(global, Teuchos::ParameterList(), comm, scene.directory, scene.path);
  const DistributedNetwork& network = *discretization.network;
  StepProblem& problem = *discretization.problem;
  Vector x(network.dofMap());
  for (size_t i = 0; i < network.dofMap()->getNodeNumElements(); ++i)
    x.replaceLocalValue(static_cast<LocalOrdinal>(i),
                        global.positions[network.dofMap()->getGlobalElement(i)]);
  const double dt = scene.params->sublist("Time Integration").get<double>("Time Step");
  problem.setStep(x, x, {dt * dt, 1 / dt, dt});  // at rest: Z = Y = X^n, Newton's first iterate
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

}  // namespace
