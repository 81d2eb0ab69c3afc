#pragma once
// Stratimikos's door to BlockGaussSeidel: `Preconditioner Type` = "Block Gauss-Seidel". Built
// once on the Jacobian (its layout checked then), it only recomputes the inverted diagonal
// blocks when Newton hands it the same matrix with new values. Included only by
// solvers/linear_solver.cpp, the one translation unit that pays for Thyra's factory headers.

#include "hooke/solvers/block_gauss_seidel.hpp"

#include <Teuchos_ParameterList.hpp>
#include <Thyra_DefaultPreconditioner.hpp>
#include <Thyra_PreconditionerFactoryBase.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>

namespace hooke {

class BlockGaussSeidelFactory : public Thyra::PreconditionerFactoryBase<Scalar> {
 public:
  using ThyraOp = Thyra::TpetraLinearOp<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

  bool isCompatible(const Thyra::LinearOpSourceBase<Scalar>& source) const override {
    return !matrixOf(source).is_null();
  }

  Teuchos::RCP<Thyra::PreconditionerBase<Scalar>> createPrec() const override {
    return Teuchos::rcp(new Thyra::DefaultPreconditioner<Scalar>);
  }

  void initializePrec(const Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>& source,
                      Thyra::PreconditionerBase<Scalar>* prec,
                      const Thyra::ESupportSolveUse) const override {
    const auto matrix = matrixOf(*source);
    auto* defaultPrec = dynamic_cast<Thyra::DefaultPreconditioner<Scalar>*>(prec);
    TEUCHOS_TEST_FOR_EXCEPTION(matrix.is_null() || defaultPrec == nullptr, std::logic_error,
                               "Block Gauss-Seidel: not a Tpetra::CrsMatrix");
    // Hooke's Jacobian keeps one graph for the run: the layout is checked once.
    auto held = Teuchos::rcp_dynamic_cast<ThyraOp>(defaultPrec->getNonconstUnspecifiedPrecOp());
    auto sgs = held.is_null()
                   ? Teuchos::null
                   : Teuchos::rcp_dynamic_cast<BlockGaussSeidel>(held->getTpetraOperator());
    if (sgs.is_null() || &sgs->op() != matrix.get() || !matrix->isStaticGraph()) {
      sgs = Teuchos::rcp(new BlockGaussSeidel(matrix));
      sgs->compute();
      defaultPrec->initializeUnspecified(
          Thyra::createLinearOp(Teuchos::RCP<BlockGaussSeidel::Operator>(sgs)));
      return;
    }
    sgs->compute();
  }

  void uninitializePrec(Thyra::PreconditionerBase<Scalar>* prec,
                        Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>* source,
                        Thyra::ESupportSolveUse* use) const override {
    if (source) *source = Teuchos::null;
    if (use) *use = Thyra::SUPPORT_SOLVE_UNSPECIFIED;
    dynamic_cast<Thyra::DefaultPreconditioner<Scalar>&>(*prec).uninitialize();
  }

  void setParameterList(const Teuchos::RCP<Teuchos::ParameterList>& list) override {
    list->validateParameters(*getValidParameters());
    list_ = list;
  }
  Teuchos::RCP<Teuchos::ParameterList> getNonconstParameterList() override { return list_; }
  Teuchos::RCP<Teuchos::ParameterList> unsetParameterList() override {
    auto old = list_;
    list_ = Teuchos::null;
    return old;
  }
  Teuchos::RCP<const Teuchos::ParameterList> getParameterList() const override { return list_; }
  /// One sweep, undamped (damping did not lower CG's iterations on Hooke's lattices); the
  /// one key says how CG uses it (read by buildLinearSolverFactory, not here).
  Teuchos::RCP<const Teuchos::ParameterList> getValidParameters() const override {
    static const auto valid = [] {
      auto list = Teuchos::rcp(new Teuchos::ParameterList("Block Gauss-Seidel"));
      list->set(kEisenstat, true,
                "With Belos CG ('Pseudo Block CG' or 'Block CG'): CG runs on (D+L)^-1 A "
                "(D+U)^-1 with D as its preconditioner (Eisenstat's trick), whose product is "
                "the two sweeps, one pass over the matrix an iteration instead of two; the "
                "iterations are those of CG with the sweep on A, the tolerance is met on "
                "b - A x. false: the sweep is Belos's preconditioner on A, as it always is "
                "for GMRES and the other Krylov solvers");
      return list;
    }();
    return valid;
  }

  static constexpr const char* kEisenstat = "Eisenstat Trick";

 private:
  static Teuchos::RCP<const BlockGaussSeidel::Matrix> matrixOf(
      const Thyra::LinearOpSourceBase<Scalar>& source) {
    const auto op = Teuchos::rcp_dynamic_cast<const ThyraOp>(source.getOp());
    return op.is_null() ? Teuchos::null
                        : Teuchos::rcp_dynamic_cast<const BlockGaussSeidel::Matrix>(
                              op->getConstTpetraOperator());
  }

  Teuchos::RCP<Teuchos::ParameterList> list_;
};

}  // namespace hooke
