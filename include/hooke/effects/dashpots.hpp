#pragma once
// Dashpots: linear dampers along the links. For a link k -> j with e = d/|d|, d = X_j - X_k and
// the velocities at the new time U = c (X - Y) (backward Euler: c = 1/dt, Y = X^n), the force on
// k is f = D ((U_j - U_k) . e) e and on j it is -f. With w = U_j - U_k, s = w . e, R = |d|:
//   df/dX_j = G = D [ c P + s (I - P) / R + e ((I - P) w)^T / R ],   df/dX_k = -G,
// so K gets +G on the (k,k) and (j,j) blocks and -G on (k,j) and (j,k). The last term makes G
// unsymmetric. `Tangent`:
//   Symmetrized (default)  (G + G^T)/2: the matrix stays symmetric and CG applies; the residual
//                          is exact, so Newton still converges to the exact root, linearly at a
//                          rate of order h^2 D |w| / (M R) (see docs/effects.md);
//   Exact                  G itself: quadratic convergence, needs an unsymmetric Krylov solver
//                          (xml-params/linear-solver/gmres-sgs.xml); Hooke refuses it with CG.
// With the projected tangent (Nonlinear Solver/Tangent), a negative s (I - P)/R is dropped.
// Dissipative: no energy.

#include "hooke/effects/registry.hpp"

namespace hooke {

class Dashpots final : public Effect {
 public:
  explicit Dashpots(const EffectContext& context);
  static EffectRegistration registration();

  std::string name() const override { return "Dashpots"; }
  void assemble(const AssemblyTargets& targets) const override;
  double energy(const ConstDofView&, double) const override { return 0; }
  bool symmetricTangent() const override { return !exact_; }
  bool conservative() const override { return false; }

 private:
  DistributedNetwork::Incidence incidence_;
  ScalarView damping_;  ///< per incidence entry
  LocalOrdinal numOwned_;
  bool exact_ = false;
};

}  // namespace hooke
