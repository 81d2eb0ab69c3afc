#include "hooke/integrators/bdf2.hpp"

#include <Tpetra_Vector.hpp>

namespace hooke {

Bdf2::Bdf2(const Teuchos::RCP<const Map>& dofMap)
    : previousX_(Teuchos::rcp(new Vector(dofMap))),
      previousU_(Teuchos::rcp(new Vector(dofMap))),
      origin_(Teuchos::rcp(new Vector(dofMap))) {}

StepData Bdf2::predict(const State& state, double dt, Vector& predictor, Vector& velocityOrigin) {
  secondOrder_ = previousDt_ == dt;
  if (secondOrder_) {
    velocityOrigin.update(4.0 / 3.0, *state.positions, -1.0 / 3.0, *previousX_, 0.0);
    Tpetra::deep_copy(predictor, velocityOrigin);
    predictor.update(8.0 * dt / 9.0, *state.velocities, -2.0 * dt / 9.0, *previousU_, 1.0);
    velocityScale_ = 1.5 / dt;
  } else {
    Tpetra::deep_copy(velocityOrigin, *state.positions);
    predictor.update(1.0, *state.positions, dt, *state.velocities, 0.0);
    velocityScale_ = 1.0 / dt;
  }
  Tpetra::deep_copy(*origin_, velocityOrigin);
  const double h = secondOrder_ ? 2.0 * dt / 3.0 : dt;
  return {h * h, velocityScale_, state.time + dt};
}

void Bdf2::advance(State& state, const Vector& solved, double dt) {
  Tpetra::deep_copy(*previousX_, *state.positions);
  Tpetra::deep_copy(*previousU_, *state.velocities);
  previousDt_ = dt;
  state.velocities->update(velocityScale_, solved, -velocityScale_, *origin_, 0.0);
  Tpetra::deep_copy(*state.positions, solved);
  state.time += dt;
}

}  // namespace hooke
