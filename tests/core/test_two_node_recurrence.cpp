// Two free nodes joined by one spring, moving along a line: backward Euler's recurrence in
// closed form, step by step, for 100 steps.
//
// With masses m, stiffness S, rest length R0, stretch y = (x1 - x0) - R0 and relative velocity
// w = u1 - u0, backward Euler gives (the spring force S y' acts on both masses, oppositely)
//   w' = w - (2 S / m) dt y',   y' = y + dt w'   =>   y' = (y + dt w) / (1 + 2 S dt^2 / m),
//   w' = (y' - y) / dt,
// while the centre of mass c moves at constant speed: c' = c + dt (u0 + u1) / 2.
// The motion stays on the line, so the spring's direction never changes and Newton's first
// iterate is exact: the comparison is to round-off.

#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <cmath>

namespace {

using namespace hooke;

TEST(TwoNodeSpring, BackwardEulerRecurrenceOver100Steps) {
  const double m = 0.5, S = 40, R0 = 1.0, dt = 0.03, y0 = 0.2, u0a = -0.1, u0b = 0.7;
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("two-node", *comm);
  dir.write("two.vertex", "2\n0 0 0\n" + std::to_string(R0 + y0) + " 0 0\n");
  dir.write("two.spring", "1\n0 1 " + std::to_string(S) + " " + std::to_string(R0) + "\n");
  dir.write("two.velocity",
            "2\n" + std::to_string(u0a) + " 0 0\n" + std::to_string(u0b) + " 0 0\n");
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <Parameter name="Vertex File" type="string" value="two.vertex"/>
      <Parameter name="Spring File" type="string" value="two.spring"/>
      <Parameter name="Velocity File" type="string" value="two.velocity"/>
      <Parameter name="Node Mass" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="Time Integration">
      <Parameter name="Time Step" type="double" value="0.03"/>
      <Parameter name="Number of Steps" type="int" value="100"/>
    </ParameterList>)" + test::outputSublist(dir)));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  Simulation simulation(scene, comm);

  double y = y0, w = u0b - u0a, c = 0.5 * (R0 + y0);
  const double uc = 0.5 * (u0a + u0b);
  for (int n = 1; n <= 100; ++n) {
    const auto record = simulation.step();
    ASSERT_TRUE(record.newton.converged) << "step " << n << ": " << record.newton.failure;
    const double yNext = (y + dt * w) / (1 + 2 * S * dt * dt / m);
    w = (yNext - y) / dt;
    y = yNext;
    c += dt * uc;
    const auto x = test::gatherAll(*simulation.state().positions);
    const auto u = test::gatherAll(*simulation.state().velocities);
    ASSERT_NEAR(x[0], c - 0.5 * (R0 + y), 1e-13) << "step " << n;
    ASSERT_NEAR(x[3], c + 0.5 * (R0 + y), 1e-13) << "step " << n;
    ASSERT_NEAR(u[3] - u[0], w, 1e-11) << "step " << n;
    ASSERT_NEAR(0.5 * (u[0] + u[3]), uc, 1e-12) << "step " << n;
    for (int k : {1, 2, 4, 5}) ASSERT_EQ(x[k], 0.0) << "left the line at step " << n;
  }
  // Backward Euler's amplitude loss is visible: the stretch has decayed, not just oscillated.
  EXPECT_LT(std::hypot(y, w / std::sqrt(2 * S / m)), 0.5 * y0);
}

}  // namespace
