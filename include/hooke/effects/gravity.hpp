#pragma once
// Gravity: a uniform acceleration g acting on every node, F_k = M_k g.
// No tangent; energy -sum M_k g . X_k.

#include "hooke/effects/registry.hpp"

namespace hooke {

class Gravity final : public Effect {
 public:
  explicit Gravity(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Gravity"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;

 private:
  ScalarView masses_;
  double g_[3];
};

}  // namespace hooke
