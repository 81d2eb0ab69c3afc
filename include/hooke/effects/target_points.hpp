#pragma once
// Target Points (IBAMR's .target): each listed node is tied to a target position by a
// zero-rest-length spring of stiffness kappa, with optional damping eta:
//   F = kappa (X_t - X) - eta U,   U = c (X - Y),   K = (kappa + eta c) I,
//   energy kappa |X - X_t|^2 / 2, damping potential c eta |X - Y|^2 / 2 (so a damped target
//   still leaves the step an incremental potential).
// The target is the node's initial position unless a `Target Positions File` gives them.

#include "hooke/effects/registry.hpp"

namespace hooke {

class TargetPoints final : public Effect {
 public:
  explicit TargetPoints(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Target Points"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;
  double dampingPotential(const ConstDofView& positions, const ConstDofView& velocityOrigin,
                          double velocityScale) const override;

 private:
  OrdinalView nodes_;  ///< owned node of each target on this rank
  DofView targets_;
  ScalarView stiffness_, damping_;
};

}  // namespace hooke
