#pragma once
// Point Loads: constant external forces f_i on listed nodes, optionally ramped linearly from
// zero over `Ramp Time` (evaluated at the end of the step). No tangent; energy -s(t) sum f . X.

#include "hooke/effects/registry.hpp"

namespace hooke {

class PointLoads final : public Effect {
 public:
  explicit PointLoads(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Point Loads"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;

 private:
  double ramp(double time) const;

  OrdinalView nodes_;  ///< owned node of each load on this rank
  DofView forces_;     ///< 3 per load
  double rampTime_ = 0;
};

}  // namespace hooke
