#include "hooke/integrators/bdf2.hpp"

#include "hooke/integrators/backward_euler.hpp"

#include <Tpetra_Vector.hpp>

namespace hooke {

namespace {
/// Largest step ratio taken with the BDF2 formula (zero-stable below 1 + sqrt(2)).
constexpr double kMaxRatio = 2.4;
}  // namespace

Bdf2::Bdf2(const Teuchos::RCP<const Map>& dofMap)
    : previousX_(Teuchos::rcp(new Vector(dofMap))),
      previousU_(Teuchos::rcp(new Vector(dofMap))),
      origin_(Teuchos::rcp(new Vector(dofMap))) {}

StepData Bdf2::predict(const State& state, double dt, Vector& predictor, Vector& velocityOrigin) {
  const double w = previousDt_ > 0 ? dt / previousDt_ : 0;
  secondOrder_ = previousDt_ > 0 && w <= kMaxRatio;
  double h = dt;
  if (secondOrder_) {
    const double a = (1 + w) * (1 + w) / (1 + 2 * w), b = w * w / (1 + 2 * w);
    h = dt * (1 + w) / (1 + 2 * w);
    velocityOrigin.update(a, *state.positions, -b, *previousX_, 0.0);
    Tpetra::deep_copy(predictor, velocityOrigin);
    predictor.update(h * a, *state.velocities, -h * b, *previousU_, 1.0);
  } else {
    Tpetra::deep_copy(velocityOrigin, *state.positions);
    predictor.update(1.0, *state.positions, dt, *state.velocities, 0.0);
  }
  velocityScale_ = 1.0 / h;
  Tpetra::deep_copy(*origin_, velocityOrigin);
  return {h * h, velocityScale_, state.time + dt};
}

void Bdf2::advance(State& state, const Vector& solved, double dt) {
  Tpetra::deep_copy(*previousX_, *state.positions);
  Tpetra::deep_copy(*previousU_, *state.velocities);
  previousDt_ = dt;
  // The difference first, as in BackwardEuler::advance.
  state.velocities->update(1.0, solved, -1.0, *origin_, 0.0);
  state.velocities->scale(velocityScale_);
  Tpetra::deep_copy(*state.positions, solved);
  state.time += dt;
}

int Bdf2::localError(const State& state, const Vector& solved, double dt, Vector& error) const {
  if (!secondOrder_) return backwardEulerError(state, solved, dt, error);
  const double w = dt / previousDt_;
  const double C = (1 + w) * (1 + w) / (6 * w * (1 + 2 * w));  // |C|
  const double D = 1.0 / 6.0 + 1.0 / (4 * w);
  const double k = C / (D + C);
  const double curvature = dt * dt / (2 * previousDt_);
  // k (X - P), P = X^n + dt U^n + curvature (U^n - U^(n-1))
  error.update(k, solved, -k, *state.positions, 0.0);
  error.update(-k * (dt + curvature), *state.velocities, k * curvature, *previousU_, 1.0);
  return 2;
}

}  // namespace hooke
