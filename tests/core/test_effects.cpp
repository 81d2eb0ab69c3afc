// Each effect against a case with a known answer, and the registry against the rule that a
// scene simulates exactly the effects it names.
//
//  * free fall: backward Euler's recurrence u' = u + dt g, x' = x + dt u', exactly;
//  * a hanging chain at rest: each link carries the weight of the nodes below it;
//  * a damped two-node oscillator and a damped target-point oscillator: their backward-Euler
//    recurrences in closed form;
//  * a mass resting on the ground: penetration m g / k;
//  * pinned nodes: unchanged to the bit after 100 steps, with zero velocity;
//  * a planar run (Dimension 2) ignores z in its files and its forces and moves as the same
//    network does in the plane in 3-D;
//  * IBAMR's massive points: a massive point hangs below its pinned node by m g / kappa;
//  * beams: a clamped cantilever's tip deflection converges to Euler-Bernoulli's P L^3 / (3 EI)
//    at second order, and a ring's second bending mode has the frequency of IBAMR's model.

#include "hooke/core/error.hpp"
#include "hooke/output/checkpoint.hpp"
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
  const Network whole = test::wholeNetwork(scene, *comm);
  std::vector<double> x = whole.positions, u = whole.velocities;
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
  const auto initial = test::wholeNetwork(scene, *comm).positions;
  for (int node : {0, 11, 77})
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(X[3 * node + a], initial[3 * node + a]) << node;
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
    return std::make_pair(test::wholeNetwork(scene, *comm),
                          test::gatherAll(*simulation.state().positions));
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

// Scene/Dimension 2, as IBAMR's 2-D runs: a third vertex column is ignored and z is held, even
// against a force with a z component; the motion is the 3-D motion of the same planar network
// under the in-plane force.
TEST(Dimension, APlanarRunIgnoresZAndMovesAsThePlanarNetworkDoesIn3D) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("planar", *comm);
  dir.write("lifted.vertex", "4\n0 0 0.5\n1 0 -2\n1 1 3\n0 1 0\n");
  dir.write("flat.vertex", "4\n0 0\n1 0\n1 1\n0 1\n");
  dir.write("net.spring", "5\n0 1 50 1\n1 2 50 1\n2 3 50 1\n3 0 50 1\n0 2 20 1.3\n");
  const auto run = [&](const std::string& vertex, int dimension, const std::string& g) {
    const Scene scene = makeScene(dir, *comm,
                                  R"xml(
        <Parameter name="Vertex File" type="string" value=")xml" +
                                      vertex + R"xml("/>
        <Parameter name="Spring File" type="string" value="net.spring"/>
        <Parameter name="Dimension" type="int" value=")xml" +
                                      std::to_string(dimension) +
                                      R"xml("/>
        <ParameterList name="Effects">
          <ParameterList name="Gravity">
            <Parameter name="Acceleration" type="Array(double)" value=")xml" +
                                      g + R"xml("/>
          </ParameterList>
          <ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0}"/></ParameterList>
        </ParameterList>)xml",
                                  0.02, 30);
    if (const Network whole = test::wholeNetwork(scene, *comm); dimension == 2) {
      EXPECT_EQ(whole.dimension, 2);
      for (std::int64_t k = 0; k < 4; ++k) EXPECT_EQ(whole.positions[3 * k + 2], 0.0);
    }
    Simulation simulation(scene, comm);
    simulation.run();
    return test::gatherAll(*simulation.state().positions);
  };
  const auto planar = run("lifted.vertex", 2, "{1.5, -9.81, 4}");
  const auto flat = run("flat.vertex", 3, "{1.5, -9.81, 0}");
  for (size_t i = 0; i < planar.size(); ++i) {
    if (i % 3 == 2) {
      EXPECT_EQ(planar[i], 0.0) << "dof " << i;
    }
    EXPECT_NEAR(planar[i], flat[i], 1e-12) << "dof " << i;
  }
  EXPECT_GT(std::abs(flat[3 * 2 + 1] - 1.0), 0.05);  // the free corner has fallen
}

// A ring of beams (radius R, EI, mass per length rhoA) held round by stiff springs, set
// vibrating in its second inextensible bending mode, u_r = e cos 2t, u_t = -(e/2) sin 2t. IBAMR's
// curvature is a fixed vector, so its bending energy is EI/2 |u''|^2 of the displacement rather
// than of the change of curvature: for mode n that gives w = (n^2 - 1) sqrt(EI / (rhoA R^4)),
// not the classical (n^2 - 1) n / sqrt(n^2 + 1) times it (3 against 2.68 for n = 2; the discrete
// ring of 64 nodes is 0.3 % below 3). Measured over two periods of a 2-D run, backward Euler at
// 400 steps a period (phase error 1e-4).
TEST(Beams, ARingsSecondBendingModeHasTheFrequencyOfIbamrsModel) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("ring", *comm);
  const int N = 64;
  const double R = 1.0, EI = 1.0, rhoA = 1.0, e = 1e-4 * R, pi = std::acos(-1.0);
  const double ds = 2 * R * std::sin(pi / N), c = EI / (ds * ds * ds);
  std::vector<double> rest(2 * N);
  for (int k = 0; k < N; ++k) {
    rest[2 * k] = R * std::cos(2 * pi * k / N);
    rest[2 * k + 1] = R * std::sin(2 * pi * k / N);
  }
  std::string vertices = std::to_string(N) + "\n", springs = std::to_string(N) + "\n",
              beams = std::to_string(N) + "\n";
  std::vector<double> mode(2 * N);
  for (int k = 0; k < N; ++k) {
    const double t = 2 * pi * k / N, ur = std::cos(2 * t), ut = -0.5 * std::sin(2 * t);
    mode[2 * k] = ur * std::cos(t) - ut * std::sin(t);
    mode[2 * k + 1] = ur * std::sin(t) + ut * std::cos(t);
    vertices += fmt(rest[2 * k] + e * mode[2 * k]) + " " +
                fmt(rest[2 * k + 1] + e * mode[2 * k + 1]) + "\n";
    const int p = (k + N - 1) % N, n = (k + 1) % N;
    springs +=
        std::to_string(k) + " " + std::to_string(n) + " " + fmt(1e4 * c) + " " + fmt(ds) + "\n";
    beams += std::to_string(p) + " " + std::to_string(k) + " " + std::to_string(n) + " " + fmt(c);
    for (int a = 0; a < 2; ++a)
      beams += " " + fmt(rest[2 * p + a] - 2 * rest[2 * k + a] + rest[2 * n + a]);
    beams += "\n";
  }
  dir.write("ring.vertex", vertices);
  dir.write("ring.spring", springs);
  dir.write("ring.beam", beams);
  const double omega = 3 * std::sqrt(EI / (rhoA * std::pow(R, 4))), period = 2 * pi / omega;
  const double dt = period / 400;
  const Scene scene = makeScene(dir, *comm,
                                R"xml(
      <Parameter name="Dimension" type="int" value="2"/>
      <Parameter name="Vertex File" type="string" value="ring.vertex"/>
      <Parameter name="Spring File" type="string" value="ring.spring"/>
      <Parameter name="Node Mass" type="double" value=")xml" +
                                    fmt(rhoA * ds) + R"xml("/>
      <ParameterList name="Effects">
        <ParameterList name="Beams"><Parameter name="File" type="string" value="ring.beam"/>
        </ParameterList>
      </ParameterList>)xml",
                                dt, 1000);
  Simulation simulation(scene, comm);
  // The mode's amplitude each step, and the times it changes sign.
  double modeNorm = 0;
  for (double v : mode) modeNorm += v * v;
  std::vector<double> crossings;
  double previous = e;
  for (int step = 1; step <= 1000 && crossings.size() < 4; ++step) {
    ASSERT_TRUE(simulation.step().newton.converged) << "step " << step;
    const auto X = test::gatherAll(*simulation.state().positions);
    double amplitude = 0;
    for (int k = 0; k < N; ++k)
      for (int a = 0; a < 2; ++a) amplitude += (X[3 * k + a] - rest[2 * k + a]) * mode[2 * k + a];
    amplitude /= modeNorm;
    if ((amplitude < 0) != (previous < 0))
      crossings.push_back(dt * (step - 1 + previous / (previous - amplitude)));
    previous = amplitude;
  }
  ASSERT_EQ(crossings.size(), 4u);
  // Crossings 0 and 2 (1 and 3) are one period apart; the discrete ring is 0.32 % below 3.
  const double measured =
      2 * pi / (0.5 * (crossings[2] - crossings[0] + crossings[3] - crossings[1]));
  EXPECT_NEAR(measured / omega, 0.9968, 0.001) << "w = " << measured << ", IBAMR's model " << omega;
}

// IBAMR's structure keys as IBAMR applies them (IBStandardInitializer): X = scale (X + shift),
// rest lengths scaled, then uniform values (not scaled); uniform target values make every node of
// the structure a target; and the structure's files number the structure's nodes only, not the
// massive points appended after them.
TEST(StructureKeys, AreAppliedAsIbamrAppliesThem) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("structure-keys", *comm);
  dir.write("s.vertex", "3\n1 0 0\n2 0 0\n2 1 0\n");
  dir.write("s.spring", "2\n0 1 10 1\n1 2 10 0.5\n");
  dir.write("s.target", "1\n0 5\n");
  dir.write("far.target", "1\n3 5\n");
  dir.write("s.mass", "1\n2 0.5 100\n");
  const auto scene = [&](const std::string& body) { return makeScene(dir, *comm, body, 1e3, 2); };
  const std::string files = R"xml(<Parameter name="Vertex File" type="string" value="s.vertex"/>
      <Parameter name="Spring File" type="string" value="s.spring"/>)xml";
  {
    const Scene s = scene(files + R"xml(
        <Parameter name="Length Scale Factor" type="double" value="2"/>
        <Parameter name="Position Shift" type="Array(double)" value="{1, 0, 0.5}"/>
        <Parameter name="Uniform Spring Stiffness" type="double" value="40"/>)xml");
    const Network whole = test::wholeNetwork(s, *comm);
    EXPECT_EQ(whole.positions, (std::vector<double>{4, 0, 1, 6, 0, 1, 6, 2, 1}));
    EXPECT_EQ(whole.restLength, (std::vector<double>{2, 1}));
    EXPECT_EQ(whole.stiffness, (std::vector<double>{40, 40}));
  }
  {
    const Scene s = scene(files + R"xml(
        <Parameter name="Length Scale Factor" type="double" value="2"/>
        <Parameter name="Uniform Spring Rest Length" type="double" value="0.75"/>)xml");
    EXPECT_EQ(test::wholeNetwork(s, *comm).restLength, (std::vector<double>{0.75, 0.75}));
  }
  {
    // Every node a target with kappa 100 (the file's 5 replaced): all hang m g / kappa low.
    const Scene s = makeScene(dir, *comm, R"xml(
        <Parameter name="Vertex File" type="string" value="s.vertex"/>
        <Parameter name="Node Mass" type="double" value="0.2"/>
        <ParameterList name="Effects"><ParameterList name="Gravity"/>
          <ParameterList name="Target Points">
            <Parameter name="File" type="string" value="s.target"/>
            <Parameter name="Uniform Stiffness" type="double" value="100"/></ParameterList>
        </ParameterList>)xml",
                              1e5, 3);
    Simulation simulation(s, comm);
    simulation.run();
    const auto X = test::gatherAll(*simulation.state().positions);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(X[3 * k + 2], -0.2 * 9.81 / 100, 1e-12) << k;
  }
  {
    // Node 3 is node 2's massive point: an IBAMR target file cannot name it.
    const Scene s = scene(files + R"xml(
        <Parameter name="Massive Points File" type="string" value="s.mass"/>
        <ParameterList name="Effects"><ParameterList name="Target Points">
          <Parameter name="File" type="string" value="far.target"/></ParameterList>
        </ParameterList>)xml");
    const Network whole = test::wholeNetwork(s, *comm);
    ASSERT_EQ(whole.numNodes(), 4);
    ASSERT_EQ(whole.numStructureNodes(), 3);
    try {
      Simulation simulation(s, comm);
      ADD_FAILURE() << "a target on a massive point was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("far.target:2: node index 3 is out of range [0, 3)"),
                std::string::npos)
          << e.what();
    }
  }
}

// Several structures are one network with IBAMR's index offsets: the same run as one structure
// whose files number all nodes, bit for bit, effects read from each structure's files included.
TEST(Structures, NumberEachStructuresNodesAfterThePreviousOnes) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("structures", *comm);
  dir.write("a.vertex", "3\n0 0 0\n1 0 0\n2 0 0\n");
  dir.write("a.spring", "2\n0 1 0 1\n1 2 0 1\n");
  dir.write("a.beam", "1\n0 1 2 5\n");
  dir.write("a.anchor", "1\n0\n");
  dir.write("b.vertex", "2\n0 1 0\n1 1 0\n");
  dir.write("b.spring", "1\n0 1 20 1\n");
  dir.write("b.target", "1\n1 30\n");
  dir.write("b.xspring", "2\n1 3 15 1\n2 4 15 0.5\n");
  dir.write("b.mass", "1\n0 0.5 40\n");
  dir.write("all.vertex", "5\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n");
  dir.write("all.spring", "5\n0 1 50 1\n1 2 50 1\n3 4 20 1\n1 3 15 1\n2 4 15 0.5\n");
  dir.write("all.beam", "1\n0 1 2 5\n");
  dir.write("all.anchor", "1\n0\n");
  dir.write("all.target", "1\n4 30\n");
  dir.write("all.mass", "1\n3 0.5 40\n");
  const std::string common = R"xml(
      <Parameter name="Length Scale Factor" type="double" value="2"/>
      <Parameter name="Node Mass" type="double" value="0.1"/>)xml";
  const auto effects = [](const std::string& beams, const std::string& targets,
                          const std::string& pins) {
    return "<ParameterList name=\"Effects\"><ParameterList name=\"Beams\">" + beams +
           "</ParameterList><ParameterList name=\"Target Points\">" + targets +
           "</ParameterList><ParameterList name=\"Pinned Nodes\">" + pins +
           "</ParameterList><ParameterList name=\"Gravity\"><Parameter name=\"Acceleration\" "
           "type=\"Array(double)\" value=\"{0, -9.81, 0}\"/></ParameterList></ParameterList>";
  };
  const auto file = [](const std::string& key, const std::string& name) {
    return "<Parameter name=\"" + key + "\" type=\"string\" value=\"" + name + "\"/>";
  };
  const Scene several =
      makeScene(dir, *comm,
                common + R"xml(<ParameterList name="Structures"><ParameterList name="a">)xml" +
                    file("Vertex File", "a.vertex") + file("Spring File", "a.spring") +
                    file("Beam File", "a.beam") + file("Anchor File", "a.anchor") +
                    R"xml(<Parameter name="Uniform Spring Stiffness" type="double" value="50"/>
          </ParameterList><ParameterList name="b">)xml" +
                    file("Vertex File", "b.vertex") + file("Spring File", "b.spring") +
                    file("Target File", "b.target") + file("Cross Spring File", "b.xspring") +
                    file("Massive Points File", "b.mass") + "</ParameterList></ParameterList>" +
                    effects("", "", ""),
                1e-2, 5);
  const Scene one = makeScene(
      dir, *comm,
      common + file("Vertex File", "all.vertex") + file("Spring File", "all.spring") +
          file("Massive Points File", "all.mass") +
          effects(file("File", "all.beam"), file("File", "all.target"), file("File", "all.anchor")),
      1e-2, 5);
  const Network net = test::wholeNetwork(several, *comm), all = test::wholeNetwork(one, *comm);
  ASSERT_EQ(net.structures.size(), 2u);
  EXPECT_EQ(net.structures[0].name, "a");
  EXPECT_EQ(net.structures[1].name, "b");
  EXPECT_EQ(net.structures[1].firstNode, 3);
  EXPECT_EQ(net.structures[1].numNodes, 2);
  EXPECT_EQ(net.numNodes(), 6);
  EXPECT_EQ(net.numMassivePoints, 1);
  EXPECT_EQ(net.linkNodes, all.linkNodes);
  EXPECT_EQ(net.stiffness, all.stiffness);
  // The cross springs' rest lengths are scaled as the structures' are.
  EXPECT_EQ(net.restLength, (std::vector<double>{2, 2, 2, 2, 1, 0}));
  EXPECT_EQ(net.positions, all.positions);
  // One run at a time: a run holds its output folder.
  const auto run = [&](const Scene& scene) {
    Simulation simulation(scene, comm);
    simulation.run();
    return std::make_pair(effectNames(simulation), test::gatherAll(*simulation.state().positions));
  };
  const auto [names, X] = run(several);
  const auto expected = run(one);
  EXPECT_EQ(names, expected.first);
  EXPECT_EQ(X, expected.second);
  // The anchor holds node 0; the rest moved (the cross springs pull node 2 up).
  EXPECT_EQ(X[0], 0.0);
  EXPECT_GT(std::abs(X[3 * 2 + 1]), 1e-2);
}

// A planar run's state is not a 3-D run's (z held at 0): a checkpoint of one does not restart the
// other.
TEST(Dimension, IsPartOfTheCheckpointsNetworkFingerprint) {
  Network network;
  network.positions = {0, 0, 0, 1, 0, 0};
  network.velocities.assign(6, 0.0);
  network.masses = {1, 1};
  network.linkNodes = {0, 1};
  network.stiffness = {10};
  network.restLength = {1};
  const auto spatial = network.fingerprint();
  network.dimension = 2;
  EXPECT_NE(network.fingerprint(), spatial);
}

}  // namespace
