#include "hooke/integrators/backward_euler.hpp"

#include <Tpetra_Vector.hpp>

namespace hooke {

StepData BackwardEuler::predict(const State& state, double dt, Vector& predictor,
                                Vector& velocityOrigin) {
  predictor.update(1.0, *state.positions, dt, *state.velocities, 0.0);
  Tpetra::deep_copy(velocityOrigin, *state.positions);
  return {dt * dt, 1.0 / dt, state.time + dt};
}

void BackwardEuler::advance(State& state, const Vector& solved, double dt) {
  // (X - X^n) / dt, not X/dt - X^n/dt: the difference first, exact for nearby coordinates,
  // then one rounding (the other order loses ~1e-7 relative at coordinates of 1e7).
  state.velocities->update(1.0, solved, -1.0, *state.positions, 0.0);
  state.velocities->scale(1.0 / dt);
  Tpetra::deep_copy(*state.positions, solved);
  state.time += dt;
}

int BackwardEuler::localError(const State& state, const Vector& solved, double dt,
                              Vector& error) const {
  return backwardEulerError(state, solved, dt, error);
}

int backwardEulerError(const State& state, const Vector& solved, double dt, Vector& error) {
  error.update(-0.5, solved, 0.5, *state.positions, 0.0);
  error.update(0.5 * dt, *state.velocities, 1.0);
  return 1;
}

}  // namespace hooke
