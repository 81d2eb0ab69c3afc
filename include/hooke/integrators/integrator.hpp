#pragma once
// A time integrator turns "advance the state by dt" into one step problem r(X) = M (X - Z) -
// h^2 F(X) = 0: it supplies the predictor Z, the force scale h^2, how velocities at the new time
// follow from X (for dashpots), and the Newton initial guess, and recovers the velocity once X is
// known. It knows nothing of the forces.

#include "hooke/problem/step_problem.hpp"

#include <Teuchos_ParameterList.hpp>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace hooke {

/// The state between steps: positions and velocities of the owned nodes, and the clock.
struct State {
  Teuchos::RCP<Vector> positions, velocities;
  double time = 0;
  long step = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  /// True for a method that steps without solving (Velocity Verlet): the predictor is then
  /// the new positions, and advance() evaluates the forces there itself.
  virtual bool isExplicit() const { return false; }
  /// An explicit method's step to `solved` (its predictor, pins held), before advance():
  /// evaluates what the step needs there and returns why it must not be taken ("": it may).
  virtual std::string checkStep(const State& /*state*/, const Vector& /*solved*/, double /*dt*/) {
    return "";
  }
  /// The largest step that stays stable from `state` (the same on every rank): unbounded for
  /// the implicit methods.
  virtual double stabilityLimit(const State& /*state*/) const {
    return std::numeric_limits<double>::infinity();
  }

  /// The h of r = M (X - Z) - h^2 F(X) in the steps of size dt the method settles into (BDF2's
  /// first step is Backward Euler's): the step Hooke's default linear solver is chosen for.
  virtual double forceStep(double dt) const { return dt; }

  /// For a step of size dt from `state`: sets the predictor Z and the velocity origin Y
  /// (U = c (X - Y) at the new time) and returns h^2, c and the new time. Called again when a
  /// solve is retried, so it must not change the history.
  virtual StepData predict(const State& state, double dt, Vector& predictor,
                           Vector& velocityOrigin) = 0;
  /// Accepts the solved positions of a step of size dt: updates positions, velocities and time
  /// (the step count is the simulation's: a step may be taken in several sub-steps).
  virtual void advance(State& state, const Vector& solved, double dt) = 0;
  /// After predict() and before advance(): writes into `error` the estimated local error of the
  /// solved positions (Milne's device: the gap to an explicit predictor of the same order,
  /// scaled by the ratio of the two error constants) and returns the step's order p, so that
  /// the error is O(dt^(p+1)).
  virtual int localError(const State& state, const Vector& solved, double dt,
                         Vector& error) const = 0;

  /// What a checkpoint must keep besides the state: history vectors (BDF2's previous step)
  /// and the step size they belong to. Restoring writes into the same vectors.
  virtual std::vector<Teuchos::RCP<Vector>> history() const { return {}; }
  virtual double historyDt() const { return 0; }
  virtual void setHistoryDt(double) {}
};

/// The `Time Integration` sublist: every key with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validTimeIntegrationParameters();

/// The integrator the validated `Time Integration` sublist names, for the states of `problem`
/// (an explicit one evaluates its forces).
std::unique_ptr<Integrator> makeIntegrator(const Teuchos::ParameterList& params,
                                           const Teuchos::RCP<StepProblem>& problem);

}  // namespace hooke
