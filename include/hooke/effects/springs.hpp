#pragma once
// Springs: the effect of Peskin's note, one Hookean link per network link.

#include "hooke/effects/registry.hpp"

namespace hooke {

class Springs final : public Effect {
 public:
  Springs(const DistributedNetwork& local, const NetworkValues& values);
  static EffectRegistration registration();

  std::string name() const override { return "Springs"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;
  /// Every link of the network is a spring, so it writes every link and diagonal block.
  bool writesLinkBlocks() const override { return true; }
  /// Possible where a link is compressed below half its rest length: its rotational stiffness
  /// |T|/R = S (R0/R - 1) then exceeds S, the largest eigenvalue of its block at any other
  /// length. Unresolved where a link turned by a right angle or more: its ends passed each
  /// other (or met), its force flipped within the step, and no step size near the start's
  /// limit follows that.
  Stiffening stiffening(const ConstDofView& before, const ConstDofView& after) const override;

 private:
  DistributedNetwork::Incidence incidence_;
  ScalarView stiffness_, restLength_;  ///< per incidence entry
  LocalOrdinal numOwned_;
};

}  // namespace hooke
