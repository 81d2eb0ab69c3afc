#pragma once
// BDF2 with variable steps, second order. With w = dt / dt_prev, a = (1 + w)^2 / (1 + 2w),
// b = w^2 / (1 + 2w) and beta = dt (1 + w) / (1 + 2w), both X and U obey
//   X = a X^n - b X^(n-1) + beta U,   U = a U^n - b U^(n-1) + beta M^-1 F(X),
// (w = 1: the familiar (3 X - 4 X^n + X^(n-1)) / (2 dt) = U). Eliminating U gives the same step
// problem with Y = a X^n - b X^(n-1), Z = Y + beta (a U^n - b U^(n-1)), h = beta, and then
// U = (X - Y) / beta. The formula is zero-stable only for w < 1 + sqrt(2); the first step, and a
// step more than 2.4 times its predecessor (after a cut of several halvings), are backward
// Euler: stable, first order for that one step.
//
// Local error: x(t + dt) - X = C dt^3 x''' with C = -(1 + w)^2 / (6 w (1 + 2w)) (C = -2/9 at
// w = 1). The explicit predictor P = X^n + dt U^n + (dt^2 / (2 dt_prev)) (U^n - U^(n-1)) has
// x(t + dt) - P = D dt^3 x''' with D = 1/6 + 1/(4w); so X - P = (D - C) dt^3 x''' and the error
// is about |C| / (D - C) |X - P| (8/23 |X - P| at w = 1).

#include "hooke/integrators/integrator.hpp"

namespace hooke {

class Bdf2 final : public Integrator {
 public:
  explicit Bdf2(const Teuchos::RCP<const Map>& dofMap);

  std::string name() const override { return "BDF2"; }
  StepData predict(const State& state, double dt, Vector& predictor,
                   Vector& velocityOrigin) override;
  void advance(State& state, const Vector& solved, double dt) override;
  int localError(const State& state, const Vector& solved, double dt, Vector& error) const override;
  /// At a constant step, h = dt (1 + w) / (1 + 2 w) with w = 1.
  double forceStep(double dt) const override { return 2 * dt / 3; }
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
