#pragma once
// Velocity Verlet, the explicit, symplectic, second-order method, for the scenes where explicit
// steps win (dt near the stability limit, accuracy wanted at every step). With a = M^-1 F:
//   X = X^n + dt U^n + dt^2 / 2 a^n,   a^(n+1) = M^-1 F(X, U^(n+1/2)),
//   U^(n+1) = U^n + dt / 2 (a^n + a^(n+1)),
// one force evaluation a step and no solve. Velocity-dependent forces (dashpots, target points'
// damping) take the half-step velocity U^(n+1/2) = U^n + dt / 2 a^n, as explicit dissipative
// dynamics does; the method is then first order in the damping and no longer symplectic.
//
// Stable for dt <= 2 / w_max (sqrt(1 + z^2) - z) with z = g / (2 w_max) (Belytschko, Liu and
// Moran, "Nonlinear Finite Elements", 2000, sec. 6.2: central differences with damping), where
// w_max^2 bounds the eigenvalues of M^-1 K and g those of M^-1 C (C the damping matrix).
// stabilityLimit() bounds both by Gershgorin's discs of the scene's own Newton matrix at the
// initial state: a safe estimate, exact for a single spring.

#include "hooke/integrators/integrator.hpp"

namespace hooke {

class VelocityVerlet final : public Integrator {
 public:
  /// Forces and masses come from `problem`, which the step's predict() set up.
  explicit VelocityVerlet(Teuchos::RCP<StepProblem> problem);

  std::string name() const override { return "Velocity Verlet"; }
  bool isExplicit() const override { return true; }
  StepData predict(const State& state, double dt, Vector& predictor,
                   Vector& velocityOrigin) override;
  void advance(State& state, const Vector& solved, double dt) override;
  /// No estimate: Velocity Verlet takes fixed steps (the scene's Adaptive is refused).
  int localError(const State& state, const Vector& solved, double dt, Vector& error) const override;
  /// The acceleration of the current state, kept so that a restart continues bit for bit.
  std::vector<Teuchos::RCP<Vector>> history() const override { return {acceleration_}; }
  /// 1 once the acceleration of the current state is known, else 0.
  double historyDt() const override { return known_ ? 1.0 : 0.0; }
  void setHistoryDt(double dt) override { known_ = dt > 0; }

  /// By the bound in the header's comment; infinite when no force depends on X or U.
  double stabilityLimit(const State& state) const override;

 private:
  /// acceleration_ = M^-1 F at positions x, with U = x - origin, at `time`; zero at pins.
  void accelerate(const Vector& x, double time);

  Teuchos::RCP<StepProblem> problem_;
  Teuchos::RCP<Vector> acceleration_, force_, origin_;
  bool known_ = false;
};

}  // namespace hooke
