#pragma once
// The `Linear Solver` sublist: a Stratimikos parameter list, with Ifpack2 and MueLu registered
// (Debian's Stratimikos 13.2 knows only Epetra preconditioners on its own).

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>
#include <Tpetra_MultiVector_decl.hpp>

#include "hooke/core/tpetra.hpp"

#include <functional>
#include <string>
#include <vector>

namespace hooke {

class PreconditionerReuse;

/// Hooke's default list (chooseLinearSolver may take MueLu's in its place for a scene that names
/// none): Belos Pseudo Block CG, relative tolerance 1e-10, preconditioned by one
/// symmetric block Gauss-Seidel sweep of Hooke's own (solvers/block_gauss_seidel.hpp: cheap,
/// symmetric, and strong on the mass-dominated matrices of implicit mass-spring steps),
/// applied by Eisenstat's trick (solvers/eisenstat_solver.hpp).
Teuchos::RCP<Teuchos::ParameterList> defaultLinearSolverParameters();

/// xml-params/linear-solver/cg-muelu-unsmoothed.xml's list (a test keeps the two the same):
/// Belos Pseudo Block CG preconditioned by MueLu plain aggregation, 3 dofs a node, Chebyshev
/// smoothing, a KLU2 coarse solve.
Teuchos::RCP<Teuchos::ParameterList> mueLuLinearSolverParameters();

/// Hooke's choice of linear solver for a scene that names none, and why.
struct LinearSolverChoice {
  Teuchos::RCP<Teuchos::ParameterList> params;  ///< defaultLinearSolverParameters() or MueLu's
  double stepRatio = 0;  ///< h over the explicit stability limit; 0: not estimated
  double extent = 0;     ///< the network's size in links
  std::string reason;    ///< the rule's terms, for the summary
};

/// chooseLinearSolver's thresholds: the least nodes, and the least scale of J's conditioning,
/// at which CG + MueLu pays.
constexpr long long kMueLuNodes = 20000;
constexpr double kMueLuScale = 18;

/// CG + block SGS or CG + MueLu for Hooke's default, by which is cheaper a step. CG + block
/// SGS's iterations grow as the square root of J = M + h^2 K's condition number: about h over
/// the explicit limit 2 / w_max (the mass bounds J's spectrum below) until a step spans the
/// network's slowest elastic mode, whose frequency is w_max over its size in links. Both
/// together: the scale s = (stepRatio^-2 + extent^-2)^(-1/2). MueLu's iterations stay nearly
/// constant, but its hierarchy costs a set-up and up to 1.4 times the memory: it is chosen where
/// s >= kMueLuScale and the network has kMueLuNodes nodes (measured on the peers' lattices:
/// docs/performance.md, "Choosing the preconditioner"). `extent` is the network's
/// bounding-box diagonal over its median link length; `stepRatio` (h / dt_explicit, for which
/// the tangent is assembled) is called only when the other terms leave the choice open.
LinearSolverChoice chooseLinearSolver(long long nodes, double extent,
                                      const std::function<double()>& stepRatio);

/// Everything Stratimikos (with Ifpack2 and MueLu) accepts, with its documentation.
Teuchos::RCP<const Teuchos::ParameterList> validLinearSolverParameters();

/// The rigid-body modes of nodes at `positions`: three translations, and the rotations about
/// the centroid's principal axes that move them (two for a straight chain, none for one node):
/// the near-null space of a free network's stiffness, which smoothed aggregation needs to build
/// coarse spaces that can move and turn.
Teuchos::RCP<MultiVector> rigidBodyModes(const MultiVector& positions);

/// Builds the solver factory (Belos CG with Block Gauss-Seidel wrapped in EisenstatSolveFactory
/// unless its `Eisenstat Trick` is false); throws InputError for settings Trilinos 13.2 gets wrong
/// on more than one rank (Amesos2 direct solves, MueLu with a KLU2 coarse solve). A MueLu
/// preconditioner is given `nearNullSpace` (when not null) as its "Nullspace" unless the list
/// names one, and keeps its hierarchy for later Jacobians as `reuse` says (when not null: the
/// Newton solver reports its solves to the same object; else it is built at every solve).
Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> buildLinearSolverFactory(
    const Teuchos::ParameterList& params, const Teuchos::Comm<int>& comm,
    const Teuchos::RCP<MultiVector>& nearNullSpace = Teuchos::null,
    const Teuchos::RCP<PreconditionerReuse>& reuse = Teuchos::null);

/// The solver for a Newton matrix on which the list's Krylov solve failed (CG breaks down where
/// compressed springs make J indefinite): Amesos2 KLU2 when `direct` (exact; for one rank:
/// RootDirectSolver gathers a distributed matrix there),
/// else Belos GMRES to `tolerance` with the list's preconditioner (symmetric indefinite
/// systems are within GMRES's reach, not CG's).
Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> buildIndefiniteSolverFactory(
    const Teuchos::ParameterList& params, bool direct, double tolerance);

/// Warnings for `Preconditioner Types` sublists the list gives but does not use (another
/// `Preconditioner Type` is chosen): their keys would otherwise be ignored without a word.
std::vector<std::string> unusedPreconditionerLists(const Teuchos::ParameterList& params);

/// Whether the list is Belos CG with block Gauss-Seidel and the trick not turned off, so that
/// the solve reads only the lower blocks of J (EisenstatSolveFactory).
bool usesEisenstatTrick(const Teuchos::ParameterList& params);

/// Whether the list's preconditioner is MueLu.
bool usesMueLu(const Teuchos::ParameterList& params);

/// Whether the list's solver is iterative (Belos), so that a tolerance means something.
bool usesKrylovSolver(const Teuchos::ParameterList& params);

/// The relative tolerance the list asks of its iterative solver, if it names one.
double requestedLinearTolerance(const Teuchos::ParameterList& params, double fallback);

}  // namespace hooke
