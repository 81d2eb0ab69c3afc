#pragma once
// Backward Euler, the seed's method: (U - U^n)/dt = M^-1 F(X), (X - X^n)/dt = U. Eliminating U
// gives the step problem with Z = X^n + dt U^n and h = dt; then U = (X - X^n)/dt, so the velocity
// origin is Y = X^n and c = 1/dt.

#include "hooke/integrators/integrator.hpp"

namespace hooke {

class BackwardEuler final : public Integrator {
 public:
  std::string name() const override { return "Backward Euler"; }
  StepData predict(const State& state, double dt, Vector& predictor,
                   Vector& velocityOrigin) override;
  void advance(State& state, const Vector& solved, double dt) override;
};

}  // namespace hooke
