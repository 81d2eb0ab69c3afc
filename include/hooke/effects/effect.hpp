#pragma once
// The interface every physical effect implements.
//
// Each step solves r(X) = M (X - Z) - h^2 F(X) = 0 with the Newton matrix J = M + h^2 K,
// K = -dF/dX (see docs/architecture.md). An effect only *adds* its share: -h^2 F_e to r and
// +h^2 K_e to J. Zeroing, the mass terms, pinned rows and fill are the step problem's job, so
// an effect knows nothing of time integration or of the other effects. (One exception, for
// speed: the first effect may be asked to write J's rows instead of adding, which saves the
// zeroing; see writesLinkBlocks.)

#include "hooke/assembly/block_layout.hpp"
#include "hooke/core/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hooke {

/// What an effect may read and where it adds, for one evaluation on one rank.
struct AssemblyTargets {
  ConstDofView positions;  ///< x y z of every overlap node (owned first, then ghosts)
  /// Velocities at the new time are U = velocityScale * (X - velocityOrigin): backward Euler
  /// has 1/dt and X^n. Effects that depend on velocity (dashpots) read them this way.
  ConstDofView velocityOrigin;
  double velocityScale = 0;
  double time = 0;     ///< the time at the end of the step
  DofView residual;    ///< owned dofs
  ValuesView values;   ///< local CRS values of J; empty when only the residual is wanted
  BlockLayout layout;  ///< where each 3x3 block of J lives in `values`
  double h2 = 0;       ///< h^2: the force scale of the integrator (dt^2 for backward Euler)
  /// Add the projected tangent: negative geometric (rotational) stiffness clamped at zero, so
  /// J stays symmetric positive definite. The residual is never changed.
  bool projectedTangent = false;
  /// Write J's owned rows instead of adding to them (asked only of an effect whose
  /// writesLinkBlocks() is true, only as the first, and only when those blocks are the whole
  /// graph): the step problem then need not zero J.
  bool overwrite = false;
  /// Per owned node; when not empty, an effect also adds here the size h^2 |f| of every force
  /// term it adds to the node's residual (each link separately, not their sum): the scale the
  /// convergence test judges r_k against (docs/robustness.md), blind to cancellation.
  ScalarView magnitude;

  bool wantsTangent() const { return values.extent(0) > 0; }
};

/// How far an effect's stiffness may have moved within one explicit step from what the
/// method bounded at the start (Effect::stiffening); ordered, so that the worst is the largest.
enum class Stiffening {
  None,        ///< within the start's bound
  Possible,    ///< maybe beyond it: the bound is taken again at the new positions
  Unresolved,  ///< the step jumped over what its force does (a link's ends passed each other)
};

class Effect {
 public:
  virtual ~Effect() = default;

  /// The name it is registered (and reported) under.
  virtual std::string name() const = 0;

  /// Adds -h^2 F to targets.residual and, when wanted, +h^2 K to targets.values.
  virtual void assemble(const AssemblyTargets& targets) const = 0;

  /// This rank's share of the effect's potential energy at `positions` (overlap nodes) and
  /// `time`; the shares of all ranks sum to the total, each term counted on exactly one rank.
  /// Dissipative effects have none and return 0.
  virtual double energy(const ConstDofView& positions, double time) const = 0;

  /// Global indices of the nodes this effect holds fixed (Pinned Nodes), at least every one this
  /// rank owns (others' may be there or not); the step problem removes them from the unknowns
  /// and learns the ghosts' pins from their owners.
  virtual std::vector<std::int64_t> pinnedNodes() const { return {}; }

  /// False when the tangent it adds is not symmetric (exact dashpots): CG cannot solve with it.
  virtual bool symmetricTangent() const { return true; }

  /// True when, asked to overwrite (AssemblyTargets::overwrite), it writes every diagonal and
  /// link block of the owned rows of J: Springs. When no stencil adds other blocks
  /// (JacobianGraph::linkBlocksOnly) that is all of J's rows, which spares a pass that zeroes J
  /// and a read of every entry, a third of the assembly's memory traffic.
  virtual bool writesLinkBlocks() const { return false; }

  /// This rank's share of the potential of its damping within one step, D(X) with -dD/dX the
  /// damping force at U = velocityScale (X - velocityOrigin): a damper linear in its own node's
  /// U, f = -eta U, has D = velocityScale eta |X - velocityOrigin|^2 / 2. Not an energy of the
  /// state (the summary's energies leave it out), but part of the step's incremental potential.
  virtual double dampingPotential(const ConstDofView& /*positions*/,
                                  const ConstDofView& /*velocityOrigin*/,
                                  double /*velocityScale*/) const {
    return 0;
  }

  /// False when its force is not minus the gradient of energy() + dampingPotential() (dashpots
  /// along links, whose direction turns with X): the step is then not the minimum of an
  /// incremental potential, and the line search judges by the residual.
  virtual bool conservative() const { return true; }

  /// False when its tangent jumps with X (a contact penalty that switches on at a plane):
  /// Newton's model is then wrong beyond the jump, and unchecked full steps (the watchdog line
  /// search) are not taken.
  virtual bool smooth() const { return true; }

  /// The stiffness a penalty adds to a node's diagonal block while the node touches something
  /// (Ground: its Stiffness), as the largest eigenvalue of that block. An explicit method's
  /// stability limit counts it from the start: a contact can begin in any step, and one that
  /// begins and ends within a step can gain energy unseen.
  virtual double contactStiffness() const { return 0; }

  /// Between the overlap positions before and after one explicit step, whether this rank's
  /// share of its tangent may have outgrown the stability bound taken at the start. An effect
  /// whose tangent is constant (or bounded by contactStiffness) has nothing to report.
  virtual Stiffening stiffening(const ConstDofView& /*before*/,
                                const ConstDofView& /*after*/) const {
    return Stiffening::None;
  }
};

}  // namespace hooke
