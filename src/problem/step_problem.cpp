#include "hooke/problem/step_problem.hpp"

#include "hooke/assembly/block_jacobian.hpp"

#include <Kokkos_Timer.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cmath>

namespace hooke {

namespace {
using Extract =
    Thyra::TpetraOperatorVectorExtraction<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;
using MEB = Thyra::ModelEvaluatorBase;

DofView column(const Teuchos::RCP<Vector>& v, Tpetra::Access::OverwriteAllStruct access) {
  return Kokkos::subview(v->getLocalViewDevice(access), Kokkos::ALL(), 0);
}
ConstDofView column(const Vector& v) {
  return Kokkos::subview(v.getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
}
DofView changedColumn(Vector& v) {
  return Kokkos::subview(v.getLocalViewDevice(Tpetra::Access::ReadWrite), Kokkos::ALL(), 0);
}
}  // namespace

StepProblem::StepProblem(std::shared_ptr<const DistributedNetwork> shared,
                         const NetworkValues& values, JacobianGraph graph,
                         std::vector<std::unique_ptr<Effect>> effects)
    : network_(std::move(shared)),
      graph_(std::move(graph)),
      masses_(toDevice<ScalarView>(values.masses, "hooke::masses")),
      effects_(std::move(effects)),
      predictor_(Teuchos::rcp(new Vector(network_->dofMap()))),
      overlap_(Teuchos::rcp(new Vector(network_->overlapDofMap()))),
      originOverlap_(Teuchos::rcp(new Vector(network_->overlapDofMap()))),
      scratchResidual_("hooke::scratchResidual", kDim * network_->numOwnedNodes()),
      magnitude_("hooke::magnitude", network_->numOwnedNodes()),
      space_(Thyra::createVectorSpace<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(
          network_->dofMap())) {
  planar_ = network_->info().dimension == 2;
  MEB::InArgsSetup<double> inArgs;
  inArgs.setModelEvalDescription(description());
  inArgs.setSupports(MEB::IN_ARG_x);
  nominal_ = inArgs;
  nominal_.set_x(Thyra::createVector(predictor_, space_));
  for (const auto& effect : effects_) {
    effectCosts_.push_back({effect->name(), 0, 0.0});
    conservative_ = conservative_ && effect->conservative();
    smooth_ = smooth_ && effect->smooth();
  }
  int properties[2] = {conservative_ ? 1 : 0, smooth_ ? 1 : 0}, agreed[2] = {0, 0};
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MIN, 2, properties, agreed);
  conservative_ = agreed[0] == 1;
  smooth_ = agreed[1] == 1;

  // Each rank marks the pins of the nodes it owns; the ghosts' come from their owners, who alone
  // may know them (a Box is looked at by each owner).
  const LocalOrdinal numOwned = network_->numOwnedNodes();
  pinnedFlags_.assign(numOwned, 0.0);
  for (const auto& effect : effects_)
    for (auto node : effect->pinnedNodes())
      if (const LocalOrdinal k = network_->ownedIndex(node); k >= 0) pinnedFlags_[k] = 1.0;
  long long pinnedHere = 0;
  Vector ownedPins(network_->dofMap()), overlapPins(network_->overlapDofMap());
  {
    const auto view = ownedPins.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LocalOrdinal k = 0; k < numOwned; ++k) {
      for (int a = 0; a < kDim; ++a) view(kDim * k + a, 0) = pinnedFlags_[k];
      pinnedHere += pinnedFlags_[k] > 0;
    }
  }
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_SUM, pinnedHere,
                     Teuchos::outArg(numPinnedGlobal_));
  overlapPins.doImport(ownedPins, *network_->overlapImport(), Tpetra::INSERT);
  const auto& overlap = network_->overlapNodes();
  const auto& initial = values.positions;
  std::vector<LocalOrdinal> mine;
  std::vector<double> where;
  {
    const auto view = overlapPins.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t n = 0; n < overlap.size(); ++n)
      if (view(kDim * n, 0) > 0) {
        mine.push_back(static_cast<LocalOrdinal>(n));
        where.insert(where.end(), initial.begin() + kDim * n, initial.begin() + kDim * n + kDim);
      }
  }
  pinnedOverlap_ = toDevice<OrdinalView>(mine, "hooke::pinnedOverlap");
  pinnedPositions_ = toDevice<DofView>(where, "hooke::pinnedPositions");
  isPinned_ = Kokkos::View<bool*, DeviceType>("hooke::isPinned", overlap.size());
  auto flag = Kokkos::create_mirror_view(isPinned_);
  for (const auto n : mine) flag(n) = true;
  Kokkos::deep_copy(isPinned_, flag);

  for (int a = 0; a < kDim; ++a) {
    translations_[a] = Teuchos::rcp(new Vector(network_->dofMap()));
    auto t = translations_[a]->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LocalOrdinal k = 0; k < network_->numOwnedNodes(); ++k)
      for (int b = 0; b < kDim; ++b)
        t(kDim * k + b, 0) = (b == a && !flag(k) && !(planar_ && a == 2)) ? 1.0 : 0.0;
  }
}

void StepProblem::setStep(const Vector& predictor, const Vector& velocityOrigin,
                          const StepData& data) {
  Tpetra::deep_copy(*predictor_, predictor);
  originOverlap_->doImport(velocityOrigin, *network_->overlapImport(), Tpetra::INSERT);
  step_ = data;
}

void StepProblem::setPinned(const DofView& v, LocalOrdinal nodes, bool zero, bool plane) const {
  const auto index = pinnedOverlap_;
  const auto where = pinnedPositions_;
  Kokkos::parallel_for(
      "hooke::StepProblem::setPinned", Kokkos::RangePolicy<ExecutionSpace>(0, index.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal p) {
        if (index(p) >= nodes) return;
        for (int a = 0; a < kDim; ++a) v(kDim * index(p) + a) = zero ? 0.0 : where(kDim * p + a);
      });
  if (plane)
    Kokkos::parallel_for(
        "hooke::StepProblem::setPlane", Kokkos::RangePolicy<ExecutionSpace>(0, nodes),
        KOKKOS_LAMBDA(const LocalOrdinal k) { v(kDim * k + 2) = 0.0; });
}

void StepProblem::enforcePins(Vector& x) const {
  setPinned(changedColumn(x), network_->numOwnedNodes(), false, planar_);
}

void StepProblem::zeroPinned(Vector& x) const {
  setPinned(changedColumn(x), network_->numOwnedNodes(), true, planar_);
}

void StepProblem::setLinearSolverFactory(
    const Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>>& factory) {
  linearSolverFactory_ = factory;
}

ConstDofView StepProblem::overlapPositions(const Vector& x) const {
  overlap_->doImport(x, *network_->overlapImport(), Tpetra::INSERT);
  // Forces see pinned nodes where they are held, whatever the iterate says: r then does not
  // depend on pinned dofs, which is what zeroing their columns of J asserts.
  setPinned(changedColumn(*overlap_), static_cast<LocalOrdinal>(network_->overlapNodes().size()),
            false, false);
  return column(*overlap_);
}

void StepProblem::constrainPinned(const DofView& r, const ValuesView& values,
                                  const BlockLayout& layout) const {
  const auto pinned = isPinned_;
  const auto M = masses_;
  const LocalOrdinal numOwned = network_->numOwnedNodes();
  const bool tangent = values.extent(0) > 0;
  Kokkos::parallel_for(
      "hooke::StepProblem::pinnedRows", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned),
      KOKKOS_LAMBDA(const LocalOrdinal k) {
        if (!pinned(k)) return;
        for (int a = 0; a < kDim; ++a) r(kDim * k + a) = 0.0;
        if (!tangent) return;
        const double zero[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        for (LocalOrdinal c = 0; c < layout.count(k); ++c) layout.setBlock(values, k, c, 1.0, zero);
        layout.addDiagonal<Writers::Single>(values, k, M(k));
      });
  if (!tangent) return;
  // Columns: a free node's block coupling it to a pinned node, by a link or a stencil.
  Kokkos::parallel_for(
      "hooke::StepProblem::pinnedColumns", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned),
      KOKKOS_LAMBDA(const LocalOrdinal k) {
        if (pinned(k)) return;
        const double zero[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        const size_t first = layout.firstBlock(k);
        for (LocalOrdinal c = 0; c < layout.count(k); ++c)
          if (pinned(layout.columnNode(first + c))) layout.setBlock(values, k, c, 1.0, zero);
      });
}

void StepProblem::constrainPlane(const DofView& r, const ValuesView& values,
                                 const BlockLayout& layout) const {
  const auto pinned = isPinned_;
  const auto M = masses_;
  const bool tangent = values.extent(0) > 0;
  Kokkos::parallel_for(
      "hooke::StepProblem::plane",
      Kokkos::RangePolicy<ExecutionSpace>(0, network_->numOwnedNodes()),
      KOKKOS_LAMBDA(const LocalOrdinal k) {
        if (pinned(k)) return;
        r(kDim * k + 2) = 0.0;
        if (!tangent) return;
        // Row z: only M on the diagonal. Rows x, y: no z column in any block.
        for (LocalOrdinal c = 0; c < layout.count(k); ++c) {
          if (!layout.stored(k, c)) continue;
          for (int b = 0; b < kDim; ++b) layout.at(values, k, c, 2, b) = 0.0;
          for (int a = 0; a < 2; ++a) layout.at(values, k, c, a, 2) = 0.0;
        }
        layout.at(values, k, layout.diagonal(k), 2, 2) = M(k);
      });
}

AssemblyTargets StepProblem::targetsAt(const Vector& x) const {
  AssemblyTargets targets;
  targets.positions = overlapPositions(x);
  targets.velocityOrigin = column(*originOverlap_);
  targets.velocityScale = step_.velocityScale;
  targets.time = step_.time;
  targets.layout = graph_.layout;
  targets.h2 = step_.h2;
  targets.projectedTangent = projected_;
  return targets;
}

void StepProblem::evaluate(const Vector& x, Vector* residual, CrsMatrix* jacobian) const {
  assemble(x, residual, {jacobian, nullptr}, true);
}

void StepProblem::evaluate(const Vector& x, Vector* residual, BlockJacobian& jacobian) const {
  assemble(x, residual, {nullptr, &jacobian}, true);
}

void StepProblem::tangent(const Vector& x, CrsMatrix& stiffness) const {
  assemble(x, nullptr, {&stiffness, nullptr}, false);
}

void StepProblem::tangent(const Vector& x, BlockJacobian& stiffness) const {
  assemble(x, nullptr, {nullptr, &stiffness}, false);
}

double StepProblem::frequencyBound(const CrsMatrix& A) const {
  Vector sums(dofMap());
  {
    const auto w = sums.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const auto local = A.getLocalMatrixHost();
    for (LocalOrdinal i = 0; i < static_cast<LocalOrdinal>(local.numRows()); ++i) {
      double sum = 0;
      for (auto e = local.graph.row_map(i); e < local.graph.row_map(i + 1); ++e)
        sum += std::abs(local.values(e));
      w(i, 0) = sum;
    }
  }
  return frequencyBound(sums);
}

double StepProblem::frequencyBound(const BlockJacobian& A) const {
  Vector sums(dofMap());
  A.absoluteRowSums(sums);
  return frequencyBound(sums);
}

double StepProblem::frequencyBound(const Vector& rowSums) const {
  Vector free(dofMap());
  free.putScalar(1.0);
  zeroPinned(free);
  const auto M = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), masses_);
  const auto keep = free.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto sums = rowSums.getLocalViewHost(Tpetra::Access::ReadOnly);
  double largest = 0;
  for (size_t i = 0; i < sums.extent(0); ++i)
    if (keep(i, 0) != 0) largest = std::max(largest, sums(i, 0) / M(i / kDim));
  double global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MAX, largest, Teuchos::outArg(global));
  return global;
}

void StepProblem::assemble(const Vector& x, Vector* residual, MatrixTarget jacobian,
                           bool inertia) const {
  Kokkos::Timer timer;
  AssemblyTargets targets = targetsAt(x);
  const auto M = masses_;

  // The framework's own terms: M (X - Z) in r and M I on J's diagonal. Effects add the rest.
  if (residual) {
    targets.residual = column(Teuchos::rcpFromRef(*residual), Tpetra::Access::OverwriteAll);
    const auto r = targets.residual;
    const auto X = targets.positions;
    const auto Z = column(*predictor_);
    Kokkos::parallel_for(
        "hooke::StepProblem::inertia", Kokkos::RangePolicy<ExecutionSpace>(0, r.extent(0)),
        KOKKOS_LAMBDA(const LocalOrdinal i) { r(i) = M(i / kDim) * (X(i) - Z(i)); });
  } else {
    // Effects compute both at once; a Jacobian-only evaluation discards the residual part.
    targets.residual = scratchResidual_;
  }
  const auto addMassDiagonal = [&] {
    const auto values = targets.values;
    const auto layout = targets.layout;
    Kokkos::parallel_for(
        "hooke::StepProblem::massDiagonal",
        Kokkos::RangePolicy<ExecutionSpace>(0, network_->numOwnedNodes()),
        KOKKOS_LAMBDA(const LocalOrdinal k) {
          layout.addDiagonal<Writers::Single>(values, k, M(k));
        });
  };
  // When the first effect writes every entry of J's owned rows, J is not zeroed first and the
  // masses are added after it (the same sums, in the same order).
  const bool wanted = jacobian.points || jacobian.blocks;
  const bool firstWrites =
      wanted && graph_.linkBlocksOnly && !effects_.empty() && effects_.front()->writesLinkBlocks();
  if (jacobian.points) {
    jacobian.points->resumeFill();
    targets.values = jacobian.points->getLocalMatrixDevice().values;
  } else if (jacobian.blocks) {
    targets.values = jacobian.blocks->values();
    targets.layout = graph_.lowerLayout;
  }
  if (wanted && !firstWrites) {
    Kokkos::deep_copy(targets.values, 0.0);
    if (inertia) addMassDiagonal();
  }
  // One fence, at the end. The host execution spaces Hooke is built for (Serial, OpenMP) return
  // from a kernel when it is done, so each effect's timer reads its kernels' time without a fence
  // of its own; on a device, where launches return at once, the profiling regions are what Kokkos
  // Tools time per effect.
  for (size_t e = 0; e < effects_.size(); ++e) {
    Kokkos::Timer effectTimer;
    Kokkos::Profiling::pushRegion("hooke::" + effectCosts_[e].name);
    targets.overwrite = firstWrites && e == 0;
    effects_[e]->assemble(targets);
    Kokkos::Profiling::popRegion();
    effectCosts_[e].seconds += effectTimer.seconds();
    ++effectCosts_[e].evaluations;
    if (targets.overwrite && inertia) addMassDiagonal();
  }
  if (numPinnedGlobal_ > 0) constrainPinned(targets.residual, targets.values, targets.layout);
  if (planar_) constrainPlane(targets.residual, targets.values, targets.layout);
  if (jacobian.points) jacobian.points->fillComplete();
  Kokkos::fence();

  const double seconds = timer.seconds();
  if (wanted) {
    stats_.jacobianSeconds += seconds;
    ++stats_.jacobians;
  } else {
    stats_.residualSeconds += seconds;
  }
  if (residual) ++stats_.residuals;
}

double StepProblem::convergenceRatio(const Vector& x, const Vector& r, double rtol) const {
  AssemblyTargets targets = targetsAt(x);
  targets.residual = scratchResidual_;  // the effects' residuals are not needed, only sizes
  targets.magnitude = magnitude_;
  const auto size = magnitude_;
  const auto X = targets.positions;
  const auto Z = column(*predictor_);
  const auto M = masses_;
  Kokkos::parallel_for(
      "hooke::StepProblem::inertiaSize", Kokkos::RangePolicy<ExecutionSpace>(0, size.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal k) {
        double squared = 0;
        for (int a = 0; a < kDim; ++a) {
          const double d = X(kDim * k + a) - Z(kDim * k + a);
          squared += d * d;
        }
        size(k) = M(k) * Kokkos::Experimental::sqrt(squared);
      });
  for (const auto& effect : effects_) effect->assemble(targets);

  const auto residual = column(r);
  const auto pinned = isPinned_;
  double local = 0;
  Kokkos::parallel_reduce(
      "hooke::StepProblem::convergenceRatio",
      Kokkos::RangePolicy<ExecutionSpace>(0, size.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal k, double& largest) {
        if (pinned(k)) return;
        double squared = 0;
        for (int a = 0; a < kDim; ++a) squared += residual(kDim * k + a) * residual(kDim * k + a);
        const double norm = Kokkos::Experimental::sqrt(squared);
        if (norm == 0) return;
        // A zero bound with a non-zero residual, or NaN, is as far from converged as can be.
        constexpr double inf = Kokkos::Experimental::infinity<double>::value;
        const double bound = rtol * size(k);
        double ratio = bound > 0 ? norm / bound : inf;
        if (!(ratio <= inf)) ratio = inf;
        if (ratio > largest) largest = ratio;
      },
      Kokkos::Max<double>(local));
  double global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global;
}

void StepProblem::force(const Vector& x, Vector& f) const {
  AssemblyTargets targets = targetsAt(x);
  targets.h2 = -1.0;  // effects add -h^2 F: with h^2 = -1 that is F itself
  targets.residual = column(Teuchos::rcpFromRef(f), Tpetra::Access::OverwriteAll);
  Kokkos::deep_copy(targets.residual, 0.0);
  for (const auto& effect : effects_) effect->assemble(targets);
  Kokkos::fence();
}

Stiffening StepProblem::stiffening(const Vector& before, const Vector& after) const {
  if (previousOverlap_.is_null())
    previousOverlap_ = Teuchos::rcp(new Vector(network_->overlapDofMap()));
  previousOverlap_->doImport(before, *network_->overlapImport(), Tpetra::INSERT);
  const auto was = column(*previousOverlap_);
  const auto now = overlapPositions(after);
  int local = 0;
  for (const auto& effect : effects_)
    local = std::max(local, static_cast<int>(effect->stiffening(was, now)));
  int global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return static_cast<Stiffening>(global);
}

Teuchos::RCP<CrsMatrix> StepProblem::createMatrix() const {
  return Teuchos::rcp(new CrsMatrix(graph_.pointGraph()));
}

Teuchos::RCP<BlockJacobian> StepProblem::createBlockJacobian() const {
  return Teuchos::rcp(new BlockJacobian(graph_));
}

double StepProblem::potentialEnergy(const Vector& x, double time) const {
  const auto positions = overlapPositions(x);
  double local = 0;
  for (const auto& effect : effects_) local += effect->energy(positions, time);
  double global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global;
}

double StepProblem::incrementalPotential(const Vector& x) const {
  const auto positions = overlapPositions(x);
  const auto Z = column(*predictor_);
  const auto M = masses_;
  const auto pinned = isPinned_;
  double local = 0;
  Kokkos::parallel_reduce(
      "hooke::StepProblem::inertiaEnergy", Kokkos::RangePolicy<ExecutionSpace>(0, Z.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) {
        if (pinned(i / kDim)) return;
        const double d = positions(i) - Z(i);
        sum += 0.5 * M(i / kDim) * d * d;
      },
      local);
  double potential = 0;
  const auto origin = column(*originOverlap_);
  for (const auto& effect : effects_)
    potential += effect->energy(positions, step_.time) +
                 effect->dampingPotential(positions, origin, step_.velocityScale);
  local += step_.h2 * potential;
  double global = 0;
  Teuchos::reduceAll(*network_->comm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global;
}

Teuchos::RCP<const Thyra::VectorSpaceBase<double>> StepProblem::get_x_space() const {
  return space_;
}
Teuchos::RCP<const Thyra::VectorSpaceBase<double>> StepProblem::get_f_space() const {
  return space_;
}
MEB::InArgs<double> StepProblem::getNominalValues() const { return nominal_; }
MEB::InArgs<double> StepProblem::createInArgs() const {
  MEB::InArgsSetup<double> inArgs;
  inArgs.setModelEvalDescription(description());
  inArgs.setSupports(MEB::IN_ARG_x);
  return inArgs;
}

Teuchos::RCP<Thyra::LinearOpBase<double>> StepProblem::create_W_op() const {
  Teuchos::RCP<Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>> op;
  if (storage_ == JacobianStorage::LowerBlocks)
    op = createBlockJacobian();
  else
    op = createMatrix();
  return Thyra::tpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(space_, space_, op);
}

Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> StepProblem::get_W_factory() const {
  return linearSolverFactory_;
}

MEB::OutArgs<double> StepProblem::createOutArgsImpl() const {
  MEB::OutArgsSetup<double> outArgs;
  outArgs.setModelEvalDescription(description());
  outArgs.setSupports(MEB::OUT_ARG_f);
  outArgs.setSupports(MEB::OUT_ARG_W_op);
  return outArgs;
}

void StepProblem::evalModelImpl(const MEB::InArgs<double>& inArgs,
                                const MEB::OutArgs<double>& outArgs) const {
  const auto x = Extract::getConstTpetraVector(inArgs.get_x());
  const auto f = outArgs.get_f();
  const auto W = outArgs.get_W_op();
  const Teuchos::RCP<Vector> residual =
      Teuchos::nonnull(f) ? Extract::getTpetraVector(f) : Teuchos::null;
  const auto op = Teuchos::nonnull(W) ? Extract::getTpetraOperator(W) : Teuchos::null;
  const auto blocks = Teuchos::rcp_dynamic_cast<BlockJacobian>(op);
  if (!blocks.is_null())
    evaluate(*x, residual.get(), *blocks);
  else
    evaluate(*x, residual.get(), Teuchos::rcp_dynamic_cast<CrsMatrix>(op, true).get());
}

}  // namespace hooke
