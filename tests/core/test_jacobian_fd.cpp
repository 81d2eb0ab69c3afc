// The assembled Newton matrix J = M + h^2 K against central finite differences of the assembled
// residual, column by column, on a random 3-D network where many springs are compressed (the
// rotational term T/R is negative there). Runs on 1 and 2 ranks: the ghost and cut-link paths
// of the assembly are checked too.

#include "hooke/effects/springs.hpp"
#include "hooke/problem/step_problem.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>

namespace {

using namespace hooke;

TEST(JacobianFiniteDifferences, RandomNetworkWithCompressedSprings) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("jacobian-fd", *comm);
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Random Network"/>
        <Parameter name="Number of Nodes" type="int" value="60"/>
        <Parameter name="Neighbours" type="int" value="5"/>
        <Parameter name="Stiffness" type="double" value="10"/>
        <Parameter name="Maximum Stiffness" type="double" value="1000"/>
        <Parameter name="Rest Length Factor" type="double" value="1.1"/>
        <Parameter name="Position Jitter" type="double" value="0.2"/>
        <Parameter name="Seed" type="int" value="3"/>
      </ParameterList>
      <Parameter name="Node Mass" type="double" value="0.01"/>
    </ParameterList>)"));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  const Network& global = scene.network;

  // The test only means something if compressed links are present.
  long compressed = 0;
  for (std::int64_t l = 0; l < global.numLinks(); ++l) {
    const auto i = global.linkNodes[2 * l], j = global.linkNodes[2 * l + 1];
    double R2 = 0;
    for (int c = 0; c < 3; ++c)
      R2 += std::pow(global.positions[3 * j + c] - global.positions[3 * i + c], 2);
    compressed += std::sqrt(R2) < global.restLength[l];
  }
  ASSERT_GT(compressed, global.numLinks() / 4);

  DistributedNetwork network(global, comm);
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<Springs>(global, network));
  StepProblem problem(network, global, std::move(effects));

  Vector x(network.dofMap()), z(network.dofMap());
  for (size_t i = 0; i < network.dofMap()->getNodeNumElements(); ++i) {
    const auto gid = network.dofMap()->getGlobalElement(i);
    x.replaceLocalValue(static_cast<LocalOrdinal>(i), global.positions[gid]);
    z.replaceLocalValue(static_cast<LocalOrdinal>(i), global.positions[gid] + 0.01 * std::sin(gid));
  }
  problem.setStep(z, x, {0.1 * 0.1, 10.0, 0.1});  // h^2 S / M up to 1e3: springs dominate J
  const auto J = problem.createMatrix();
  problem.evaluate(x, nullptr, J.get());

  const double eps = 1e-6 * global.lengthScale();
  Vector xp(network.dofMap()), xm(network.dofMap()), rp(network.dofMap()), rm(network.dofMap());
  Vector unit(network.dofMap()), column(network.dofMap());
  double worst = 0, largest = 0;
  const auto n = static_cast<GlobalOrdinal>(network.dofMap()->getGlobalNumElements());
  for (GlobalOrdinal c = 0; c < n; ++c) {
    Tpetra::deep_copy(xp, x);
    Tpetra::deep_copy(xm, x);
    unit.putScalar(0.0);
    if (network.dofMap()->isNodeGlobalElement(c)) {
      xp.sumIntoGlobalValue(c, eps);
      xm.sumIntoGlobalValue(c, -eps);
      unit.replaceGlobalValue(c, 1.0);
    }
    problem.evaluate(xp, &rp, nullptr);
    problem.evaluate(xm, &rm, nullptr);
    rp.update(-1.0 / (2 * eps), rm, 1.0 / (2 * eps));  // finite-difference column
    J->apply(unit, column);
    largest = std::max(largest, column.normInf());
    column.update(-1.0, rp, 1.0);
    worst = std::max(worst, column.normInf());
  }
  EXPECT_LT(worst / largest, 1e-6) << "max |J - J_fd| = " << worst << ", max |J| = " << largest;
  EXPECT_GT(largest, 100 * global.masses[0]);  // K, not M, dominates the entries checked
}

}  // namespace
