#pragma once
// The nonlinear problem of one time step, as a Thyra ModelEvaluator for NOX:
//
//   r(X) = M (X - Z) - h^2 F(X) = 0,     J(X) = dr/dX = M + h^2 K(X),  K = -dF/dX,
//
// which is equation (*) of Peskin's note when h = dt and F is the Hookean link force. The
// integrator supplies Z and h^2 before each solve; the effects supply F and K. The matrix lives
// on a graph built once; every evaluation refills its values in place.

#include "hooke/assembly/jacobian_graph.hpp"
#include "hooke/effects/effect.hpp"
#include "hooke/network/distribution.hpp"
#include "hooke/problem/effect_cost.hpp"

#include <Thyra_StateFuncModelEvaluatorBase.hpp>
#include <Tpetra_Vector_decl.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace hooke {

class BlockJacobian;

/// What the Newton matrix NOX's group solves with is: a Tpetra::CrsMatrix, which every solver
/// takes, or a BlockJacobian, the lower blocks alone, which only CG with block SGS by
/// Eisenstat's trick takes (assembly/block_jacobian.hpp), with about half the memory.
enum class JacobianStorage { PointRows, LowerBlocks };

/// Wall time and counts of the evaluations, accumulated since the last reset().
struct AssemblyStats {
  double residualSeconds = 0, jacobianSeconds = 0;
  int residuals = 0, jacobians = 0;
};

/// One step's data from the integrator: r = M (X - Z) - h^2 F(X), U = velocityScale (X - Y).
struct StepData {
  double h2 = 0;
  double velocityScale = 0;
  double time = 0;  ///< at the end of the step
};

class StepProblem : public Thyra::StateFuncModelEvaluatorBase<double> {
 public:
  /// Pinned nodes (from the effects that pin) are held at their initial positions in `values`,
  /// which also give the masses. The graph is built from `network` (buildJacobianGraph), which
  /// the effects were built on; the problem shares it, so it lives as long as the problem does.
  StepProblem(std::shared_ptr<const DistributedNetwork> network, const NetworkValues& values,
              JacobianGraph graph, std::vector<std::unique_ptr<Effect>> effects);

  /// The step's predictor Z, velocity origin Y and coefficients.
  void setStep(const Vector& predictor, const Vector& velocityOrigin, const StepData& data);

  /// Puts the pinned dofs of x at their fixed positions, exactly (and, in a planar run, every z
  /// at 0).
  void enforcePins(Vector& x) const;
  /// Sets the pinned dofs of v to zero (their velocities; in a planar run every z too).
  void zeroPinned(Vector& v) const;

  /// The linear solver NOX's Thyra group uses on J.
  void setLinearSolverFactory(
      const Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>>& factory);

  /// What create_W_op() creates (PointRows unless set). LowerBlocks only where every effect's
  /// tangent is symmetric and the solver is CG with block SGS by Eisenstat's trick.
  void setJacobianStorage(JacobianStorage storage) { storage_ = storage; }
  JacobianStorage jacobianStorage() const { return storage_; }

  /// r(x) into `residual` and/or J(x) into `jacobian` (either may be null).
  void evaluate(const Vector& x, Vector* residual, CrsMatrix* jacobian) const;
  /// The same, J into a BlockJacobian's blocks.
  void evaluate(const Vector& x, Vector* residual, BlockJacobian& jacobian) const;
  /// h^2 K(x) alone into `stiffness`, without the masses (pinned rows and a planar run's z rows
  /// hold M I, as in J): what an explicit method's stability depends on, with no round-off
  /// against the masses.
  void tangent(const Vector& x, CrsMatrix& stiffness) const;
  void tangent(const Vector& x, BlockJacobian& stiffness) const;
  /// Gershgorin's bound on the eigenvalues of M^-1 A over the free dofs (not pinned, not a
  /// planar run's z), the same on every rank: for A = tangent() at h^2 = 1, w_max^2 of the
  /// network's highest frequency, which sets the explicit stability limit 2 / w_max.
  double frequencyBound(const CrsMatrix& A) const;
  double frequencyBound(const BlockJacobian& A) const;

  /// Newton's stopping measure at x, with r = r(x) (docs/robustness.md): the largest, over
  /// free nodes k and all ranks, of |r_k| / (rtol s_k), s_k = M_k |x_k - Z_k| + h^2 sum |f|,
  /// the sum over every force term on k (each link separately): the size of the terms whose
  /// difference r_k is, so that heavy, stiff or far nodes set no scale for the others. The
  /// step has converged where this is at most 1. Independent of the partition.
  double convergenceRatio(const Vector& x, const Vector& r, double rtol) const;

  /// The net force F(x) of all effects on every owned node, at the current step's time and
  /// velocities (pinned nodes included: there it is the reaction the pin takes up).
  void force(const Vector& x, Vector& f) const;
  /// The worst of every effect's Effect::stiffening between `before` and `after`, on all ranks.
  Stiffening stiffening(const Vector& before, const Vector& after) const;
  /// The mass of every owned node.
  const ScalarView& masses() const { return masses_; }
  /// 1 for each pinned owned node, 0 for a free one, in the owned nodes' order.
  const std::vector<double>& pinnedFlags() const { return pinnedFlags_; }

  /// A new matrix on the shared graph (built on the first call).
  Teuchos::RCP<CrsMatrix> createMatrix() const;
  /// A new store of the lower blocks.
  Teuchos::RCP<BlockJacobian> createBlockJacobian() const;

  /// The sum over all ranks of the effects' potential energy at x and time.
  double potentialEnergy(const Vector& x, double time) const;

  /// The incremental potential of the step, E(x) = sum M |x - Z|^2 / 2 + h^2 (V + D)(x) over
  /// free nodes, V the effects' potential at the step's end time, D their damping potential.
  /// Its gradient is r, its Hessian J: backward Euler's step is its minimiser when every
  /// effect is conservative().
  double incrementalPotential(const Vector& x) const;
  /// Whether every effect is conservative, so that incrementalPotential() is the step's merit.
  bool conservative() const { return conservative_; }
  /// Whether every effect's tangent is continuous in x (Effect::smooth).
  bool smooth() const { return smooth_; }

  /// The rigid translations of the free nodes, one vector per axis (1 on free dofs of that
  /// axis, 0 elsewhere): the near-null space of K that Newton directions are corrected on.
  const std::array<Teuchos::RCP<Vector>, 3>& translations() const { return translations_; }

  /// Assemble the projected (SPD) tangent instead of the exact one; the residual is unchanged.
  void setProjectedTangent(bool projected) { projected_ = projected; }
  bool projectedTangent() const { return projected_; }

  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  const std::vector<EffectCost>& effectCosts() const { return effectCosts_; }
  /// Global number of pinned nodes.
  long long numPinned() const { return numPinnedGlobal_; }
  const AssemblyStats& stats() const { return stats_; }
  void resetStats() const { stats_ = AssemblyStats(); }
  Teuchos::RCP<const Map> dofMap() const { return network_->dofMap(); }

  // Thyra::ModelEvaluator
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override;
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override;
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override;
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;
  Teuchos::RCP<Thyra::LinearOpBase<double>> create_W_op() const override;
  Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> get_W_factory() const override;

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& inArgs,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& outArgs) const override;

  /// What the effects see at x for the current step (no residual or matrix attached yet).
  AssemblyTargets targetsAt(const Vector& x) const;
  /// Imports ghost positions of x, holds pinned nodes in place, returns the overlap positions.
  ConstDofView overlapPositions(const Vector& x) const;
  /// The one pin kernel: sets the dofs of the pinned nodes among the first `nodes` of `v`
  /// (owned, or owned and ghost) to where they are held, or to zero; and, when `plane`, every
  /// z among them to zero.
  void setPinned(const DofView& v, LocalOrdinal nodes, bool zero, bool plane) const;
  /// Pinned rows: zero residual, mass on the diagonal, no coupling in rows or columns.
  void constrainPinned(const DofView& residual, const ValuesView& values,
                       const BlockLayout& layout) const;
  /// The matrix an assembly fills, one or none of the two.
  struct MatrixTarget {
    CrsMatrix* points;
    BlockJacobian* blocks;
  };
  /// evaluate(), with the mass terms only when `inertia`.
  void assemble(const Vector& x, Vector* residual, MatrixTarget jacobian, bool inertia) const;
  /// A planar run's z dofs, held like pinned ones: zero residual, mass on the diagonal, no
  /// coupling to x or y.
  void constrainPlane(const DofView& residual, const ValuesView& values,
                      const BlockLayout& layout) const;
  /// Gershgorin's bound from the absolute row sums of A.
  double frequencyBound(const Vector& rowSums) const;

  std::shared_ptr<const DistributedNetwork> network_;
  JacobianGraph graph_;
  JacobianStorage storage_ = JacobianStorage::PointRows;
  ScalarView masses_;
  std::vector<std::unique_ptr<Effect>> effects_;
  Teuchos::RCP<Vector> predictor_, overlap_, originOverlap_;
  mutable Teuchos::RCP<Vector> previousOverlap_;  ///< for stiffening(); explicit methods only
  DofView scratchResidual_;
  ScalarView magnitude_;  ///< per owned node, for convergenceRatio
  StepData step_;
  // Pinned nodes: overlap index and fixed x y z; owned flags for rows and columns.
  OrdinalView pinnedOverlap_;
  DofView pinnedPositions_;
  Kokkos::View<bool*, DeviceType> isPinned_;  ///< per overlap node
  long long numPinnedGlobal_ = 0;
  std::vector<double> pinnedFlags_;
  bool conservative_ = true;
  bool smooth_ = true;
  bool planar_ = false;  ///< Network::dimension == 2
  std::array<Teuchos::RCP<Vector>, 3> translations_;
  bool projected_ = false;
  mutable std::vector<EffectCost> effectCosts_;
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> space_;
  Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> linearSolverFactory_;
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
  mutable AssemblyStats stats_;
};

}  // namespace hooke
