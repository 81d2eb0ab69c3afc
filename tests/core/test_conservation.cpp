// Properties of the solution that do not depend on one case's numbers:
//  * total linear momentum of a free network is conserved (central link forces, no pins);
//  * Newton converges quadratically on a smooth case (full tangent, exact linear solves);
//  * with no external work, backward Euler never increases the energy.

#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace hooke;

/// A prestressed random network with random initial velocities (drifting as a whole).
Scene freeNetwork(const test::ScratchDir& dir, const Teuchos::Comm<int>& comm, int steps) {
  std::string velocities = "200\n";
  for (int k = 0; k < 200; ++k)
    velocities += std::to_string(std::sin(1.3 * k) + 0.5) + " " +
                  std::to_string(std::cos(0.7 * k)) + " " + std::to_string(std::sin(0.4 * k + 1)) +
                  "\n";
  dir.write("net.velocity", velocities);
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Random Network"/>
        <Parameter name="Number of Nodes" type="int" value="200"/>
        <Parameter name="Neighbours" type="int" value="6"/>
        <Parameter name="Stiffness" type="double" value="50"/>
        <Parameter name="Maximum Stiffness" type="double" value="5000"/>
        <Parameter name="Rest Length Factor" type="double" value="0.9"/>
        <Parameter name="Position Jitter" type="double" value="0.1"/>
        <Parameter name="Seed" type="int" value="11"/>
      </ParameterList>
      <Parameter name="Velocity File" type="string" value="net.velocity"/>
      <Parameter name="Node Mass" type="double" value="0.05"/>
    </ParameterList>
    <ParameterList name="Time Integration">
      <Parameter name="Time Step" type="double" value="0.01"/>
      <Parameter name="Number of Steps" type="int" value=")" +
                                                         std::to_string(steps) + R"("/>
    </ParameterList>)" + test::outputSublist(dir)));
  return loadScene(xml, SceneOptions(), comm);
}

TEST(Conservation, LinearMomentumOfAFreeNetwork) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("momentum", *comm);
  const Scene scene = freeNetwork(dir, *comm, 20);
  Simulation simulation(scene, comm);
  std::vector<StepRecord> steps;
  const auto& summary = simulation.run([&](const StepRecord& step) { steps.push_back(step); });
  const auto& p0 = summary.initial.momentum;
  const double scale = std::sqrt(p0[0] * p0[0] + p0[1] * p0[1] + p0[2] * p0[2]);
  ASSERT_GT(scale, 1.0);
  for (const auto& step : steps)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(step.invariants.momentum[c], p0[c], 1e-12 * scale) << "step " << step.step;
}

TEST(Conservation, EnergyNeverIncreasesWithoutExternalWork) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("energy", *comm);
  const Scene scene = freeNetwork(dir, *comm, 20);
  Simulation simulation(scene, comm);
  std::vector<StepRecord> steps;
  const auto& summary = simulation.run([&](const StepRecord& step) { steps.push_back(step); });
  double previous = summary.initial.kinetic + summary.initial.potential;
  for (const auto& step : steps) {
    const double energy = step.invariants.kinetic + step.invariants.potential;
    EXPECT_LE(energy, previous * (1 + 1e-12)) << "step " << step.step;
    previous = energy;
  }
  EXPECT_LT(previous, 0.99 * (summary.initial.kinetic + summary.initial.potential));
}

TEST(NewtonConvergence, QuadraticOnASmoothCase) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("quadratic", *comm);
  // A jittered lattice ringing down: smooth, and stiff enough (h^2 S / M = 5) that Newton
  // needs several iterations. Exact linear solves, so only Newton's own convergence is seen.
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Nodes X" type="int" value="8"/>
        <Parameter name="Nodes Y" type="int" value="8"/>
        <Parameter name="Nodes Z" type="int" value="8"/>
        <Parameter name="Spacing" type="double" value="0.1"/>
        <Parameter name="Stiffness" type="double" value="500"/>
        <Parameter name="Diagonal Stiffness" type="double" value="250"/>
        <Parameter name="Position Jitter" type="double" value="0.15"/>
      </ParameterList>
      <Parameter name="Node Mass" type="double" value="0.01"/>
    </ParameterList>
    <ParameterList name="Time Integration">
      <Parameter name="Time Step" type="double" value="0.01"/>
    </ParameterList>
    <ParameterList name="Nonlinear Solver">
      <Parameter name="Relative Tolerance" type="double" value="1e-15"/>
      <Parameter name="Forcing Term" type="string" value="Constant"/>
    </ParameterList>)" + test::outputSublist(dir)));
  // Exact linear solves: Eisenstat-Walker forcing terms converge superlinearly by design.
  SceneOptions options;
  options.overrides = {
      "Linear Solver/Linear Solver Types/Belos/Solver Types/Pseudo Block CG/Convergence "
      "Tolerance=1e-14"};
  const Scene scene = loadScene(xml, options, *comm);
  Simulation simulation(scene, comm);
  const auto record = simulation.step();
  const auto& r = record.newton.residualNorms;
  std::string history;
  for (size_t k = 0; k < r.size(); ++k) {
    char entry[64];
    std::snprintf(entry, sizeof entry, " %.3e(%d)", r[k],
                  k ? record.newton.linearIterations[k - 1] : 0);
    history += entry;
  }
  // Quadratic convergence: C_k = ||r_{k+1}|| / ||r_k||^2 stays bounded while ||r_k|| falls by
  // orders of magnitude (linear convergence would make C_k grow like 1 / ||r_k||: a factor 1e2
  // or more per iteration here). The last three pairs above the round-off floor are the
  // asymptotic phase; the first iterates of a jittered lattice are not yet in it.
  const double floor = 1e-12 * r[0];
  std::vector<double> C;
  for (size_t k = 0; k + 1 < r.size() && r[k + 1] > floor; ++k)
    C.push_back(r[k + 1] / (r[k] * r[k]));
  ASSERT_GE(C.size(), 3u) << history;
  EXPECT_LT(r[C.size()] / r[0], 1e-8) << "the pairs checked must span the fast phase:" << history;
  const auto [lo, hi] = std::minmax_element(C.end() - 3, C.end());
  EXPECT_LT(*hi / *lo, 30.0) << "||r_k+1|| / ||r_k||^2 varies too much:" << history;
}

}  // namespace
