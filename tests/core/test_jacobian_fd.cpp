// The assembled Newton matrix J = M + h^2 K against central finite differences of the assembled
// residual, column by column, on a random 3-D network where many springs are compressed (the
// rotational term T/R is negative there) -- springs alone, then with each other effect.
// Runs on 1 and 2 ranks: the ghost and cut-link paths of the assembly are checked too.

#include "hooke/effects/registry.hpp"
#include "hooke/problem/step_problem.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <set>
#include <utility>

namespace {

using namespace hooke;

struct Case {
  const char* name;
  const char* effects;  ///< the Scene/Effects sublist's body
};

/// x: the network's positions; Z (shifted by up to zShift) and the velocity origin Y nearby, so
/// that inertia, velocity (dashpots, target damping) and forces all contribute. J is assembled
/// at Z first and then at x into the same matrix, so that an entry left unwritten shows.
/// Returns max |J - J_fd| over the free columns, and max |J|.
std::pair<double, double> mismatch(StepProblem& problem, const DistributedNetwork& network,
                                   const Network& global, const std::set<std::int64_t>& pinned,
                                   double zShift) {
  Vector x(network.dofMap()), z(network.dofMap()), y(network.dofMap());
  for (size_t i = 0; i < network.dofMap()->getNodeNumElements(); ++i) {
    const auto gid = network.dofMap()->getGlobalElement(i);
    const auto li = static_cast<LocalOrdinal>(i);
    x.replaceLocalValue(li, global.positions[gid]);
    z.replaceLocalValue(li, global.positions[gid] + zShift * std::sin(gid));
    y.replaceLocalValue(li, global.positions[gid] - 0.02 * std::cos(0.7 * gid));
  }
  problem.setStep(z, y, {0.1 * 0.1, 10.0, 0.1});  // h^2 S / M up to 1e3: forces dominate J
  const auto J = problem.createMatrix();
  problem.evaluate(z, nullptr, J.get());
  problem.evaluate(x, nullptr, J.get());
  const double eps = 1e-6 * global.lengthScale();
  Vector xp(network.dofMap()), xm(network.dofMap()), rp(network.dofMap()), rm(network.dofMap());
  Vector unit(network.dofMap()), column(network.dofMap());
  double worst = 0, largest = 0;
  const auto n = static_cast<GlobalOrdinal>(network.dofMap()->getGlobalNumElements());
  for (GlobalOrdinal c = 0; c < n; ++c) {
    // A pinned dof is not an unknown: its column is zero and its row the identity times M.
    if (pinned.count(c / 3)) continue;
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
  return {worst, largest};
}

class JacobianFiniteDifferences : public ::testing::TestWithParam<Case> {};

TEST_P(JacobianFiniteDifferences, RandomNetworkWithCompressedSprings) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir(std::string("jacobian-fd-") + GetParam().name, *comm);
  dir.write("loads.txt", "3\n4 1 -2 0.5\n9 0 0 3\n4 -1 0 0\n");
  dir.write("net.target", "3\n2 40\n7 15 0.3\n30 80 1.5\n");
  const auto xml = dir.write("scene.xml", test::sceneXml(std::string(R"(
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
      <ParameterList name="Effects">)") + GetParam().effects +
                                                         R"(
      </ParameterList>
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
  StepProblem problem(
      network, global,
      EffectRegistry::builtIn().build(scene.params->sublist("Scene").sublist("Effects"), global,
                                      network, dir.path(), xml));
  std::set<std::int64_t> pinned;
  for (const auto& effect : problem.effects())
    for (auto node : effect->pinnedNodes()) pinned.insert(node);

  // Half the nodes sit below the ground.
  const auto [worst, largest] = mismatch(problem, network, global, pinned, 0.01);
  EXPECT_LT(worst / largest, 1e-6) << "max |J - J_fd| = " << worst << ", max |J| = " << largest;
  EXPECT_GT(largest, 100 * global.masses[0]);  // K, not M, dominates the entries checked
  if (std::string(GetParam().name) == "pinned") {
    EXPECT_EQ(pinned.size(), 3u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Effects, JacobianFiniteDifferences,
    ::testing::Values(Case{"springs", ""},
                      Case{"gravity", R"xml(<ParameterList name="Gravity"/>)xml"},
                      Case{"pinned", R"xml(<ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0, 5, 17}"/></ParameterList>)xml"},
                      Case{"loads", R"xml(<ParameterList name="Point Loads">
            <Parameter name="File" type="string" value="loads.txt"/>
            <Parameter name="Ramp Time" type="double" value="0.5"/></ParameterList>)xml"},
                      Case{"dashpots", R"xml(<ParameterList name="Dashpots">
            <Parameter name="Damping" type="double" value="3"/>
            <Parameter name="Tangent" type="string" value="Exact"/></ParameterList>)xml"},
                      Case{"targets", R"xml(<ParameterList name="Target Points">
            <Parameter name="File" type="string" value="net.target"/></ParameterList>)xml"},
                      Case{"ground", R"xml(<ParameterList name="Ground">
            <Parameter name="Normal" type="Array(double)" value="{0.2, 0.1, 1}"/>
            <Parameter name="Offset" type="double" value="2.5"/>
            <Parameter name="Stiffness" type="double" value="300"/></ParameterList>)xml"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

// Links between the same two nodes (IBAMR spring files may repeat a pair): their blocks share
// one place in J, which the first writes and the others add to.
TEST(JacobianFiniteDifferences, RepeatedLinks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("jacobian-fd-repeated", *comm);
  dir.write("net.vertex", "6\n0 0 0\n1 0.2 0\n1.9 1 0.3\n3 1.1 -0.2\n4.2 0.4 0.5\n5 1.3 0.1\n");
  dir.write("net.spring",
            "9\n0 1 10 1.5\n1 0 400 0.7\n1 2 50 1\n2 3 30 2\n3 2 70 0.5\n2 3 5 1.1\n"
            "3 4 90 1\n4 5 20 1.4\n0 5 8 5.5\n");
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <Parameter name="Vertex File" type="string" value="net.vertex"/>
      <Parameter name="Spring File" type="string" value="net.spring"/>
      <Parameter name="Node Mass" type="double" value="0.01"/>
      <ParameterList name="Effects">
        <ParameterList name="Dashpots"><Parameter name="Damping" type="double" value="2"/>
          <Parameter name="Tangent" type="string" value="Exact"/></ParameterList>
      </ParameterList>
    </ParameterList>)"));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  const Network& global = scene.network;
  DistributedNetwork network(global, comm);
  StepProblem problem(
      network, global,
      EffectRegistry::builtIn().build(scene.params->sublist("Scene").sublist("Effects"), global,
                                      network, dir.path(), xml));
  const auto [worst, largest] = mismatch(problem, network, global, {}, 0.05);
  EXPECT_LT(worst / largest, 1e-6) << "max |J - J_fd| = " << worst << ", max |J| = " << largest;
  EXPECT_GT(largest, 100 * global.masses[0]);
}

}  // namespace
