#pragma once
// Beams: IBAMR's three-point bending (IBStandardForceGen), for each beam of a .beam file the
// energy c/2 |X_prev - 2 X_curr + X_next - curvature|^2. It is linear in X, so its tangent,
// c w_a w_b I for the weights w = (1, -2, 1), is exact, constant and positive semi-definite.
// A beam couples its two ends, which need not be linked: its nodes are a stencil, and the
// distribution and the graph make room for it (network/stencil.hpp).

#include "hooke/assembly/jacobian_graph.hpp"
#include "hooke/effects/registry.hpp"

namespace hooke {

class Beams final : public Effect {
 public:
  explicit Beams(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Beams"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView& positions, double time) const override;

 private:
  StencilLayout layout_;
  ScalarView rigidity_;                              ///< per local beam
  Kokkos::View<double* [3], DeviceType> curvature_;  ///< per local beam
  LocalOrdinal numOwned_;
};

}  // namespace hooke
