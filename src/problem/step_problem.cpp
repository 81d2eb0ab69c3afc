#include "hooke/problem/step_problem.hpp"

#include <Kokkos_Timer.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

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
}  // namespace

StepProblem::StepProblem(const DistributedNetwork& network, const std::vector<double>& masses,
                         std::vector<std::unique_ptr<Effect>> effects)
    : network_(network),
      graph_(buildJacobianGraph(network)),
      masses_(network.ownedNodeValues(masses, "hooke::masses")),
      effects_(std::move(effects)),
      predictor_(Teuchos::rcp(new Vector(network.dofMap()))),
      overlap_(Teuchos::rcp(new Vector(network.overlapDofMap()))),
      scratchResidual_("hooke::scratchResidual", kDim * network.numOwnedNodes()),
      space_(Thyra::createVectorSpace<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(
          network.dofMap())) {
  MEB::InArgsSetup<double> inArgs;
  inArgs.setModelEvalDescription(description());
  inArgs.setSupports(MEB::IN_ARG_x);
  nominal_ = inArgs;
  nominal_.set_x(Thyra::createVector(predictor_, space_));
}

void StepProblem::setStep(const Vector& predictor, double h2) {
  Tpetra::deep_copy(*predictor_, predictor);
  h2_ = h2;
}

void StepProblem::setLinearSolverFactory(
    const Teuchos::RCP<const Thyra::LinearOpWithSolveFactoryBase<double>>& factory) {
  linearSolverFactory_ = factory;
}

ConstDofView StepProblem::overlapPositions(const Vector& x) const {
  overlap_->doImport(x, *network_.overlapImport(), Tpetra::INSERT);
  return column(*overlap_);
}

void StepProblem::evaluate(const Vector& x, Vector* residual, CrsMatrix* jacobian) const {
  Kokkos::Timer timer;
  AssemblyTargets targets;
  targets.positions = overlapPositions(x);
  targets.layout = graph_.layout;
  targets.h2 = h2_;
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
  if (jacobian) {
    jacobian->resumeFill();
    jacobian->setAllToScalar(0.0);
    targets.values = jacobian->getLocalMatrixDevice().values;
    const auto values = targets.values;
    const auto layout = targets.layout;
    Kokkos::parallel_for(
        "hooke::StepProblem::massDiagonal",
        Kokkos::RangePolicy<ExecutionSpace>(0, network_.numOwnedNodes()),
        KOKKOS_LAMBDA(const LocalOrdinal k) { layout.addDiagonal(values, k, M(k)); });
  }
  for (const auto& effect : effects_) effect->assemble(targets);
  if (jacobian) jacobian->fillComplete();
  Kokkos::fence();

  const double seconds = timer.seconds();
  if (jacobian) {
    stats_.jacobianSeconds += seconds;
    ++stats_.jacobians;
  } else {
    stats_.residualSeconds += seconds;
  }
  if (residual) ++stats_.residuals;
}

Teuchos::RCP<CrsMatrix> StepProblem::createMatrix() const {
  return Teuchos::rcp(new CrsMatrix(graph_.graph));
}

double StepProblem::potentialEnergy(const Vector& x) const {
  const auto positions = overlapPositions(x);
  double local = 0;
  for (const auto& effect : effects_) local += effect->energy(positions);
  double global = 0;
  Teuchos::reduceAll(*network_.comm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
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
  Teuchos::RCP<Tpetra::Operator<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>> op = createMatrix();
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
  const Teuchos::RCP<CrsMatrix> jacobian =
      Teuchos::nonnull(W)
          ? Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(W), true)
          : Teuchos::null;
  evaluate(*x, residual.get(), jacobian.get());
}

}  // namespace hooke
