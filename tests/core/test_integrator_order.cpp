// The integrators against the exact solution of one linear mode: two free nodes joined by a
// spring along a line, centre of mass at rest, stretch y(t) = y0 cos(w t) + (v0 / w) sin(w t)
// with w^2 = 2 S / m.
//  * measured order of accuracy at a fixed final time: backward Euler 1, BDF2 2, Velocity
//    Verlet 2 (within 0.1); Velocity Verlet's energy does not drift, and its stability limit
//    is the exact 2 / w;
//  * backward Euler's energy decays by exactly 1 / (1 + w^2 dt^2) a step;
//  * the local error estimates are right: backward Euler's matches the true error of a step
//    from the exact state, BDF2's falls as dt^3;
//  * adaptive steps keep the estimate within the tolerance, land on the end time, and their
//    true error falls with the tolerance as tol^(1/2) (BE) and tol^(2/3) (BDF2).

#include "hooke/core/error.hpp"
#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <cmath>

namespace {

using namespace hooke;

constexpr double kMass = 0.5, kStiffness = 20, kRest = 1, kStretch = 0.1, kSpeed = 0.4;

/// The two-node scene in `dir`, with the given method, step and step count.
/// `speed`: the rate at which the two nodes part at the start (negative: they approach).
Scene mode(const test::ScratchDir& dir, const Teuchos::Comm<int>& comm, const std::string& method,
           double dt, int steps, const std::vector<std::string>& extra = {},
           double speed = kSpeed) {
  char text[256];
  std::snprintf(text, sizeof text, "2\n0 0 0\n%.17g 0 0\n", kRest + kStretch);
  dir.write("two.vertex", text);
  std::snprintf(text, sizeof text, "1\n0 1 %.17g %.17g\n", kStiffness, kRest);
  dir.write("two.spring", text);
  std::snprintf(text, sizeof text, "2\n%.17g 0 0\n%.17g 0 0\n", -speed / 2, speed / 2);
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
  options.overrides.insert(options.overrides.end(), extra.begin(), extra.end());
  return loadScene(xml, options, comm);
}

double exactStretch(double t) {
  const double w = std::sqrt(2 * kStiffness / kMass);
  return kStretch * std::cos(w * t) + kSpeed / w * std::sin(w * t);
}

/// Runs the two-node scene; the error of the stretch at the end, and the run's summary.
double runError(const std::string& method, double dt, int steps,
                const std::vector<std::string>& extra, std::vector<StepRecord>* records = nullptr) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("order-" + method.substr(0, 4), *comm);
  const Scene scene = mode(dir, *comm, method, dt, steps, extra);
  Simulation simulation(scene, comm);
  simulation.run([&](const StepRecord& step) {
    if (records) records->push_back(step);
  });
  const auto X = test::gatherAll(*simulation.state().positions);
  return std::abs(X[3] - X[0] - kRest - exactStretch(simulation.state().time));
}

double stretchError(const std::string& method, double dt, double T) {
  return runError(method, dt, static_cast<int>(std::lround(T / dt)), {});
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

TEST(IntegratorOrder, VelocityVerletIsSecondOrder) { expectOrder("Velocity Verlet", 2.0); }

TEST(IntegratorOrder, VelocityVerletKeepsTheEnergyWithoutDrift) {
  // Symplectic: the energy oscillates by O((w dt)^2) about its start and does not drift, where
  // backward Euler's decays. 3000 steps at w dt = 0.18 are 86 periods.
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("verlet-energy", *comm);
  const double dt = 0.02, w = std::sqrt(2 * kStiffness / kMass);
  const Scene scene = mode(dir, *comm, "Velocity Verlet", dt, 3000);
  Simulation simulation(scene, comm);
  std::vector<double> energies;
  const auto& summary = simulation.run([&](const StepRecord& step) {
    energies.push_back(step.invariants.kinetic + step.invariants.potential);
  });
  const double start = summary.initial.kinetic + summary.initial.potential;
  const auto largestDeviation = [&](size_t from, size_t to) {
    double largest = 0;
    for (size_t s = from; s < to; ++s)
      largest = std::max(largest, std::abs(energies[s] - start) / start);
    return largest;
  };
  const double early = largestDeviation(0, 300), late = largestDeviation(2700, 3000);
  EXPECT_LT(early, 0.25 * w * dt * w * dt);
  EXPECT_GT(early, 0.0) << "the energy of a discrete orbit is not exactly conserved";
  EXPECT_LT(late, 1.05 * early) << "the energy drifted: early " << early << ", late " << late;
}

TEST(IntegratorOrder, VelocityVerletKnowsItsStabilityLimit) {
  // One spring: Gershgorin's bound is exact, w^2 = 2 S / m, and the limit is 2 / w.
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("verlet-limit", *comm);
  const double limit = 2 / std::sqrt(2 * kStiffness / kMass);
  {
    const Scene below = mode(dir, *comm, "Velocity Verlet", 0.99 * limit, 1);
    Simulation simulation(below, comm);
    EXPECT_NEAR(simulation.run().stabilityLimit, limit, 1e-12 * limit);
  }
  {
    // A Ground, untouched at the start: a contact may begin in any step, so its stiffness
    // over the mass counts from the start (Weyl's bound: the frequencies add in squares).
    const double k = 1000, withGround = 2 / std::sqrt(2 * kStiffness / kMass + k / kMass);
    const Scene ground =
        mode(dir, *comm, "Velocity Verlet", 0.99 * withGround, 1,
             {"Scene/Effects/Ground/Stiffness=1000", "Scene/Effects/Ground/Offset=-1"});
    Simulation simulation(ground, comm);
    EXPECT_NEAR(simulation.run().stabilityLimit, withGround, 1e-12 * withGround);
  }
  const Scene above = mode(dir, *comm, "Velocity Verlet", 1.01 * limit, 1);
  try {
    Simulation refused(above, comm);
    ADD_FAILURE() << "a Time Step above the stability limit was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
  }
}

TEST(IntegratorOrder, VelocityVerletRefusesWhatItsStepsCannotFollow) {
  // Two nodes driven at each other. The spring stiffens as it collapses (|T| / R = S (R0 / R -
  // 1) > S below R0 / 2), and where its ends pass each other its force flips: both within a
  // step, where the secant check of the whole step saw nothing (a head-on pass at 0.9 of the
  // limit finished with exit 0 and its energy grown twelvefold).
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("verlet-collapse", *comm);
  const double limit = 2 / std::sqrt(2 * kStiffness / kMass);
  struct Outcome {
    std::string failure;
    int rejected = 0;
    double energyChange = 0;  ///< the largest |E - E0| / E0 of the steps
  };
  const auto approach = [&](double speed, double fraction) {
    const Scene scene = mode(dir, *comm, "Velocity Verlet", fraction * limit, 40, {}, -speed);
    const double start = kMass * speed * speed / 4 + kStiffness * kStretch * kStretch / 2;
    Simulation simulation(scene, comm);
    Outcome outcome;
    try {
      simulation.run([&](const StepRecord& step) {
        outcome.rejected += step.rejected;
        const double energy = step.invariants.kinetic + step.invariants.potential;
        outcome.energyChange = std::max(outcome.energyChange, std::abs(energy - start) / start);
      });
    } catch (const SolverError& e) {
      outcome.failure = e.what();
    }
    return outcome;
  };
  // E0 = 50 > S R0^2 / 2 = 10: nothing stops the ends before zero length. The first step
  // jumps across (4 > R0), halved ones meet the crossing itself: the run fails.
  const Outcome pass = approach(20, 0.9);
  EXPECT_NE(pass.failure.find("passed each other"), std::string::npos) << pass.failure;
  // E0 = 7.2: the spring turns them at R = 0.15 R0, where |T| / R = 5.7 S bounds the limit at
  // 0.42 of the start's. Those steps at half the start's limit are refused and halved; the
  // run completes, its energy within what Verlet keeps at such steps (0.22 measured).
  const Outcome bounce = approach(7.55, 0.5);
  EXPECT_EQ(bounce.failure, "");
  EXPECT_GT(bounce.rejected, 0);
  EXPECT_LT(bounce.energyChange, 0.3);
}

TEST(IntegratorOrder, BackwardEulerEnergyDecaysByTheAnalyticFactor) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("be-energy", *comm);
  const double dt = 0.02, w2 = 2 * kStiffness / kMass;
  const Scene scene = mode(dir, *comm, "Backward Euler", dt, 30);
  Simulation simulation(scene, comm);
  std::vector<StepRecord> steps;
  const auto& summary = simulation.run([&](const StepRecord& step) { steps.push_back(step); });
  double previous = summary.initial.kinetic + summary.initial.potential;
  for (const auto& step : steps) {
    const double energy = step.invariants.kinetic + step.invariants.potential;
    EXPECT_NEAR(energy / previous, 1 / (1 + w2 * dt * dt), 1e-6) << "step " << step.step;
    previous = energy;
  }
}

TEST(LocalErrorEstimate, BackwardEulerMatchesTheTrueErrorOfOneStep) {
  // The estimate is of the largest node displacement error relative to the network's size;
  // each node carries half the stretch error.
  const double size = kRest + kStretch;
  for (double dt : {0.004, 0.002, 0.001}) {
    std::vector<StepRecord> steps;
    const double error = runError("Backward Euler", dt, 1, {}, &steps);
    const double estimate = steps.at(0).errorEstimate * size;
    EXPECT_NEAR(estimate / (error / 2), 1.0, 10 * dt) << "dt = " << dt;
  }
}

TEST(LocalErrorEstimate, Bdf2EstimateFallsAsDtCubed) {
  // The step ending at t = 0.1: long after the backward-Euler start, whose O(dt^2) history
  // error Milne's device cannot tell from the step's own until BDF2's parasitic root damps it.
  double previous = 0;
  for (double dt : {0.004, 0.002, 0.001}) {
    std::vector<StepRecord> steps;
    runError("BDF2", dt, static_cast<int>(std::lround(0.1 / dt)), {}, &steps);
    const double estimate = steps.back().errorEstimate;
    if (previous > 0) {
      EXPECT_NEAR(std::log2(previous / estimate), 3.0, 0.1) << "dt = " << dt;
    }
    previous = estimate;
  }
}

/// `order`: the method's; the global error then falls as Tolerance^(order / (order + 1)).
void expectAdaptive(const std::string& method, int order) {
  const double T = 1.0, dt = 0.001;
  double previous = 0;
  for (const char* tolerance : {"1e-4", "1e-5", "1e-6"}) {
    std::vector<StepRecord> steps;
    const double error =
        runError(method, dt, static_cast<int>(std::lround(T / dt)),
                 {std::string("Time Integration/Adaptive/Tolerance=") + tolerance}, &steps);
    const double tol = std::stod(tolerance);
    double largest = 0, time = 0;
    for (const auto& step : steps) {
      EXPECT_LE(step.errorEstimate, tol) << method << " step " << step.step;
      EXPECT_TRUE(step.newton.converged);
      largest = std::max(largest, step.dt);
      time += step.dt;
    }
    EXPECT_NEAR(time, T, 1e-12) << method << ": the steps must add up to the end time";
    EXPECT_GT(largest, dt) << method << ": the controller never grew the step";
    // Local error ~ dt^(order + 1) ~ tol, global error ~ dt^order.
    if (previous > 0) {
      EXPECT_NEAR(std::log10(previous / error), order / (order + 1.0), 0.1)
          << method << " at tolerance " << tol << ": error " << error << " after " << steps.size()
          << " steps";
    }
    previous = error;
  }
}

TEST(AdaptiveSteps, BackwardEulerKeepsTheErrorEstimateWithinTolerance) {
  expectAdaptive("Backward Euler", 1);
}

TEST(AdaptiveSteps, Bdf2KeepsTheErrorEstimateWithinTolerance) { expectAdaptive("BDF2", 2); }

}  // namespace
