#pragma once
// Pinned Nodes: nodes held exactly at their initial positions. Not a force and not a penalty:
// the step problem removes their dofs from the unknowns (identity rows and zero columns, so the
// matrix stays symmetric positive definite) and evaluates every other effect with the pinned
// positions, so they never move, to the bit.

#include "hooke/effects/registry.hpp"

namespace hooke {

class PinnedNodes final : public Effect {
 public:
  explicit PinnedNodes(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Pinned Nodes"; }
  void assemble(const AssemblyTargets&) const override {}
  double energy(const ConstDofView&, double) const override { return 0; }
  std::vector<std::int64_t> pinnedNodes() const override { return nodes_; }

 private:
  std::vector<std::int64_t> nodes_;
};

}  // namespace hooke
