#pragma once
// The interface every physical effect implements.
//
// Each step solves r(X) = M (X - Z) - h^2 F(X) = 0 with the Newton matrix J = M + h^2 K,
// K = -dF/dX (see docs/architecture.md). An effect only *adds* its share: -h^2 F_e to r and
// +h^2 K_e to J. Zeroing, the mass terms and fill are the step problem's job, so an effect
// knows nothing of time integration or of the other effects.

#include "hooke/assembly/block_layout.hpp"
#include "hooke/core/types.hpp"

#include <string>

namespace hooke {

/// What an effect may read and where it adds, for one evaluation on one rank.
struct AssemblyTargets {
  ConstDofView positions;  ///< x y z of every overlap node (owned first, then ghosts)
  DofView residual;        ///< owned dofs
  ValuesView values;       ///< local CRS values of J; empty when only the residual is wanted
  BlockLayout layout;      ///< where each 3x3 block of J lives in `values`
  double h2 = 0;           ///< h^2: the force scale of the integrator (dt^2 for backward Euler)

  bool wantsTangent() const { return values.extent(0) > 0; }
};

class Effect {
 public:
  virtual ~Effect() = default;

  /// The name it is registered (and reported) under.
  virtual std::string name() const = 0;

  /// Adds -h^2 F to targets.residual and, when wanted, +h^2 K to targets.values.
  virtual void assemble(const AssemblyTargets& targets) const = 0;

  /// This rank's share of the effect's potential energy at `positions` (overlap nodes); the
  /// shares of all ranks sum to the total, each term counted on exactly one rank.
  virtual double energy(const ConstDofView& positions) const = 0;
};

}  // namespace hooke
