#pragma once
// BDF2, second order: (3 X - 4 X^n + X^(n-1)) / (2 dt) = U, (3 U - 4 U^n + U^(n-1)) / (2 dt) =
// M^-1 F(X). Eliminating U gives the same step problem with
//   Y = (4 X^n - X^(n-1)) / 3,   Z = Y + (2 dt / 3)(4 U^n - U^(n-1)) / 3,   h = 2 dt / 3,
// and U = (3 / (2 dt)) (X - Y). It needs the previous step taken with the same dt: the first
// step, and the first sub-step after a step was cut, are backward Euler (stable, first order
// for that one step).

#include "hooke/integrators/integrator.hpp"

namespace hooke {

class Bdf2 final : public Integrator {
 public:
  explicit Bdf2(const Teuchos::RCP<const Map>& dofMap);

  std::string name() const override { return "BDF2"; }
  StepData predict(const State& state, double dt, Vector& predictor,
                   Vector& velocityOrigin) override;
  void advance(State& state, const Vector& solved, double dt) override;
  std::vector<Teuchos::RCP<Vector>> history() const override { return {previousX_, previousU_}; }
  double historyDt() const override { return previousDt_; }
  void setHistoryDt(double dt) override { previousDt_ = dt; }

 private:
  Teuchos::RCP<Vector> previousX_, previousU_, origin_;
  double previousDt_ = 0;  ///< 0: no history yet
  bool secondOrder_ = false;
  double velocityScale_ = 0;
};

}  // namespace hooke
