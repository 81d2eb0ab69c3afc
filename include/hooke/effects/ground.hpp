#pragma once
// Ground: the half-space n . x >= c, as a one-sided penalty. A node that penetrates by
// p = c - n . X > 0 feels F = k p n, with tangent K = k n n^T and energy k p^2 / 2; a node
// above the ground feels nothing. The tangent switches with the contact set, so Newton
// converges quadratically once the set stops changing.

#include "hooke/effects/registry.hpp"

namespace hooke {

class Ground final : public Effect {
 public:
  explicit Ground(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Ground"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;
  bool smooth() const override { return false; }
  double contactStiffness() const override { return stiffness_; }

 private:
  LocalOrdinal numOwned_;
  double n_[3];
  double offset_, stiffness_;
};

}  // namespace hooke
