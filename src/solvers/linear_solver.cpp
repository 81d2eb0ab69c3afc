// Kept apart from everything else: registering MueLu instantiates its Thyra factory in this
// translation unit, which costs about 15 s of compile time that no other change should pay.

#include "hooke/solvers/linear_solver.hpp"

#include "hooke/core/error.hpp"
#include "hooke/solvers/block_gauss_seidel_factory.hpp"
#include "hooke/solvers/eisenstat_solver.hpp"
#include "hooke/solvers/preconditioner_reuse.hpp"
#include "hooke/solvers/reusing_ifpack2_factory.hpp"

#include <Ifpack2_Factory.hpp>
#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include "hooke/core/types.hpp"

#include <cmath>
#include <limits>

namespace hooke {

namespace {

using MueLuFactory =
    Thyra::MueLuPreconditionerFactory<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>;

/// Stratimikos's MueLu factory, changed in one way: the hierarchy it built is kept for the
/// Jacobians that follow until `reuse` says it has gone stale (solvers/preconditioner_reuse.hpp).
class KeptMueLuFactory : public MueLuFactory {
 public:
  explicit KeptMueLuFactory(Teuchos::RCP<PreconditionerReuse> reuse) : reuse_(std::move(reuse)) {}

  void initializePrec(const Teuchos::RCP<const Thyra::LinearOpSourceBase<Scalar>>& fwdOpSrc,
                      Thyra::PreconditionerBase<Scalar>* prec,
                      const Thyra::ESupportSolveUse use) const override {
    const auto* held = dynamic_cast<const Thyra::DefaultPreconditioner<Scalar>*>(prec);
    if (held && !held->getUnspecifiedPrecOp().is_null() && !reuse_->stale()) return;
    MueLuFactory::initializePrec(fwdOpSrc, prec, use);
    reuse_->built();
  }

 private:
  Teuchos::RCP<PreconditionerReuse> reuse_;
};

/// Makes the factories the builder asks for, each sharing one PreconditionerReuse.
class KeptMueLuFactories
    : public Teuchos::AbstractFactory<Thyra::PreconditionerFactoryBase<Scalar>> {
 public:
  explicit KeptMueLuFactories(Teuchos::RCP<PreconditionerReuse> reuse) : reuse_(std::move(reuse)) {}
  Teuchos::RCP<Thyra::PreconditionerFactoryBase<Scalar>> create() const override {
    return Teuchos::rcp(new KeptMueLuFactory(reuse_));
  }

 private:
  Teuchos::RCP<PreconditionerReuse> reuse_;
};

void registerPreconditioners(Stratimikos::DefaultLinearSolverBuilder& builder,
                             const Teuchos::RCP<PreconditionerReuse>& reuse = Teuchos::null) {
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>,
                                  ReusingIfpack2Factory>(),
      "Ifpack2");
  if (reuse.is_null())
    Stratimikos::enableMueLu<LocalOrdinal, GlobalOrdinal, NodeType>(builder, "MueLu");
  else
    builder.setPreconditioningStrategyFactory(Teuchos::rcp(new KeptMueLuFactories(reuse)), "MueLu");
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>,
                                  BlockGaussSeidelFactory>(),
      "Block Gauss-Seidel");
}

std::string stringOr(const Teuchos::ParameterList& params, const std::string& name,
                     const std::string& fallback) {
  return params.isType<std::string>(name) ? params.get<std::string>(name) : fallback;
}

/// The sublist at "A/B/C" of `params`, or null when one of them is missing.
const Teuchos::ParameterList* sublistAt(const Teuchos::ParameterList& params,
                                        const std::string& path) {
  const Teuchos::ParameterList* list = &params;
  std::size_t from = 0;
  while (list && from <= path.size()) {
    const auto to = std::min(path.find('/', from), path.size());
    const std::string name = path.substr(from, to - from);
    list = list->isSublist(name) ? &list->sublist(name) : nullptr;
    from = to + 1;
  }
  return list;
}

std::string solverType(const Teuchos::ParameterList& params) {
  return stringOr(params, "Linear Solver Type", "Belos");
}

const Teuchos::ParameterList* mueLuList(const Teuchos::ParameterList& params) {
  const auto* types = params.getPtr<Teuchos::ParameterList>("Preconditioner Types");
  return types && types->isSublist("MueLu") ? &types->sublist("MueLu") : nullptr;
}

/// MueLu's coarse solve through Amesos2 (its default, KLU2).
bool directCoarseSolve(const Teuchos::ParameterList& params) {
  const auto* muelu = mueLuList(params);
  const std::string coarse = muelu ? stringOr(*muelu, "coarse: type", "KLU2") : "KLU2";
  return coarse == "KLU2" || coarse == "Klu" || coarse == "KLU" || coarse == "Amesos2";
}

/// A coarse solve through Amesos2 on more than one rank is right only on a level that
/// gatherCoarseLevels puts on one rank: refused where the user's repartition keys would spread
/// the levels again.
void refuseSpreadCoarseLevels(const Teuchos::ParameterList& params) {
  const auto* muelu = mueLuList(params);
  if (!muelu) return;
  for (auto it = muelu->begin(); it != muelu->end(); ++it)
    if (muelu->name(it).rfind("repartition:", 0) == 0)
      throw InputError("Linear Solver/Preconditioner Types/MueLu: 'coarse: type' = '" +
                       stringOr(*muelu, "coarse: type", "KLU2") +
                       "' is a direct solve through Amesos2, which is wrong on a matrix spread "
                       "over more than one MPI rank in Trilinos 13.2; Hooke puts MueLu's coarse "
                       "levels on one rank for it, which '" +
                       muelu->name(it) +
                       "' would change: leave the repartition keys out, or set 'coarse: type' "
                       "to RELAXATION or CHEBYSHEV");
}

/// Whether MueLu makes coarse levels of a matrix of `rows` equations: not when it is within
/// 'coarse: max size', and then its only level is the whole matrix.
bool hasCoarseLevels(const Teuchos::ParameterList& muelu, Tpetra::global_size_t rows) {
  const int maxSize =
      muelu.isType<int>("coarse: max size") ? muelu.get<int>("coarse: max size") : 2000;
  return rows > static_cast<Tpetra::global_size_t>(maxSize);
}

/// Every level of MueLu's hierarchy but the finest moved to one rank (MueLu's repartitioning
/// to a single part, on a communicator of that rank alone), so that the coarse solve is
/// Amesos2 on one rank: exact where a relaxation leaves the hierarchy's stiffest error, the
/// network's near rigid motions at a large time step (1000x the explicit limit on the peers'
/// 50^3 lattice: 389 -> 169 CG iterations for 11 Newton iterations on 2 ranks).
void gatherCoarseLevels(Teuchos::ParameterList& muelu) {
  muelu.set("repartition: enable", true);
  muelu.set("repartition: start level", 1);
  // A rank with fewer rows than this asks for repartitioning, into rows / this parts: one.
  muelu.set("repartition: min rows per proc", std::numeric_limits<int>::max());
  muelu.set("repartition: partitioner", "zoltan2");
  // Of one part Zoltan2 computes nothing; an algorithm named that needs no coordinates.
  muelu.sublist("repartition: params").set("algorithm", "scotch");
}

}  // namespace

Teuchos::RCP<Teuchos::ParameterList> defaultLinearSolverParameters() {
  auto params = Teuchos::rcp(new Teuchos::ParameterList("Linear Solver"));
  params->set("Linear Solver Type", "Belos");
  auto& belos = params->sublist("Linear Solver Types").sublist("Belos");
  belos.set("Solver Type", "Pseudo Block CG");
  auto& cg = belos.sublist("Solver Types").sublist("Pseudo Block CG");
  cg.set("Convergence Tolerance", 1e-10);
  cg.set("Maximum Iterations", 1000);
  belos.sublist("VerboseObject").set("Verbosity Level", "none");
  params->set("Preconditioner Type", "Block Gauss-Seidel");
  return params;
}

Teuchos::RCP<Teuchos::ParameterList> mueLuLinearSolverParameters() {
  auto params = defaultLinearSolverParameters();
  params->sublist("Linear Solver Types")
      .sublist("Belos")
      .sublist("Solver Types")
      .sublist("Pseudo Block CG")
      .set("Maximum Iterations", 2000);
  params->set("Preconditioner Type", "MueLu");
  auto& muelu = params->sublist("Preconditioner Types").sublist("MueLu");
  muelu.set("verbosity", "none");
  muelu.set("number of equations", 3);
  // Plain aggregation: smoothed aggregation's denser coarse matrices doubled the peak memory
  // (xml-params/linear-solver/cg-muelu-unsmoothed.xml says by how much, and what it costs).
  muelu.set("multigrid algorithm", "unsmoothed");
  muelu.set("smoother: type", "CHEBYSHEV");
  muelu.set("max levels", 4);
  muelu.set("coarse: max size", 500);
  muelu.set("coarse: type", "KLU2");
  return params;
}

LinearSolverChoice chooseLinearSolver(long long nodes, double extent,
                                      const std::function<double()>& stepRatio) {
  LinearSolverChoice choice;
  choice.extent = extent;
  choice.params = defaultLinearSolverParameters();
  const auto number = [](double x) { return messageNumber(x, 4); };
  const std::string sgs = "CG + block Gauss-Seidel: ";
  const std::string pays = " (MueLu pays from " + number(kMueLuScale) + ")";
  // s <= min(stepRatio, extent): each alone can settle the choice.
  if (nodes < kMueLuNodes) {
    choice.reason = sgs + std::to_string(nodes) + " nodes (MueLu pays from " +
                    std::to_string(kMueLuNodes) + ")";
    return choice;
  }
  const std::string across = number(extent) + " links across";
  if (extent < kMueLuScale) {
    choice.reason = sgs + "the network is " + across + pays;
    return choice;
  }
  choice.stepRatio = stepRatio();
  const std::string times = number(choice.stepRatio) + " times the explicit limit";
  if (choice.stepRatio < kMueLuScale) {
    choice.reason = sgs + "the step is " + times + pays;
    return choice;
  }
  const double scale =
      1 / std::sqrt(1 / (choice.stepRatio * choice.stepRatio) + 1 / (extent * extent));
  const std::string terms =
      "a step of " + times + " on a network " + across + ": scale " + number(scale);
  if (scale < kMueLuScale) {
    choice.reason = sgs + terms + pays;
    return choice;
  }
  choice.params = mueLuLinearSolverParameters();
  choice.reason = "CG + MueLu: " + terms + " (at least " + number(kMueLuScale) + "), " +
                  std::to_string(nodes) + " nodes (at least " + std::to_string(kMueLuNodes) + ")";
  return choice;
}

Teuchos::RCP<const Teuchos::ParameterList> validLinearSolverParameters() {
  Stratimikos::DefaultLinearSolverBuilder builder;
  registerPreconditioners(builder);
  return builder.getValidParameters();
}

std::vector<std::string> unusedPreconditionerLists(const Teuchos::ParameterList& params) {
  std::vector<std::string> warnings;
  const auto* types = params.getPtr<Teuchos::ParameterList>("Preconditioner Types");
  if (!types) return warnings;
  const std::string chosen = stringOr(params, "Preconditioner Type", "None");
  for (auto it = types->begin(); it != types->end(); ++it)
    if (types->isSublist(types->name(it)) && types->name(it) != chosen)
      warnings.push_back("Linear Solver/Preconditioner Types/" + types->name(it) +
                         " is given but not used: 'Preconditioner Type' is '" + chosen +
                         "' (set it to '" + types->name(it) + "' to use that list)");
  return warnings;
}

bool usesEisenstatTrick(const Teuchos::ParameterList& params) {
  if (solverType(params) != "Belos" ||
      stringOr(params, "Preconditioner Type", "None") != "Block Gauss-Seidel")
    return false;
  const auto* belos = sublistAt(params, "Linear Solver Types/Belos");
  const std::string krylov =
      belos ? stringOr(*belos, "Solver Type", "Pseudo Block GMRES") : "Pseudo Block GMRES";
  if (krylov != "Pseudo Block CG" && krylov != "Block CG") return false;
  const auto* sgs = sublistAt(params, "Preconditioner Types/Block Gauss-Seidel");
  return !sgs || !sgs->isParameter(BlockGaussSeidelFactory::kEisenstat) ||
         sgs->get<bool>(BlockGaussSeidelFactory::kEisenstat);
}

bool usesMueLu(const Teuchos::ParameterList& params) {
  return stringOr(params, "Preconditioner Type", "None") == "MueLu";
}

Teuchos::RCP<MultiVector> rigidBodyModes(const MultiVector& positions) {
  const auto& map = positions.getMap();
  const auto x = positions.getLocalViewHost(Tpetra::Access::ReadOnly);
  const size_t nodes = x.extent(0) / 3;
  // The centroid, then the second moments C = sum d d^T of the offsets d from it.
  double local[4] = {0, 0, 0, static_cast<double>(nodes)}, sum[4];
  for (size_t k = 0; k < nodes; ++k)
    for (int c = 0; c < 3; ++c) local[c] += x(3 * k + c, 0);
  Teuchos::reduceAll(*map->getComm(), Teuchos::REDUCE_SUM, 4, local, sum);
  const auto offset = [&](size_t k, int c) { return x(3 * k + c, 0) - sum[c] / sum[3]; };
  double moments[9] = {}, C[9];
  for (size_t k = 0; k < nodes; ++k)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) moments[3 * a + b] += offset(k, a) * offset(k, b);
  Teuchos::reduceAll(*map->getComm(), Teuchos::REDUCE_SUM, 9, moments, C);
  // Rotations about C's principal axes: about axis i, sum |a_i x d|^2 = tr C - lambda_i, which
  // is 0 for the axis of a straight chain (and every axis of a single node). Such a mode is
  // left out: MueLu refuses a near-null space with a zero column, and one that moves the nodes
  // by 1e-4 of their spread or less (a chain straight but for round-off) is noise to it.
  double lambda[3], work[9];
  int info = 0;
  Teuchos::LAPACK<int, double>().SYEV('V', 'U', 3, C, 3, lambda, work, 9, &info);
  const double trace = lambda[0] + lambda[1] + lambda[2];
  std::vector<int> axes;
  for (int i = 0; i < 3; ++i)
    if (info == 0 && trace - lambda[i] > 1e-8 * trace) axes.push_back(i);
  auto modes = Teuchos::rcp(new MultiVector(map, 3 + axes.size()));
  const auto m = modes->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t k = 0; k < nodes; ++k) {
    const double d[3] = {offset(k, 0), offset(k, 1), offset(k, 2)};
    for (int c = 0; c < 3; ++c)
      for (size_t j = 0; j < m.extent(1); ++j) m(3 * k + c, j) = c == static_cast<int>(j);
    for (size_t r = 0; r < axes.size(); ++r) {  // a x d, a the axis (column axes[r] of C)
      const double* a = C + 3 * axes[r];
      m(3 * k + 0, 3 + r) = a[1] * d[2] - a[2] * d[1];
      m(3 * k + 1, 3 + r) = a[2] * d[0] - a[0] * d[2];
      m(3 * k + 2, 3 + r) = a[0] * d[1] - a[1] * d[0];
    }
  }
  return modes;
}

Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> buildLinearSolverFactory(
    const Teuchos::ParameterList& params, const Teuchos::Comm<int>& comm,
    const Teuchos::RCP<MultiVector>& nearNullSpace,
    const Teuchos::RCP<PreconditionerReuse>& reuse) {
  const bool distributed = comm.getSize() > 1;
  if (distributed && solverType(params) == "Amesos2")
    throw InputError(
        "Linear Solver: the direct solver (Amesos2 KLU2) returns wrong solutions on more than "
        "one MPI rank in Trilinos 13.2; run it on 1 rank, or choose an iterative preset such as "
        "xml-params/linear-solver/cg-jacobi.xml");
  const bool gatherCoarse = distributed && usesMueLu(params) && directCoarseSolve(params);
  if (gatherCoarse) refuseSpreadCoarseLevels(params);
  // Stratimikos offers them, but Hooke's matrices are Tpetra's; they would fail at every solve.
  for (const auto& [key, epetraOnly] :
       {std::pair{"Linear Solver Type", "AztecOO"}, std::pair{"Linear Solver Type", "Amesos"},
        std::pair{"Preconditioner Type", "ML"}, std::pair{"Preconditioner Type", "Ifpack"}})
    if (stringOr(params, key, "") == epetraOnly)
      throw InputError(std::string("Linear Solver: '") + key + "' = '" + epetraOnly +
                       "' works on Epetra matrices only; Hooke's are Tpetra's: use Belos or "
                       "Amesos2, with Block Gauss-Seidel, Ifpack2, MueLu or None");
  // Ifpack2 refuses an unknown type only at the first solve, and with a logic_error.
  if (stringOr(params, "Preconditioner Type", "None") == "Ifpack2") {
    const auto* types = params.getPtr<Teuchos::ParameterList>("Preconditioner Types");
    const std::string type = types && types->isSublist("Ifpack2")
                                 ? stringOr(types->sublist("Ifpack2"), "Prec Type", "ILUT")
                                 : "ILUT";
    if (!Ifpack2::Factory::isSupported<CrsMatrix>(type))
      throw InputError("Linear Solver/Preconditioner Types/Ifpack2/Prec Type: '" + type +
                       "' is not an Ifpack2 preconditioner (RELAXATION, CHEBYSHEV, RILUK, ILUT, "
                       "SCHWARZ, ... as Ifpack2's documentation lists them)");
  }
  Stratimikos::DefaultLinearSolverBuilder builder;
  registerPreconditioners(builder, reuse);
  auto list = Teuchos::rcp(new Teuchos::ParameterList(params));
  if (nearNullSpace && usesMueLu(params)) {
    auto& muelu = list->sublist("Preconditioner Types").sublist("MueLu");
    if (!muelu.isParameter("Nullspace")) muelu.set("Nullspace", nearNullSpace);
  }
  if (gatherCoarse) {
    // A network within 'coarse: max size' has one level, the whole matrix, which on several
    // ranks Amesos2 cannot solve: it is relaxed instead, as the finest level of any hierarchy
    // (and so is a matrix whose size is not known here).
    auto& muelu = list->sublist("Preconditioner Types").sublist("MueLu");
    if (nearNullSpace && hasCoarseLevels(muelu, nearNullSpace->getGlobalLength()))
      gatherCoarseLevels(muelu);
    else
      muelu.set("coarse: type", "RELAXATION");
  }
  // Stratimikos hands each Belos solver its sublist only at the first solve, after the run
  // has begun writing; its keys are checked here instead.
  const auto belosTypes = "Linear Solver Types/Belos/Solver Types";
  const auto* given = sublistAt(params, belosTypes);
  const auto* known = sublistAt(*builder.getValidParameters(), belosTypes);
  if (given && known)
    for (auto it = given->begin(); it != given->end(); ++it)
      if (given->isSublist(given->name(it)) && known->isSublist(given->name(it)))
        given->sublist(given->name(it)).validateParameters(known->sublist(given->name(it)));
  // With the trick no Block Gauss-Seidel factory sees its sublist (Belos gets no
  // preconditioner of Stratimikos's), so its keys are checked here.
  if (const auto* sgs = sublistAt(params, "Preconditioner Types/Block Gauss-Seidel"))
    sgs->validateParameters(*BlockGaussSeidelFactory().getValidParameters());
  const bool eisenstat = usesEisenstatTrick(params);
  // The trick hands Belos its preconditioner (the block diagonal) itself.
  if (eisenstat) list->set("Preconditioner Type", "None");
  builder.setParameterList(list);
  const auto factory = builder.createLinearSolveStrategy("");
  if (!eisenstat) return factory;
  return Teuchos::rcp(new EisenstatSolveFactory(factory));
}

Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> buildIndefiniteSolverFactory(
    const Teuchos::ParameterList& params, bool direct, double tolerance) {
  auto list = Teuchos::rcp(new Teuchos::ParameterList("Linear Solver"));
  if (direct) {
    list->set("Linear Solver Type", "Amesos2");
    list->sublist("Linear Solver Types").sublist("Amesos2").set("Solver Type", "KLU2");
    list->set("Preconditioner Type", "None");
  } else {
    list->set("Linear Solver Type", "Belos");
    auto& belos = list->sublist("Linear Solver Types").sublist("Belos");
    belos.set("Solver Type", "Pseudo Block GMRES");
    auto& gmres = belos.sublist("Solver Types").sublist("Pseudo Block GMRES");
    gmres.set("Convergence Tolerance", tolerance);
    gmres.set("Maximum Iterations", 1000);
    gmres.set("Num Blocks", 200);
    belos.sublist("VerboseObject").set("Verbosity Level", "none");
    const std::string preconditioner = stringOr(params, "Preconditioner Type", "None");
    list->set("Preconditioner Type", preconditioner);
    if (preconditioner != "None" && params.isSublist("Preconditioner Types") &&
        params.sublist("Preconditioner Types").isSublist(preconditioner))
      list->sublist("Preconditioner Types")
          .set(preconditioner, params.sublist("Preconditioner Types").sublist(preconditioner));
  }
  Stratimikos::DefaultLinearSolverBuilder builder;
  registerPreconditioners(builder);
  builder.setParameterList(list);
  return builder.createLinearSolveStrategy("");
}

bool usesKrylovSolver(const Teuchos::ParameterList& params) {
  return solverType(params) == "Belos";
}

double requestedLinearTolerance(const Teuchos::ParameterList& params, double fallback) {
  if (solverType(params) != "Belos") return fallback;
  const auto* types = params.getPtr<Teuchos::ParameterList>("Linear Solver Types");
  if (!types || !types->isSublist("Belos")) return fallback;
  const auto& belos = types->sublist("Belos");
  const std::string solver = stringOr(belos, "Solver Type", "Pseudo Block GMRES");
  if (!belos.isSublist("Solver Types") || !belos.sublist("Solver Types").isSublist(solver))
    return fallback;
  const auto& solverParams = belos.sublist("Solver Types").sublist(solver);
  return solverParams.isParameter("Convergence Tolerance")
             ? solverParams.get<double>("Convergence Tolerance")
             : fallback;
}

}  // namespace hooke
