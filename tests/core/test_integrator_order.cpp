// The integrators against the exact solution of one linear mode: two free nodes joined by a
// spring along a line, centre of mass at rest, stretch y(t) = y0 cos(w t) + (v0 / w) sin(w t)
// with w^2 = 2 S / m.
//  * measured order of accuracy at a fixed final time: backward Euler 1, BDF2 2 (within 0.1);
//  * backward Euler's energy decays by exactly 1 / (1 + w^2 dt^2) a step.

#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <cmath>

namespace {

using namespace hooke;

constexpr double kMass = 0.5, kStiffness = 20, kRest = 1, kStretch = 0.1, kSpeed = 0.4;

/// The two-node scene in `dir`, with the given method, step and step count.
Scene mode(const test::ScratchDir& dir, const Teuchos::Comm<int>& comm, const std::string& method,
           double dt, int steps) {
  char text[256];
  std::snprintf(text, sizeof text, "2\n0 0 0\n%.17g 0 0\n", kRest + kStretch);
  dir.write("two.vertex", text);
  std::snprintf(text, sizeof text, "1\n0 1 %.17g %.17g\n", kStiffness, kRest);
  dir.write("two.spring", text);
  std::snprintf(text, sizeof text, "2\n%.17g 0 0\n%.17g 0 0\n", -kSpeed / 2, kSpeed / 2);
  dir.write("two.velocity", text);
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <Parameter name="Vertex File" type="string" value="two.vertex"/>
      <Parameter name="Spring File" type="string" value="two.spring"/>
      <Parameter name="Velocity File" type="string" value="two.velocity"/>
      <Parameter name="Node Mass" type="double" value="0.5"/>
    </ParameterList>)" + test::outputSublist(dir)));
  SceneOptions options;
  char dtText[64];
  std::snprintf(dtText, sizeof dtText, "%.17g", dt);
  options.overrides = {"Time Integration/Method=" + method,
                       std::string("Time Integration/Time Step=") + dtText,
                       "Time Integration/Number of Steps=" + std::to_string(steps),
                       // Tight solves: the error measured must be the integrator's alone.
                       "Nonlinear Solver/Relative Tolerance=1e-13"};
  return loadScene(xml, options, comm);
}

double stretchError(const std::string& method, double dt, double T) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("order-" + method.substr(0, 4), *comm);
  const int steps = static_cast<int>(std::lround(T / dt));
  const Scene scene = mode(dir, *comm, method, dt, steps);
  Simulation simulation(scene, comm);
  simulation.run();
  const auto X = test::gatherAll(*simulation.state().positions);
  const double w = std::sqrt(2 * kStiffness / kMass);
  const double exact = kStretch * std::cos(w * T) + kSpeed / w * std::sin(w * T);
  return std::abs(X[3] - X[0] - kRest - exact);
}

void expectOrder(const std::string& method, double expected) {
  const double T = 1.0;
  // w dt <= 0.02: the asymptotic regime, where the error halves (BE) or quarters (BDF2).
  double previous = stretchError(method, 0.002, T);
  for (double dt : {0.001, 0.0005}) {
    const double error = stretchError(method, dt, T);
    const double order = std::log2(previous / error);
    EXPECT_NEAR(order, expected, 0.1) << method << " at dt = " << dt << ": error " << error;
    previous = error;
  }
}

TEST(IntegratorOrder, BackwardEulerIsFirstOrder) { expectOrder("Backward Euler", 1.0); }

TEST(IntegratorOrder, Bdf2IsSecondOrder) { expectOrder("BDF2", 2.0); }

TEST(IntegratorOrder, BackwardEulerEnergyDecaysByTheAnalyticFactor) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("be-energy", *comm);
  const double dt = 0.02, w2 = 2 * kStiffness / kMass;
  const Scene scene = mode(dir, *comm, "Backward Euler", dt, 30);
  Simulation simulation(scene, comm);
  const auto& summary = simulation.run();
  double previous = summary.initial.kinetic + summary.initial.potential;
  for (const auto& step : summary.steps) {
    const double energy = step.invariants.kinetic + step.invariants.potential;
    EXPECT_NEAR(energy / previous, 1 / (1 + w2 * dt * dt), 1e-6) << "step " << step.step;
    previous = energy;
  }
}

}  // namespace
