// The Python module (import hooke): scenes from files or numpy arrays, simulations stepped or
// run, their state read back as numpy arrays. hooke/__init__.py is the module users import;
// this is its compiled part, _hooke.
//
// Kokkos and Tpetra (and MPI, unless mpi4py started it) are initialised at import and
// finalised at exit, after every simulation has been closed (__init__.py keeps them in a weak
// set for that).

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/core/hash.hpp"
#include "hooke/core/mpi_start.hpp"
#include "hooke/scene/scene.hpp"
#include "hooke/scene/scene_parameters.hpp"
#include "hooke/simulation/simulation.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

using Teuchos::ParameterList;

/// numbers.Integral and numbers.Real: Python's and numpy's integers and floats alike.
bool isIntegral(const py::handle& value) {
  static const py::object integral = py::module_::import("numbers").attr("Integral");
  return !py::isinstance<py::bool_>(value) && py::isinstance(value, integral);
}
bool isReal(const py::handle& value) {
  static const py::object real = py::module_::import("numbers").attr("Real");
  return !py::isinstance<py::bool_>(value) && py::isinstance(value, real);
}

/// `value` as a C++ T, or an InputError naming the parameter (an int beyond int's range).
template <class T>
T castParameter(const py::handle& value, const std::string& key) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw hooke::InputError("parameters: '" + key +
                            "' is out of range: " + std::string(py::str(value)).substr(0, 80));
  }
}

/// A Python value as a parameter: bool, an integer, a real number, str, a sequence of numbers
/// (integers only: an Array(int), else an Array(double)) or a dict (a sublist).
void setParameter(ParameterList& list, const std::string& name, const py::handle& value,
                  const std::string& path) {
  const std::string key = path + name;
  if (py::isinstance<py::dict>(value)) {
    auto& sublist = list.sublist(name);
    for (const auto& [child, item] : value.cast<py::dict>())
      setParameter(sublist, py::str(child), item, key + "/");
  } else if (py::isinstance<py::bool_>(value) ||
             py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
    list.set(name, value.cast<bool>());
  } else if (isIntegral(value)) {
    list.set(name, castParameter<int>(value, key));
  } else if (isReal(value)) {
    list.set(name, castParameter<double>(value, key));
  } else if (py::isinstance<py::str>(value)) {
    list.set(name, castParameter<std::string>(value, key));
  } else if (py::isinstance<py::sequence>(value) || py::isinstance<py::array>(value)) {
    const py::list items(py::reinterpret_borrow<py::object>(value));
    bool integers = true;
    for (const auto& item : items) {
      if (!isReal(item))
        throw hooke::InputError("parameters: '" + key + "' must be a list of numbers, not of " +
                                std::string(py::str(item.get_type().attr("__name__"))));
      integers = integers && isIntegral(item);
    }
    if (integers) {
      Teuchos::Array<int> array;
      for (const auto& item : items) array.push_back(castParameter<int>(item, key));
      list.set(name, array);
    } else {
      Teuchos::Array<double> array;
      for (const auto& item : items) array.push_back(castParameter<double>(item, key));
      list.set(name, array);
    }
  } else {
    throw hooke::InputError("parameters: '" + key + "' has a type Hooke cannot read: " +
                            std::string(py::str(value.get_type().attr("__name__"))));
  }
}

Teuchos::RCP<ParameterList> parameterList(const py::handle& parameters) {
  if (!py::isinstance<py::dict>(parameters))
    throw hooke::InputError("parameters: expected a dict of the scene's lists, not a " +
                            std::string(py::str(parameters.get_type().attr("__name__"))));
  auto list = Teuchos::rcp(new ParameterList);
  for (const auto& [key, value] : parameters.cast<py::dict>())
    setParameter(*list, py::str(key), value, "");
  return list;
}

/// A parameter list as Python values, as summary.json writes it.
py::dict asDict(const ParameterList& list) {
  py::dict dict;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const auto& entry = list.entry(it);
    if (entry.isList())
      dict[name.c_str()] = asDict(list.sublist(name));
    else if (entry.isType<bool>())
      dict[name.c_str()] = list.get<bool>(name);
    else if (entry.isType<int>())
      dict[name.c_str()] = list.get<int>(name);
    else if (entry.isType<double>())
      dict[name.c_str()] = list.get<double>(name);
    else if (entry.isType<std::string>())
      dict[name.c_str()] = list.get<std::string>(name);
    else if (entry.isType<Teuchos::Array<int>>())
      dict[name.c_str()] = list.get<Teuchos::Array<int>>(name).toVector();
    else if (entry.isType<Teuchos::Array<double>>())
      dict[name.c_str()] = list.get<Teuchos::Array<double>>(name).toVector();
    // Objects the solvers keep in their lists (streams, factories) are not parameters.
  }
  return dict;
}

/// `array` as a numpy array of numbers: integers (`integers`), or integers or reals, and never
/// booleans, complex numbers, text or objects, which numpy would cast without a word.
py::array numbers(const py::handle& array, bool integers, const char* what) {
  const auto a = py::array::ensure(array);
  const char kind = a ? a.dtype().kind() : '?';
  const std::string allowed = integers ? "iu" : "iuf";
  if (!a || allowed.find(kind) == std::string::npos)
    throw hooke::InputError(std::string(what) + ": expected an array of " +
                            (integers ? "integers" : "numbers") +
                            (a ? ", not of dtype " + std::string(py::str(a.dtype())) : ""));
  return a;
}

/// `array` as a C-contiguous float64 array of `rows` x `columns` (columns 0: one dimension).
std::vector<double> doubles(const py::handle& array, py::ssize_t rows, py::ssize_t columns,
                            const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      numbers(array, false, what));
  const bool matrix = columns > 0;
  if (a.ndim() != (matrix ? 2 : 1) || a.shape(0) != rows || (matrix && a.shape(1) != columns))
    throw hooke::InputError(std::string(what) + ": expected shape (" + std::to_string(rows) +
                            (matrix ? ", " + std::to_string(columns) : std::string(",")) + ")");
  return std::vector<double>(a.data(), a.data() + a.size());
}

/// A scene's simulation, and the scene's parameters, which parameters() shows: the simulation
/// takes the scene's network (rank 0's whole, or each rank's block), let go once it is sent.
class PySimulation {
 public:
  explicit PySimulation(hooke::Scene scene)
      : comm_(Teuchos::DefaultComm<int>::getComm()),
        scene_(std::make_unique<hooke::Scene>(std::move(scene))),
        simulation_(std::make_unique<hooke::Simulation>(std::move(*scene_), comm_)) {}

  py::dict run() {
    const auto& summary = live().run();
    py::dict result;
    result["status"] = summary.status;
    result["failure"] = summary.failure;
    result["warnings"] = summary.warnings;
    result["input_warnings"] = summary.inputWarnings;
    result["steps"] = summary.totals.steps;
    result["newton_iterations"] = summary.totals.newton;
    result["linear_iterations"] = summary.totals.linear;
    result["nodes"] = summary.nodes;
    result["links"] = summary.links;
    result["ranks"] = summary.ranks;
    result["method"] = summary.method;
    result["time"] = live().state().time;
    return result;
  }

  py::dict step() {
    const hooke::StepRecord record = live().step();
    // A run stops at a step that failed; so does a loop over step().
    if (!record.newton.converged)
      throw hooke::SolverError("step " + std::to_string(record.step) +
                               " (t = " + std::to_string(record.time) + ") did not converge" +
                               (record.newton.failure.empty() ? "" : ": " + record.newton.failure));
    py::dict result;
    result["step"] = record.step;
    result["time"] = record.time;
    result["dt"] = record.dt;
    result["converged"] = record.newton.converged;
    result["newton_iterations"] = record.newton.iterations();
    result["linear_iterations"] = record.newton.linearIterations;
    result["residual_norms"] = record.newton.residualNorms;
    result["rejected_solves"] = record.rejected;
    result["substeps"] = record.substeps;
    const auto& inv = record.invariants;
    result["momentum"] = std::vector<double>(inv.momentum.begin(), inv.momentum.end());
    result["kinetic_energy"] = inv.kinetic;
    result["potential_energy"] = inv.potential;
    return result;
  }

  /// Every node's positions (velocities), (nodes, 3), in the scene's node order, on every rank.
  py::array_t<double> positions() { return gathered(*live().state().positions); }
  py::array_t<double> velocities() { return gathered(*live().state().velocities); }
  double time() { return live().state().time; }
  long stepCount() { return live().state().step; }
  py::dict parameters() { return asDict(*scene_->params); }
  void restart(const std::string& file) { live().restart(file); }
  void checkpoint() { live().checkpoint(); }

  /// Frees the simulation (and its Kokkos memory) before Kokkos is finalised.
  void close() {
    simulation_.reset();
    gather_.reset();
  }

 private:
  hooke::Simulation& live() {
    if (!simulation_) throw std::runtime_error("this simulation was closed");
    return *simulation_;
  }

  py::array_t<double> gathered(const hooke::Vector& v) {
    // Every rank gets every node: the dofs imported onto a map each rank holds whole.
    if (!gather_) {
      const auto all = Teuchos::rcp(
          new hooke::Map(v.getMap()->getGlobalNumElements(), 0, comm_, Tpetra::LocallyReplicated));
      gather_ = std::make_unique<Gather>(Gather{Teuchos::rcp(new hooke::Import(v.getMap(), all)),
                                                Teuchos::rcp(new hooke::Vector(all))});
    }
    gather_->whole->doImport(v, *gather_->import, Tpetra::INSERT);
    const auto values = gather_->whole->getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto n = static_cast<py::ssize_t>(values.extent(0) / 3);
    py::array_t<double> result({n, py::ssize_t(3)});
    auto out = result.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < n; ++k)
      for (py::ssize_t c = 0; c < 3; ++c) out(k, c) = values(3 * k + c, 0);
    return result;
  }

  struct Gather {
    Teuchos::RCP<hooke::Import> import;
    Teuchos::RCP<hooke::Vector> whole;
  };
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  std::unique_ptr<hooke::Scene> scene_;
  std::unique_ptr<hooke::Simulation> simulation_;
  std::unique_ptr<Gather> gather_;
};

PySimulation fromFile(const std::string& path, const std::vector<std::string>& overrides,
                      const std::string& outputDirectory, const std::string& linearSolverFile) {
  hooke::SceneOptions options;
  options.overrides = overrides;
  options.outputDirectory = outputDirectory;
  options.linearSolverFile = linearSolverFile;
  options.commandLine = "python: hooke.load('" + path + "')";
  return PySimulation(hooke::loadScene(path, options, *Teuchos::DefaultComm<int>::getComm()));
}

/// A 64-bit FNV-1a hash of `values`' bytes, to compare what the ranks were given.
template <class T>
std::uint64_t hashOf(const std::vector<T>& values, std::uint64_t hash) {
  return hooke::fnv1a(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T),
                      hash);
}

/// Every key of `list` with its type and value, sublists nested: what a run reads of it, without
/// the used flags (which differ between ranks) that its XML carries.
void printValues(const Teuchos::ParameterList& list, std::ostream& out) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const auto& entry = list.entry(it);
    out << list.name(it) << ':';
    if (entry.isList()) {
      out << '{';
      printValues(Teuchos::getValue<Teuchos::ParameterList>(entry), out);
      out << '}';
    } else {
      out << entry.getAny(false).typeName() << '=';
      entry.getAny(false).print(out);
    }
    out << ';';
  }
}

PySimulation fromArrays(const py::handle& positions, const py::handle& links,
                        const py::handle& stiffness, const py::handle& restLengths,
                        const py::handle& masses, const py::handle& velocities,
                        const py::handle& parameters) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  hooke::Scene scene;
  // A rank alone refusing its input would leave the others waiting in the solver's set-up.
  hooke::everyRankOrThrow(*comm, [&] {
    const auto x = numbers(positions, false, "positions");
    if (x.ndim() != 2 || x.shape(1) != 3)
      throw hooke::InputError("positions: expected an array of shape (nodes, 3)");
    const auto n = x.shape(0);
    const auto l = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
        numbers(links, true, "links"));
    if (l.ndim() != 2 || l.shape(1) != 2)
      throw hooke::InputError("links: expected an array of node indices of shape (links, 2)");
    const auto m = l.shape(0);
    hooke::Network network;
    network.positions = doubles(positions, n, 3, "positions");
    network.linkNodes.assign(l.data(), l.data() + l.size());
    network.stiffness = doubles(stiffness, m, 0, "stiffness");
    network.restLength = doubles(restLengths, m, 0, "rest_lengths");
    network.masses = doubles(masses, n, 0, "masses");
    network.velocities = velocities.is_none() ? std::vector<double>(3 * n, 0.0)
                                              : doubles(velocities, n, 3, "velocities");
    scene = hooke::makeScene(std::move(network), parameterList(parameters), true);
  });
  // Every rank must pass the same network and parameters: rank 0's network is the one run, and
  // a parameter one rank alone refuses (or reads otherwise) would leave the others waiting.
  const auto sameOnEveryRank = [&](std::uint64_t hash) {
    const auto local = static_cast<long long>(hash >> 1);
    long long lowest = 0, highest = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, local, Teuchos::outArg(lowest));
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(highest));
    return lowest == highest;
  };
  const auto& net = scene.network;
  std::uint64_t hash = hooke::kFnvOffset;
  hash = hashOf(net.positions, hashOf(net.velocities, hashOf(net.masses, hash)));
  hash = hashOf(net.linkNodes, hashOf(net.stiffness, hashOf(net.restLength, hash)));
  if (!sameOnEveryRank(hash))
    throw hooke::InputError(
        "from_arrays: the ranks passed different networks; every rank must pass the same arrays");
  // Output/Directory excepted: rank 0 alone writes, so a folder of each rank's own (a
  // temporary one) is rank 0's.
  Teuchos::ParameterList compared(*scene.params);
  compared.sublist("Output").remove("Directory", false);
  std::ostringstream values;
  printValues(compared, values);
  const std::string text = values.str();
  if (!sameOnEveryRank(hooke::fnv1a(text.data(), text.size())))
    throw hooke::InputError(
        "from_arrays: the ranks passed different parameters; every rank must pass the same");
  return PySimulation(std::move(scene));
}

}  // namespace

PYBIND11_MODULE(_hooke, m) {
  m.doc() = "Hooke's compiled core; import hooke, not this.";
  py::register_exception<hooke::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<hooke::SolverError>(m, "SolverError", PyExc_RuntimeError);
  py::register_exception<hooke::OutputError>(m, "OutputError", PyExc_OSError);

  m.def("initialize", [] {
    if (Tpetra::isInitialized()) return;
    static int argc = 1;
    static char name[] = "hooke";
    static char* args[] = {name, nullptr};
    static char** argv = args;
    hooke::chooseLocalMpiTransport();  // unless mpi4py started MPI first
    Tpetra::initialize(&argc, &argv);
  });
  m.def("finalize", [] {
    if (Tpetra::isInitialized()) Tpetra::finalize();
  });
  m.def("rank", [] { return Teuchos::DefaultComm<int>::getComm()->getRank(); });
  m.def("ranks", [] { return Teuchos::DefaultComm<int>::getComm()->getSize(); });
  m.def("valid_parameters", [] { return asDict(*hooke::documentedSceneParameters()); });

  py::class_<PySimulation>(m, "Simulation")
      .def("run", &PySimulation::run)
      .def("step", &PySimulation::step)
      .def("positions", &PySimulation::positions)
      .def("velocities", &PySimulation::velocities)
      .def("time", &PySimulation::time)
      .def("step_count", &PySimulation::stepCount)
      .def("parameters", &PySimulation::parameters)
      .def("restart", &PySimulation::restart)
      .def("checkpoint", &PySimulation::checkpoint)
      .def("close", &PySimulation::close);
  m.def("load", &fromFile, py::arg("path"), py::arg("overrides"), py::arg("output_dir"),
        py::arg("linear_solver"));
  m.def("from_arrays", &fromArrays, py::arg("positions"), py::arg("links"), py::arg("stiffness"),
        py::arg("rest_lengths"), py::arg("masses"), py::arg("velocities"), py::arg("parameters"));
}
