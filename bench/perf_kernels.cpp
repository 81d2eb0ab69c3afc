// hooke-perf: how fast Hooke's kernels run against what this machine's memory allows.
//
//   mpirun -np R hooke-perf --nodes NX NY NZ [--repeats K] [--steps S] [--stream-mb MB]
//                           [--dt-factor F] [--linear-solver FILE] [--preconditioners]
//
// On a jittered 3-D lattice with face diagonals it measures, as medians of K repeats: a STREAM
// triad (the bandwidth yardstick, run on every rank at once), one assembly (forces and 3x3
// blocks refilled into the fixed-graph matrix), one residual, one SpMV with that matrix, one
// unpreconditioned CG iteration (1 SpMV, 2 dots, 3 updates), with --preconditioners the Ifpack2
// preconditioners' initialize() (symbolic), compute() (numeric) and apply(), and S whole time steps
// split into assembly, linear solve and the rest (dt = F times the explicit limit, default 10; the
// linear solver of FILE, default Hooke's CG + SGS). Prints one JSON object (rank 0) with the
// minimum bytes each kernel must move, so that bench/performance.py can set every time against the
// STREAM-bound one.

#include "hooke/io/generators.hpp"
#include "hooke/scene/scene.hpp"
#include "hooke/simulation/simulation.hpp"

#include <Ifpack2_Factory.hpp>
#include <Kokkos_Timer.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace hooke;

struct Options {
  int nodes[3] = {20, 20, 20};
  int repeats = 10;
  int steps = 2;
  double streamMegabytes = 256;  ///< per array and rank: far beyond any cache
  double dtFactor = 10;          ///< the steps' dt over the explicit limit
  std::string linearSolver;      ///< a Stratimikos XML file; empty: Hooke's default
  bool preconditioners = false;  ///< also time the Ifpack2 preconditioners' phases
};

// The lattice: axis links of stiffness 300, face diagonals of 150, nodes of mass 0.001. An
// interior node has 6 + 12 links, and Gershgorin bounds the largest eigenvalue of M^-1 K by
// 2 sum k / m, hence the explicit limit dt_explicit = 2 / omega_max (as bench/performance.py).
constexpr double kStiffness = 300, kDiagonalStiffness = 150, kNodeMass = 0.001;
const double kExplicitTimeStep =
    2 / std::sqrt(2 * (6 * kStiffness + 12 * kDiagonalStiffness) / kNodeMass);

Options parse(int argc, char* argv[]) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&] {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--nodes") {
      for (int& n : o.nodes) n = std::stoi(next());
    } else if (arg == "--repeats") {
      o.repeats = std::stoi(next());
    } else if (arg == "--steps") {
      o.steps = std::stoi(next());
    } else if (arg == "--stream-mb") {
      o.streamMegabytes = std::stod(next());
    } else if (arg == "--dt-factor") {
      o.dtFactor = std::stod(next());
    } else if (arg == "--linear-solver") {
      o.linearSolver = next();
    } else if (arg == "--preconditioners") {
      o.preconditioners = true;
    } else {
      throw std::runtime_error("unknown argument " + arg);
    }
  }
  return o;
}

/// The median over `repeats` runs of `kernel`, each timed between barriers so that the slowest
/// rank decides.
double median(const Teuchos::Comm<int>& comm, int repeats, const std::function<void()>& kernel) {
  kernel();  // first touch, caches, lazy set-up
  std::vector<double> times;
  for (int k = 0; k < repeats; ++k) {
    comm.barrier();
    Kokkos::fence();
    Kokkos::Timer timer;
    kernel();
    Kokkos::fence();
    double local = timer.seconds(), slowest = 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 1, &local, &slowest);
    times.push_back(slowest);
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

/// STREAM's triad a = b + s c on every rank at once: the machine's bytes per second.
double triadBandwidth(const Teuchos::Comm<int>& comm, const Options& o) {
  const size_t n = static_cast<size_t>(o.streamMegabytes * 1e6 / 8);
  Kokkos::View<double*, DeviceType> a("stream::a", n), b("stream::b", n), c("stream::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const double s = 3.0;
  const double t = median(comm, o.repeats, [&] {
    Kokkos::parallel_for(
        "stream::triad", Kokkos::RangePolicy<ExecutionSpace>(0, n),
        KOKKOS_LAMBDA(const size_t i) { a(i) = b(i) + s * c(i); });
  });
  return 24.0 * n * comm.getSize() / t;
}

Scene lattice(const Options& o, const std::string& directory) {
  auto generator = Teuchos::rcp(new Teuchos::ParameterList("Generator"));
  generator->set("Type", "Lattice");
  generator->set("Nodes X", o.nodes[0]).set("Nodes Y", o.nodes[1]).set("Nodes Z", o.nodes[2]);
  generator->set("Spacing", 0.02).set("Stiffness", kStiffness);
  generator->set("Diagonal Stiffness", kDiagonalStiffness).set("Position Jitter", 0.05);
  generator->validateParametersAndSetDefaults(*io::validGeneratorParameters());
  Network network = io::generateNetwork(*generator);
  // The generator gives unit masses (a scene's Node Mass replaces them when it is read).
  network.masses.assign(network.masses.size(), kNodeMass);
  auto params = Teuchos::rcp(new Teuchos::ParameterList("Hooke"));
  params->sublist("Time Integration").set("Time Step", o.dtFactor * kExplicitTimeStep);
  params->sublist("Time Integration").set("Number of Steps", o.steps);
  if (!o.linearSolver.empty())
    params->set("Linear Solver", *Teuchos::getParametersFromXmlFile(o.linearSolver));
  params->sublist("Output").set("Directory", directory).set("VTK Every", 0);
  params->sublist("Output").set("Progress Every", -1);
  return makeScene(std::move(network), params);
}

}  // namespace

int main(int argc, char* argv[]) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const Options o = parse(argc, argv);
  std::map<std::string, double> out;

  out["stream_triad_bytes_per_second"] = triadBandwidth(*comm, o);

  long long pid = ::getpid();  // rank 0's: one scratch folder for the run
  Teuchos::broadcast(*comm, 0, &pid);
  const std::string directory = "/tmp/hooke-perf-" + std::to_string(pid);
  Kokkos::Timer setup;
  const Scene scene = lattice(o, directory);
  Simulation simulation(scene, comm);
  out["setup_seconds"] = setup.seconds();
  const auto& info = simulation.network().info();
  const double nodes = static_cast<double>(info.numNodes);
  const double links = static_cast<double>(info.numLinks);
  out["nodes"] = nodes;
  out["links"] = links;

  // Whole steps: what the user waits for, split as the summary splits it.
  double assembly = 0, linear = 0, total = 0, newton = 0, cg = 0;
  for (int s = 0; s < o.steps; ++s) {
    const auto record = simulation.step();
    assembly += record.newton.assemblySeconds;
    linear += record.newton.linearSolveSeconds;
    total += record.seconds;
    newton += record.newton.iterations();
    for (int it : record.newton.linearIterations) cg += it;
  }
  out["step_seconds"] = total / o.steps;
  out["step_assembly_seconds"] = assembly / o.steps;
  out["step_linear_solve_seconds"] = linear / o.steps;
  out["newton_per_step"] = newton / o.steps;
  out["cg_per_newton"] = cg / std::max(1.0, newton);

  const StepProblem& problem = simulation.problem();
  const auto J = problem.createMatrix();
  const Vector& x = *simulation.state().positions;
  Vector r(x.getMap()), p(x.getMap()), q(x.getMap()), y(x.getMap());
  out["assembly_seconds"] = median(*comm, o.repeats, [&] { problem.evaluate(x, &r, J.get()); });
  out["zz_fill_seconds"] = median(*comm, o.repeats, [&] {
    J->resumeFill();
    J->fillComplete();
  });
  out["zz_zero_seconds"] = median(*comm, o.repeats, [&] {
    J->resumeFill();
    J->setAllToScalar(0.0);
    J->fillComplete();
  });
  out["residual_seconds"] = median(*comm, o.repeats, [&] { problem.evaluate(x, &r, nullptr); });
  out["spmv_seconds"] = median(*comm, o.repeats, [&] { J->apply(x, y); });
  // One CG iteration as Belos does it, without a preconditioner.
  r.randomize();
  Tpetra::deep_copy(p, r);
  double rr = r.dot(r);
  out["cg_iteration_seconds"] = median(*comm, o.repeats, [&] {
    J->apply(p, q);
    const double alpha = rr / p.dot(q);
    y.update(alpha, p, 1.0);
    r.update(-alpha, q, 1.0);
    const double next = r.dot(r);
    p.update(1.0, r, next / rr);
    rr = next;
  });

  double nnz = J->getGlobalNumEntries(), rows = J->getGlobalNumRows();
  double columns = 0, localColumns = J->getColMap()->getNodeNumElements();
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 1, &localColumns, &columns);
  out["matrix_entries"] = nnz;
  out["matrix_rows"] = rows;
  // The least each kernel must move: values and column indices, row offsets, the input vector
  // over the column map and the output over the rows.
  out["spmv_bytes"] = nnz * (8 + 4) + rows * 8 + columns * 8 + rows * 8;
  // CG adds p.q (2 reads), two updates (2 reads + 1 write each), r.r (1 read), p = r + b p.
  out["cg_iteration_bytes"] = out["spmv_bytes"] + rows * 8 * (2 + 3 + 3 + 1 + 3);
  // Assembly writes every value once and reads per link its two ends (indices and 2 x 3
  // coordinates), stiffness, rest length and the 4 block offsets; positions are read and the
  // residual written once more per dof.
  out["assembly_bytes"] = nnz * 8 + links * (2 * 4 + 2 * 24 + 8 + 8 + 4 * 8) + rows * 16;

  // name, Ifpack2 type, relaxation type (two-stage SGS replaces the sequential triangular
  // sweeps by Jacobi inner sweeps, so that threads can share it)
  std::vector<std::array<std::string, 3>> preconditioners;
  if (o.preconditioners)
    preconditioners = {{"sgs", "RELAXATION", "Symmetric Gauss-Seidel"},
                       {"two_stage_sgs", "RELAXATION", "Two-stage Symmetric Gauss-Seidel"},
                       {"chebyshev", "CHEBYSHEV", ""},
                       {"riluk", "RILUK", ""}};
  for (const auto& [name, type, relaxation] : preconditioners) {
    Teuchos::RCP<const Tpetra::RowMatrix<Scalar, LocalOrdinal, GlobalOrdinal, NodeType>> A = J;
    auto prec = Ifpack2::Factory::create(type, A);
    Teuchos::ParameterList list;
    if (!relaxation.empty()) list.set("relaxation: type", relaxation);
    prec->setParameters(list);
    out[name + "_initialize_seconds"] = median(*comm, o.repeats, [&] { prec->initialize(); });
    out[name + "_compute_seconds"] = median(*comm, o.repeats, [&] { prec->compute(); });
    out[name + "_apply_seconds"] = median(*comm, o.repeats, [&] { prec->apply(r, q); });
  }

  out["ranks"] = comm->getSize();
  out["threads"] = ExecutionSpace::concurrency();
  if (comm->getRank() == 0) {
    std::filesystem::remove_all(directory);
    std::printf("{\"execution_space\": \"%s\"", ExecutionSpace::name());
    for (const auto& [key, value] : out) std::printf(", \"%s\": %.9g", key.c_str(), value);
    std::printf("}\n");
  }
  return 0;
}
