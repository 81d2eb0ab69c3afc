#include "hooke/solvers/convergence_tests.hpp"

#include "hooke/solvers/newton_strategies.hpp"

#include <NOX_Solver_LineSearchBased.H>
#include <NOX_Thyra_Vector.H>
#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Vector.hpp>

#include <limits>

namespace hooke {

namespace {
using Extract =
    Thyra::TpetraOperatorVectorExtraction<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

Teuchos::RCP<const Vector> tpetra(const NOX::Abstract::Vector& v) {
  return Extract::getConstTpetraVector(
      dynamic_cast<const NOX::Thyra::Vector&>(v).getThyraRCPVector());
}
}  // namespace

NodeResidualTest::NodeResidualTest(const StepProblem& problem, double rtol)
    : problem_(problem), rtol_(rtol) {}

NOX::StatusTest::StatusType NodeResidualTest::checkStatus(const NOX::Solver::Generic& solver,
                                                          NOX::StatusTest::CheckType type) {
  if (type == NOX::StatusTest::None) return status_ = NOX::StatusTest::Unevaluated;
  const auto& group = solver.getSolutionGroup();
  ratio_ = problem_.convergenceRatio(*tpetra(group.getX()), *tpetra(group.getF()), rtol_);
  return status_ = ratio_ <= 1 ? NOX::StatusTest::Converged : NOX::StatusTest::Unconverged;
}

std::ostream& NodeResidualTest::print(std::ostream& stream, int indent) const {
  stream << std::string(indent, ' ') << status_ << "per-node residual " << ratio_
         << " of its bound (rtol " << rtol_ << ")\n";
  return stream;
}

NodeUpdateTest::NodeUpdateTest(Teuchos::RCP<const NewtonCounters> counters, double utol,
                               double length)
    : counters_(std::move(counters)), utol_(utol), length_(length) {}

NOX::StatusTest::StatusType NodeUpdateTest::checkStatus(const NOX::Solver::Generic& solver,
                                                        NOX::StatusTest::CheckType type) {
  status_ = NOX::StatusTest::Unconverged;
  if (type == NOX::StatusTest::None) return status_ = NOX::StatusTest::Unevaluated;
  const auto* lineSearch = dynamic_cast<const NOX::Solver::LineSearchBased*>(&solver);
  if (solver.getNumIterations() == 0 || !counters_->linearSolveConverged || !lineSearch)
    return status_;
  // A solve whose residual ends above where it began has not reached round-off: it has moved
  // away (a stiff lattice at 1e12 pushed off its rigid motion by a loose first solve sat 20
  // ulps from its root, where no correction could move it).
  if (!(solver.getSolutionGroup().getNormF() < counters_->firstResidual)) return status_;
  const double step = lineSearch->getStepSize();
  if (!(step > 0)) return status_;
  if (movedWithin(*tpetra(solver.getSolutionGroup().getX()),
                  *tpetra(solver.getPreviousSolutionGroup().getX()), step, utol_ * length_))
    status_ = NOX::StatusTest::Converged;
  return status_;
}

bool movedWithin(const Vector& x, const Vector& previous, double step, double reach) {
  const auto X = Kokkos::subview(x.getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  const auto P =
      Kokkos::subview(previous.getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  constexpr double kRoundoff = 16 * std::numeric_limits<double>::epsilon();
  int local = 0;
  // |X - P| = step |d|: compared as such, so that no division by a small step amplifies it.
  Kokkos::parallel_reduce(
      "hooke::movedWithin", Kokkos::RangePolicy<ExecutionSpace>(0, X.extent(0) / kDim),
      KOKKOS_LAMBDA(const LocalOrdinal k, int& moved) {
        double change = 0, position = 0;
        for (int a = 0; a < kDim; ++a) {
          const double d = X(kDim * k + a) - P(kDim * k + a);
          change += d * d;
          position += X(kDim * k + a) * X(kDim * k + a);
        }
        const double bound = step * (reach + kRoundoff * Kokkos::Experimental::sqrt(position));
        if (!(Kokkos::Experimental::sqrt(change) <= bound)) moved += 1;
      },
      local);
  int global = 0;
  Teuchos::reduceAll(*x.getMap()->getComm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global == 0;
}

std::ostream& NodeUpdateTest::print(std::ostream& stream, int indent) const {
  stream << std::string(indent, ' ') << status_ << "per-node Newton correction (utol " << utol_
         << ", length " << length_ << ")\n";
  return stream;
}

}  // namespace hooke
