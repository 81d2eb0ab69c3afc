// Each effect against a case with a known answer, and the registry against the rule that a
// scene simulates exactly the effects it names.
//
//  * free fall: backward Euler's recurrence u' = u + dt g, x' = x + dt u', exactly;
//  * a hanging chain at rest: each link carries the weight of the nodes below it;
//  * a damped two-node oscillator and a damped target-point oscillator: their backward-Euler
//    recurrences in closed form;
//  * a mass resting on the ground: penetration m g / k;
//  * pinned nodes: unchanged to the bit after 100 steps, with zero velocity;
//  * IBAMR's massive points: a massive point hangs below its pinned node by m g / kappa;
//  * beams: a clamped cantilever's tip deflection converges to Euler-Bernoulli's P L^3 / (3 EI)
//    at second order.

#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <cmath>

namespace {

using namespace hooke;

std::string fmt(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

/// A scene in `dir` from its Scene sublist body and time step; outputs under dir/out.
Scene makeScene(const test::ScratchDir& dir, const Teuchos::Comm<int>& comm,
                const std::string& sceneBody, double dt, int steps) {
  const auto xml = dir.write(
      "scene.xml",
      test::sceneXml("<ParameterList name=\"Scene\">" + sceneBody +
                     "</ParameterList>\n<ParameterList name=\"Time Integration\">"
                     "<Parameter name=\"Time Step\" type=\"double\" value=\"" +
                     fmt(dt) + "\"/><Parameter name=\"Number of Steps\" type=\"int\" value=\"" +
                     std::to_string(steps) + "\"/></ParameterList>\n" + test::outputSublist(dir)));
  return loadScene(xml, SceneOptions(), comm);
}

std::vector<std::string> effectNames(const Simulation& simulation) {
  std::vector<std::string> names;
  for (const auto& effect : simulation.problem().effects()) names.push_back(effect->name());
  return names;
}

TEST(EffectRegistry, ASceneBuildsExactlyTheEffectsItNames) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("registry", *comm);
  dir.write("net.vertex", "3\n0 0 0\n1 0 0\n2 0 0\n");
  dir.write("net.spring", "2\n0 1 10 1\n1 2 10 1\n");
  const std::string files =
      R"xml(<Parameter name="Vertex File" type="string" value="net.vertex"/>)xml";
  const std::string springs =
      R"xml(<Parameter name="Spring File" type="string" value="net.spring"/>)xml";
  const auto names = [&](const std::string& body) {
    const Scene scene = makeScene(dir, *comm, body, 0.01, 1);
    Simulation simulation(scene, comm);
    const auto& summary = simulation.run();
    std::vector<std::string> reported;
    for (const auto& cost : summary.effects) {
      reported.push_back(cost.name);
      EXPECT_GT(cost.evaluations, 0) << cost.name;
    }
    EXPECT_EQ(reported, effectNames(simulation));
    return reported;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names(files + springs), V{"Springs"});
  EXPECT_EQ(names(files), V{});
  EXPECT_EQ(names(files + R"xml(<ParameterList name="Effects"><ParameterList name="Gravity"/>
                               </ParameterList>)xml"),
            V{"Gravity"});
  EXPECT_EQ(names(files + springs + R"xml(<ParameterList name="Effects">
      <ParameterList name="Ground"/><ParameterList name="Gravity"/></ParameterList>)xml"),
            (V{"Springs", "Ground", "Gravity"}));
}

TEST(Gravity, FreeFallFollowsTheBackwardEulerRecurrence) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("free-fall", *comm);
  dir.write("net.vertex", "3\n0 0 1\n1 0 2\n2 0 3\n");
  dir.write("net.velocity", "3\n0.5 0 1\n0 0 0\n-1 2 0\n");
  const double dt = 0.01, g[3] = {0.3, 0, -9.81};
  const Scene scene = makeScene(dir, *comm, R"xml(
      <Parameter name="Vertex File" type="string" value="net.vertex"/>
      <Parameter name="Velocity File" type="string" value="net.velocity"/>
      <ParameterList name="Effects"><ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0.3, 0, -9.81}"/>
      </ParameterList></ParameterList>)xml",
                                dt, 50);
  Simulation simulation(scene, comm);
  std::vector<double> x = scene.network.positions, u = scene.network.velocities;
  for (int n = 1; n <= 50; ++n) {
    ASSERT_TRUE(simulation.step().newton.converged);
    for (size_t i = 0; i < x.size(); ++i) {
      u[i] += dt * g[i % 3];
      x[i] += dt * u[i];
    }
    const auto X = test::gatherAll(*simulation.state().positions);
    const auto U = test::gatherAll(*simulation.state().velocities);
    for (size_t i = 0; i < x.size(); ++i) {
      ASSERT_NEAR(X[i], x[i], 1e-12 * (1 + std::abs(x[i]))) << "step " << n << ", dof " << i;
      ASSERT_NEAR(U[i], u[i], 1e-10 * (1 + std::abs(u[i]))) << "step " << n << ", dof " << i;
    }
  }
}

TEST(Gravity, HangingChainLinksCarryTheWeightBelowThem) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("hanging-chain", *comm);
  const int N = 12;
  const double m = 0.05, S = 400, L = 0.1, g = 9.81;
  std::string vertices = std::to_string(N) + "\n", springs = std::to_string(N - 1) + "\n";
  for (int k = 0; k < N; ++k) vertices += "0 0 " + fmt(-k * L) + "\n";
  for (int k = 0; k + 1 < N; ++k)
    springs += std::to_string(k) + " " + std::to_string(k + 1) + " " + fmt(S) + " " + fmt(L) + "\n";
  dir.write("chain.vertex", vertices);
  dir.write("chain.spring", springs);
  // Huge steps: backward Euler damps every mode by (1 + w^2 dt^2)^(-1/2) a step, so the chain
  // settles to its static state in a few steps.
  const Scene scene = makeScene(dir, *comm, R"xml(
      <Parameter name="Vertex File" type="string" value="chain.vertex"/>
      <Parameter name="Spring File" type="string" value="chain.spring"/>
      <Parameter name="Node Mass" type="double" value="0.05"/>
      <ParameterList name="Effects">
        <ParameterList name="Gravity"/>
        <ParameterList name="Pinned Nodes"><Parameter name="Nodes" type="Array(int)" value="{0}"/>
        </ParameterList>
      </ParameterList>)xml",
                                100.0, 20);
  Simulation simulation(scene, comm);
  simulation.run();
  const auto X = test::gatherAll(*simulation.state().positions);
  for (int k = 0; k + 1 < N; ++k) {
    const double R = std::abs(X[3 * (k + 1) + 2] - X[3 * k + 2]);
    const double tension = S * (R - L), weightBelow = (N - 1 - k) * m * g;
    EXPECT_NEAR(tension, weightBelow, 1e-8 * weightBelow) << "link " << k;
    EXPECT_NEAR(X[3 * k], 0.0, 1e-14);
  }
}

TEST(Dashpots, DampedTwoNodeOscillatorFollowsItsRecurrence) {
  // Along a line, with stretch y and relative velocity w (masses m, spring S, dashpot D):
  //   w' = w - (2 dt / m)(S y' + D w'),  y' = y + dt w'
  //   => w' = (w - 2 dt S y / m) / (1 + 2 dt D / m + 2 dt^2 S / m).
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("damped-oscillator", *comm);
  const double m = 0.2, S = 30, D = 0.4, R0 = 1, dt = 0.02, y0 = 0.15;
  dir.write("two.vertex", "2\n0 0 0\n0 " + fmt(R0 + y0) + " 0\n");
  dir.write("two.spring", "1\n0 1 30 1\n");
  dir.write("two.velocity", "2\n0 -0.2 0\n0 0.3 0\n");
  for (const char* tangent : {"Symmetrized", "Exact"}) {
    const Scene scene = makeScene(dir, *comm,
                                  std::string(R"xml(
      <Parameter name="Vertex File" type="string" value="two.vertex"/>
      <Parameter name="Spring File" type="string" value="two.spring"/>
      <Parameter name="Velocity File" type="string" value="two.velocity"/>
      <Parameter name="Node Mass" type="double" value="0.2"/>
      <ParameterList name="Effects"><ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.4"/>
        <Parameter name="Tangent" type="string" value=")xml") +
                                      tangent + R"xml("/>
      </ParameterList></ParameterList>)xml",
                                  dt, 60);
    SceneOptions gmres;
    gmres.linearSolverFile = HOOKE_PARAMS_DIR "/linear-solver/gmres-sgs.xml";
    const Scene solvable = loadScene(scene.path, gmres, *comm);
    Simulation simulation(solvable, comm);
    double y = y0, w = 0.5;
    for (int n = 1; n <= 60; ++n) {
      ASSERT_TRUE(simulation.step().newton.converged);
      w = (w - 2 * dt * S * y / m) / (1 + 2 * dt * D / m + 2 * dt * dt * S / m);
      y += dt * w;
      const auto X = test::gatherAll(*simulation.state().positions);
      const auto U = test::gatherAll(*simulation.state().velocities);
      ASSERT_NEAR(X[4] - X[1] - R0, y, 1e-11) << tangent << ", step " << n;
      ASSERT_NEAR(U[4] - U[1], w, 1e-9) << tangent << ", step " << n;
    }
  }
}

TEST(TargetPoints, DampedOscillatorFollowsItsRecurrence) {
  //   m (u' - u) / dt = -kappa y' - eta u',  y' = y + dt u'
  //   => u' = (m u - dt kappa y) / (m + dt eta + dt^2 kappa).
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("target-oscillator", *comm);
  const double m = 0.5, kappa = 20, eta = 0.7, dt = 0.05;
  dir.write("one.vertex", "2\n1 2 3\n5 5 5\n");
  dir.write("one.velocity", "2\n0.4 0 -0.1\n0 0 0\n");
  dir.write("one.target", "2\n0 20 0.7\n1 3\n");
  dir.write("where.vertex", "2\n1.1 2 2.9\n5 5 5\n");
  const Scene scene = makeScene(dir, *comm, R"xml(
      <Parameter name="Vertex File" type="string" value="one.vertex"/>
      <Parameter name="Velocity File" type="string" value="one.velocity"/>
      <Parameter name="Node Mass" type="double" value="0.5"/>
      <ParameterList name="Effects"><ParameterList name="Target Points">
        <Parameter name="File" type="string" value="one.target"/>
        <Parameter name="Target Positions File" type="string" value="where.vertex"/>
      </ParameterList></ParameterList>)xml",
                                dt, 80);
  Simulation simulation(scene, comm);
  double y[3] = {-0.1, 0, 0.1}, u[3] = {0.4, 0, -0.1};
  for (int n = 1; n <= 80; ++n) {
    ASSERT_TRUE(simulation.step().newton.converged);
    const auto X = test::gatherAll(*simulation.state().positions);
    for (int a = 0; a < 3; ++a) {
      u[a] = (m * u[a] - dt * kappa * y[a]) / (m + dt * eta + dt * dt * kappa);
      y[a] += dt * u[a];
      ASSERT_NEAR(X[a] - (a == 0 ? 1.1 : a == 1 ? 2.0 : 2.9), y[a], 1e-12) << "step " << n;
    }
    for (int a = 3; a < 6; ++a) ASSERT_EQ(X[a], 5.0);  // at its target, at rest
  }
}

TEST(Ground, ARestingMassPenetratesByItsWeightOverTheStiffness) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("ground", *comm);
  const double m = 0.3, g = 9.81, k = 5e3;
  dir.write("one.vertex", "1\n0.2 0.1 0.05\n");
  const Scene scene = makeScene(dir, *comm, R"xml(
      <Parameter name="Vertex File" type="string" value="one.vertex"/>
      <Parameter name="Node Mass" type="double" value="0.3"/>
      <ParameterList name="Effects">
        <ParameterList name="Gravity"/>
        <ParameterList name="Ground"><Parameter name="Stiffness" type="double" value="5e3"/>
        </ParameterList>
      </ParameterList>)xml",
                                10.0, 20);
  Simulation simulation(scene, comm);
  simulation.run();
  const auto X = test::gatherAll(*simulation.state().positions);
  EXPECT_NEAR(-X[2], m * g / k, 1e-10 * m * g / k);
  EXPECT_NEAR(X[0], 0.2, 1e-15);
}

TEST(PinnedNodes, NeverMoveToTheBit) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("pinned", *comm);
  dir.write("corners.anchor", "2\n0\n11\n");
  // A cloth pinned at two corners, falling, with a third node pinned by index; MueLu is the
  // solver most likely to leave round-off in pinned rows, so it is the one used.
  const Scene base = makeScene(dir, *comm, R"xml(
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Cloth"/>
        <Parameter name="Nodes X" type="int" value="12"/>
        <Parameter name="Nodes Y" type="int" value="12"/>
        <Parameter name="Spacing" type="double" value="0.1"/>
        <Parameter name="Stiffness" type="double" value="800"/>
        <Parameter name="Diagonal Stiffness" type="double" value="300"/>
      </ParameterList>
      <Parameter name="Node Mass" type="double" value="0.004"/>
      <ParameterList name="Effects">
        <ParameterList name="Gravity"/>
        <ParameterList name="Pinned Nodes">
          <Parameter name="File" type="string" value="corners.anchor"/>
          <Parameter name="Nodes" type="Array(int)" value="{77}"/>
        </ParameterList>
      </ParameterList>)xml",
                               0.01, 100);
  SceneOptions muelu;
  muelu.linearSolverFile = HOOKE_PARAMS_DIR "/linear-solver/cg-muelu.xml";
  const Scene scene = loadScene(base.path, muelu, *comm);
  Simulation simulation(scene, comm);
  simulation.run();
  const auto X = test::gatherAll(*simulation.state().positions);
  const auto U = test::gatherAll(*simulation.state().velocities);
  for (int node : {0, 11, 77})
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(X[3 * node + a], scene.network.positions[3 * node + a]) << node;
      EXPECT_EQ(U[3 * node + a], 0.0) << node;
    }
  EXPECT_LT(X[3 * 143 + 2], -0.1);  // the free far corner fell
}

// IBAMR's beams with rigidity c = EI / ds^3 are Euler-Bernoulli's bending, discretised by second
// differences. A cantilever clamped by pinning its first two nodes is clamped at their midpoint,
// so its length is L - ds/2, and a load P at the tip bends it by P (L - ds/2)^3 / (3 EI) up to
// O(ds^2). Axial springs at their rest length carry no load and do not change that to first
// order; the load is small enough (deflection 1e-6 of L) for second-order effects to vanish.
TEST(Beams, CantileverTipDeflectionConvergesToEulerBernoulliAtSecondOrder) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const double L = 2.0, EI = 3.0, P = 4.5e-6;
  const auto relativeError = [&](int N) {
    test::ScratchDir dir("cantilever-" + std::to_string(N), *comm);
    const double ds = L / (N - 1);
    std::string vertices = std::to_string(N) + "\n", springs = std::to_string(N - 1) + "\n",
                beams = std::to_string(N - 2) + "\n";
    for (int k = 0; k < N; ++k) vertices += fmt(k * ds) + " 0 0\n";
    for (int k = 0; k + 1 < N; ++k)
      springs += std::to_string(k) + " " + std::to_string(k + 1) + " 1e4 " + fmt(ds) + "\n";
    for (int k = 1; k + 1 < N; ++k)
      beams += std::to_string(k - 1) + " " + std::to_string(k) + " " + std::to_string(k + 1) + " " +
               fmt(EI / (ds * ds * ds)) + "\n";
    dir.write("beam.vertex", vertices);
    dir.write("beam.spring", springs);
    dir.write("beam.beam", beams);
    dir.write("tip.loads", "1\n" + std::to_string(N - 1) + " 0 " + fmt(P) + " 0\n");
    // Steps so long that inertia is 1e-12 of the bending stiffness: each step is the static
    // problem.
    const Scene scene = makeScene(dir, *comm, R"xml(
        <Parameter name="Vertex File" type="string" value="beam.vertex"/>
        <Parameter name="Spring File" type="string" value="beam.spring"/>
        <Parameter name="Node Mass" type="double" value="1e-3"/>
        <ParameterList name="Effects">
          <ParameterList name="Beams"><Parameter name="File" type="string" value="beam.beam"/>
          </ParameterList>
          <ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0, 1}"/></ParameterList>
          <ParameterList name="Point Loads">
            <Parameter name="File" type="string" value="tip.loads"/></ParameterList>
        </ParameterList>)xml",
                                  1e4, 2);
    Simulation simulation(scene, comm);
    simulation.run();
    const auto X = test::gatherAll(*simulation.state().positions);
    const double expected = P * std::pow(L - ds / 2, 3) / (3 * EI);
    EXPECT_NEAR(X[3 * (N - 1)], L, 1e-9 * L);  // no axial load: the tip stays at x = L
    EXPECT_NEAR(X[3 * (N - 1) + 2], 0.0, 1e-12 * expected);
    return (X[3 * (N - 1) + 1] - expected) / expected;
  };
  const double coarse = relativeError(21), fine = relativeError(41);
  EXPECT_LT(std::abs(coarse), 1e-3);
  EXPECT_LT(std::abs(fine), 2.5e-4);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.1) << coarse << " then " << fine;
}

// IBAMR's massive points (Scene/Massive Points File and the uniform keys) are nodes appended
// after the structure's, each on a zero-rest-length spring to its node: under gravity, at rest,
// each hangs m g / kappa below its node. Steps long enough to be static.
TEST(MassivePoints, HangBelowTheirNodesByTheirWeightOverTheStiffness) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("massive-points", *comm);
  dir.write("net.vertex", "3\n0 0 0\n1 0 0\n2 0 0\n");
  dir.write("net.mass", "2\n0 0.5 200\n2 0.125 100\n");
  const double g = 9.81;
  const auto hanging = [&](const std::string& keys) {
    const Scene scene = makeScene(dir, *comm,
                                  R"xml(
        <Parameter name="Vertex File" type="string" value="net.vertex"/>
        <Parameter name="Node Mass" type="double" value="0.01"/>)xml" +
                                      keys + R"xml(
        <ParameterList name="Effects"><ParameterList name="Gravity"/>
          <ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0, 1, 2}"/></ParameterList>
        </ParameterList>)xml",
                                  1e3, 3);
    Simulation simulation(scene, comm);
    simulation.run();
    return std::make_pair(scene.network, test::gatherAll(*simulation.state().positions));
  };
  {
    const auto [network, X] =
        hanging(R"xml(<Parameter name="Massive Points File" type="string" value="net.mass"/>)xml");
    ASSERT_EQ(network.numNodes(), 5);  // the structure's 3, then the points of nodes 0 and 2
    EXPECT_EQ(network.linkNodes, (std::vector<std::int64_t>{0, 3, 2, 4}));
    EXPECT_NEAR(X[3 * 3 + 2], -0.5 * g / 200, 1e-12);
    EXPECT_NEAR(X[3 * 4 + 2], -0.125 * g / 100, 1e-12);
    EXPECT_NEAR(X[3 * 4], 2.0, 1e-12);
  }
  {
    // IBAMR's uniform keys give every node one, file or not (ex3 has no file).
    const auto [network, X] =
        hanging(R"xml(<Parameter name="Uniform Boundary Mass" type="double" value="0.2"/>
            <Parameter name="Uniform Boundary Mass Stiffness" type="double" value="40"/>)xml");
    ASSERT_EQ(network.numNodes(), 6);
    for (int p = 3; p < 6; ++p) EXPECT_NEAR(X[3 * p + 2], -0.2 * g / 40, 1e-12) << p;
  }
}

}  // namespace
