#pragma once
// Belos CG with block Gauss-Seidel by Eisenstat's trick (solvers/block_gauss_seidel.hpp), as a
// Thyra solver that NOX's group calls like any other: A x = b is solved as
//   Â y = (D + L)^-1 b,  x = (D + U)^-1 y,  Â = (D + L)^-1 A (D + U)^-1,
// by the Belos solver Stratimikos built from the user's list, with D as its preconditioner.
// The iterations are those of CG with the sweep on A, each one pass over the matrix instead of
// two (a product with A and a sweep).
//
// Belos stops on the transformed residual (D + L)^-1 r; Newton asks for a tolerance on r. So
// the solve ends with r = b - A x computed, its relative norm is what it reports, and where it
// is above the tolerance asked for, the residual is solved for again from that x (at most
// kRounds more times). Included only by solvers/linear_solver.cpp, the one translation unit
// that pays for Thyra's solver headers.

#include "hooke/solvers/block_gauss_seidel.hpp"

#include <Teuchos_ParameterList.hpp>
#include <Thyra_DefaultPreconditioner.hpp>
#include <Thyra_LinearOpWithSolveBase.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace hooke {

class EisenstatSolve : public Thyra::LinearOpWithSolveBase<Scalar> {
 public:
  using ThyraOp = Thyra::TpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;
  using Extract =
      Thyra::TpetraOperatorVectorExtraction<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;
  using Factory = Thyra::LinearOpWithSolveFactoryBase<Scalar>;

  /// Hooke's Jacobian (a BlockJacobian or a CrsMatrix), or null for another operator.
  static Teuchos::RCP<const BlockGaussSeidel::Operator> matrixOf(
      const Thyra::LinearOpBase<Scalar>& op) {
    const auto* thyra = dynamic_cast<const ThyraOp*>(&op);
    if (!thyra) return Teuchos::null;
    const auto tpetra = thyra->getConstTpetraOperator();
    if (!Teuchos::rcp_dynamic_cast<const BlockJacobian>(tpetra).is_null() ||
        !Teuchos::rcp_dynamic_cast<const CrsMatrix>(tpetra).is_null())
      return tpetra;
    return Teuchos::null;
  }

  /// Takes the matrix's new values; the layout is checked and the inner solver built once for a
  /// matrix that keeps its graph (Hooke's Jacobian does, over the run).
  void initialize(const Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>& source,
                  const Factory& inner) {
    const auto matrix = matrixOf(*source->getOp());
    TEUCHOS_TEST_FOR_EXCEPTION(matrix.is_null(), std::logic_error,
                               "Eisenstat's trick: not Hooke's BlockJacobian or a CrsMatrix");
    source_ = source;
    const auto crs = Teuchos::rcp_dynamic_cast<const CrsMatrix>(matrix);
    if (sgs_.is_null() || &sgs_->op() != matrix.get() ||
        (!crs.is_null() && !crs->isStaticGraph())) {
      const auto blocks = Teuchos::rcp_dynamic_cast<const BlockJacobian>(matrix);
      sgs_ = blocks.is_null()
                 ? Teuchos::rcp(new BlockGaussSeidel(crs))
                 : Teuchos::rcp(new BlockGaussSeidel(blocks, BlockGaussSeidel::InPlace{}));
      const auto product = [&](BlockGaussSeidelProduct::Kind kind) {
        return Thyra::createConstLinearOp(Teuchos::RCP<const BlockGaussSeidel::Operator>(
            Teuchos::rcp(new BlockGaussSeidelProduct(sgs_, kind))));
      };
      transformed_ = product(BlockGaussSeidelProduct::Kind::Transformed);
      diagonal_ = Thyra::unspecifiedPrec(product(BlockGaussSeidelProduct::Kind::Diagonal));
      inner_ = inner.createOp();
    }
    sgs_->compute();
    Thyra::initializePreconditionedOp<Scalar>(inner, transformed_, diagonal_, inner_.ptr());
  }

  Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>> source() const { return source_; }

  Teuchos::RCP<const Thyra::VectorSpaceBase<Scalar>> range() const override {
    return source_.is_null() ? Teuchos::null : source_->getOp()->range();
  }
  Teuchos::RCP<const Thyra::VectorSpaceBase<Scalar>> domain() const override {
    return source_.is_null() ? Teuchos::null : source_->getOp()->domain();
  }

 protected:
  bool opSupportedImpl(Thyra::EOpTransp transp) const override {
    return Thyra::opSupported(*source_->getOp(), transp);
  }
  void applyImpl(Thyra::EOpTransp transp, const Thyra::MultiVectorBase<Scalar>& X,
                 const Teuchos::Ptr<Thyra::MultiVectorBase<Scalar>>& Y, Scalar alpha,
                 Scalar beta) const override {
    Thyra::apply(*source_->getOp(), transp, X, Y, alpha, beta);
  }
  bool solveSupportsImpl(Thyra::EOpTransp transp) const override {
    return transp == Thyra::NOTRANS;
  }
  bool solveSupportsSolveMeasureTypeImpl(Thyra::EOpTransp transp,
                                         const Thyra::SolveMeasureType& type) const override {
    return transp == Thyra::NOTRANS &&
           (type.useDefault() ||
            type(Thyra::SOLVE_MEASURE_NORM_RESIDUAL, Thyra::SOLVE_MEASURE_NORM_RHS) ||
            type(Thyra::SOLVE_MEASURE_NORM_RESIDUAL, Thyra::SOLVE_MEASURE_NORM_INIT_RESIDUAL));
  }

  Thyra::SolveStatus<Scalar> solveImpl(
      Thyra::EOpTransp transp, const Thyra::MultiVectorBase<Scalar>& B,
      const Teuchos::Ptr<Thyra::MultiVectorBase<Scalar>>& X,
      const Teuchos::Ptr<const Thyra::SolveCriteria<Scalar>> criteria) const override {
    TEUCHOS_TEST_FOR_EXCEPTION(transp != Thyra::NOTRANS, std::logic_error,
                               "Eisenstat's trick: only A x = b is solved");
    const auto b = Extract::getConstTpetraMultiVector(Teuchos::rcpFromRef(B));
    const auto x = Extract::getTpetraMultiVector(Teuchos::rcpFromPtr(X));
    const size_t columns = b->getNumVectors();
    if (work_.size() != 3 || work_[0]->getNumVectors() != columns) {
      work_.clear();
      for (int v = 0; v < 3; ++v)
        work_.push_back(Teuchos::rcp(new MultiVector(b->getMap(), columns, false)));
    }
    MultiVector &r = *work_[0], &bHat = *work_[1], &y = *work_[2];
    std::vector<double> norms(columns), scale(columns);
    const auto residual = [&](bool start) {  // r = b - A x, and the largest ||r_j|| / scale_j
      if (start) x->normInf(norms);
      if (start && *std::max_element(norms.begin(), norms.end()) == 0) {
        Tpetra::deep_copy(r, *b);  // NOX's zero guess: no product needed
      } else {
        sgs_->op().apply(*x, r);
        r.update(1.0, *b, -1.0);
      }
      r.norm2(norms);
      double largest = 0;
      for (size_t j = 0; j < columns; ++j)
        if (norms[j] > 0) largest = std::max(largest, norms[j] / scale[j]);
      return largest;
    };
    const bool fromInitial =
        !criteria.is_null() && criteria->solveMeasureType(Thyra::SOLVE_MEASURE_NORM_RESIDUAL,
                                                          Thyra::SOLVE_MEASURE_NORM_INIT_RESIDUAL);
    const bool given =
        !criteria.is_null() && !criteria->solveMeasureType.useDefault() &&
        criteria->requestedTol != Thyra::SolveCriteria<Scalar>::unspecifiedTolerance();
    const double tolerance = given ? criteria->requestedTol : 0.0;
    if (fromInitial) {
      std::fill(scale.begin(), scale.end(), 1.0);
      residual(true);
      scale = norms;
    } else {
      b->norm2(scale);
    }
    double achieved = residual(true);
    Thyra::SolveStatus<Scalar> inner;
    int iterations = 0;
    for (int round = 0; round <= kRounds; ++round) {
      // A d = r as Â y = (D + L)^-1 r, d = (D + U)^-1 y, from y = 0.
      sgs_->lowerSolve(r, bHat);
      y.putScalar(0.0);
      Thyra::SolveCriteria<Scalar> asked;
      if (given) {
        double relative = HUGE_VAL;  // the tolerance, relative to this round's residual
        for (size_t j = 0; j < columns; ++j)
          if (norms[j] > 0) relative = std::min(relative, tolerance * scale[j] / norms[j]);
        asked =
            Thyra::SolveCriteria<Scalar>(Thyra::SolveMeasureType(Thyra::SOLVE_MEASURE_NORM_RESIDUAL,
                                                                 Thyra::SOLVE_MEASURE_NORM_RHS),
                                         relative, criteria->extraParameters);
      }
      inner = Thyra::solve<Scalar>(*inner_, Thyra::NOTRANS, *thyra(bHat), thyra(y).ptr(),
                                   given ? Teuchos::ptrFromRef(asked).getConst() : Teuchos::null);
      if (!inner.extraParameters.is_null())
        iterations += inner.extraParameters->get("Iteration Count", 0);
      sgs_->upperSolve(y, bHat);
      x->update(1.0, bHat, 1.0);
      achieved = residual(false);
      if (!given || !(achieved > tolerance) || inner.solveStatus != Thyra::SOLVE_STATUS_CONVERGED)
        break;
    }
    Thyra::SolveStatus<Scalar> status;
    // Belos's verdict is on the transformed residual; this one is on r.
    status.solveStatus = !given                  ? inner.solveStatus
                         : achieved <= tolerance ? Thyra::SOLVE_STATUS_CONVERGED
                                                 : Thyra::SOLVE_STATUS_UNCONVERGED;
    status.achievedTol = achieved;
    status.message =
        "Belos CG with block Gauss-Seidel by Eisenstat's trick: " + std::to_string(iterations) +
        " iterations, ||b - A x|| / ||b|| = " + std::to_string(achieved);
    status.extraParameters = Teuchos::parameterList();
    status.extraParameters->set("Iteration Count", iterations);
    status.extraParameters->set("Belos/Iteration Count", iterations);
    status.extraParameters->set("Belos/Achieved Tolerance", achieved);
    return status;
  }

 private:
  /// Solves of the residual after the first; each restarts CG, so they are a safeguard: the two
  /// residuals' norms differ by a factor that changes slowly between Newton iterations.
  static constexpr int kRounds = 2;

  Teuchos::RCP<Thyra::MultiVectorBase<Scalar>> thyra(MultiVector& v) const {
    return Thyra::createMultiVector<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>(
        Teuchos::rcpFromRef(v), transformed_->range());
  }

  Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>> source_;
  Teuchos::RCP<BlockGaussSeidel> sgs_;
  Teuchos::RCP<const Thyra::LinearOpBase<Scalar>> transformed_;
  Teuchos::RCP<const Thyra::PreconditionerBase<Scalar>> diagonal_;
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<Scalar>> inner_;
  /// r, the transformed right-hand side and y, kept from solve to solve as the sweep keeps its
  /// own vectors.
  mutable std::vector<Teuchos::RCP<MultiVector>> work_;
};

/// Wraps the Belos factory Stratimikos built (without a preconditioner of its own).
class EisenstatSolveFactory : public Thyra::LinearOpWithSolveFactoryBase<Scalar> {
 public:
  explicit EisenstatSolveFactory(Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<Scalar>> inner)
      : inner_(std::move(inner)) {}

  bool isCompatible(const Thyra::LinearOpSourceBase<Scalar>& source) const override {
    return !EisenstatSolve::matrixOf(*source.getOp()).is_null();
  }
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<Scalar>> createOp() const override {
    return Teuchos::rcp(new EisenstatSolve);
  }
  void initializeOp(const Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>& source,
                    Thyra::LinearOpWithSolveBase<Scalar>* op,
                    const Thyra::ESupportSolveUse) const override {
    auto* solve = dynamic_cast<EisenstatSolve*>(op);
    TEUCHOS_TEST_FOR_EXCEPTION(solve == nullptr, std::logic_error,
                               "Eisenstat's trick: an operator its factory did not create");
    solve->initialize(source, *inner_);
  }
  void uninitializeOp(Thyra::LinearOpWithSolveBase<Scalar>* op,
                      Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>* source,
                      Teuchos::RCP<const Thyra::PreconditionerBase<Scalar>>* prec,
                      Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>* approximate,
                      Thyra::ESupportSolveUse* use) const override {
    if (source) *source = dynamic_cast<EisenstatSolve&>(*op).source();
    if (prec) *prec = Teuchos::null;
    if (approximate) *approximate = Teuchos::null;
    if (use) *use = Thyra::SUPPORT_SOLVE_UNSPECIFIED;
  }

  void setParameterList(const Teuchos::RCP<Teuchos::ParameterList>& list) override {
    inner_->setParameterList(list);
  }
  Teuchos::RCP<Teuchos::ParameterList> getNonconstParameterList() override {
    return inner_->getNonconstParameterList();
  }
  Teuchos::RCP<Teuchos::ParameterList> unsetParameterList() override {
    return inner_->unsetParameterList();
  }
  Teuchos::RCP<const Teuchos::ParameterList> getParameterList() const override {
    return inner_->getParameterList();
  }
  Teuchos::RCP<const Teuchos::ParameterList> getValidParameters() const override {
    return inner_->getValidParameters();
  }

 private:
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<Scalar>> inner_;
};

}  // namespace hooke
