#pragma once
// Springs: the seed's effect, one Hookean link per network link.

#include "hooke/effects/effect.hpp"
#include "hooke/network/distribution.hpp"

namespace hooke {

class Springs final : public Effect {
 public:
  Springs(const Network& global, const DistributedNetwork& local);

  std::string name() const override { return "Springs"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions) const override;

 private:
  LinkNodesView ends_;
  ScalarView stiffness_, restLength_;
  LocalOrdinal numOwned_;
};

}  // namespace hooke
