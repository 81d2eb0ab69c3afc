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
// stabilityLimit() bounds both by Gershgorin's discs of the scene's own tangent (K and C, no
// masses) at the initial state, plus, for a contact (Ground), its stiffness over the lightest
// node's mass, whether or not a node touches at the start: a safe estimate, exact for a single
// spring.
//
// A network can stiffen as it moves (a contact starts, links stretch or collapse), so each step
// is also watched: the mass-weighted ratio q = |a(X) - a(X^n)|_M / |X - X^n|_M, both at the new
// time and velocities, is at most w_max^2 of the tangent between X^n and X (M^-1 K is
// self-adjoint in the M inner product), and tends to w^2 of the mode that grows when one does.
// A step with q dt^2 > 4 is refused, and the simulation halves it (Time Integration/Maximum
// Step Halvings). The check costs a reduction a step; a^n stands in for a(X^n) at the new time
// until the difference says more, and only then are the forces at X^n evaluated again.
//
// The secant averages over the step, so it misses a stiffness that rises within one: a link
// collapsing towards zero length (its rotational stiffness |T|/R grows without bound) or whose
// ends pass each other (its force flips). The effects report those (Effect::stiffening): the
// bound is then taken again at the new positions, or the step is refused outright.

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
  /// The acceleration at `solved`, kept for advance(); refuses the step (a reason) when it
  /// is unstable, by the check in the header's comment.
  std::string checkStep(const State& state, const Vector& solved, double dt) override;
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
  /// The limit of the header's comment, from the tangent at positions x with U = x - origin.
  double limitAt(const Vector& x, const Vector& origin, double time) const;
  /// a = M^-1 F at positions x, with U = x - origin, at `time`; zero at pins.
  void accelerate(const Vector& x, const Vector& origin, double time, Vector& a);
  /// |a1 - a0|_M / |x1 - x0|_M (0 when x1 = x0): q of the header's comment.
  double frequencySquared(const Vector& a1, const Vector& a0, const Vector& x1,
                          const Vector& x0) const;

  Teuchos::RCP<StepProblem> problem_;
  Teuchos::RCP<Vector> acceleration_;  ///< a^n
  Teuchos::RCP<Vector> next_;          ///< a^(n+1), from checkStep()
  Teuchos::RCP<Vector> reference_;     ///< the forces at X^n, new time and velocities, over M
  Teuchos::RCP<Vector> force_, origin_, scratch_;
  /// limitAt()'s K and K + C, made at its first call: a link held compressed calls it each step.
  mutable Teuchos::RCP<CrsMatrix> stiffness_, damping_;
  bool known_ = false;
};

}  // namespace hooke
