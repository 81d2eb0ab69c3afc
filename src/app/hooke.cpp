// hooke: run a scene.
//
//   hooke [scene.xml] [--set 'Sublist/Key=value']... [--output-dir DIR] [--restart FILE]
//         [--linear-solver FILE] [--print-valid-parameters [--yaml]] [--help] [--version]
//   mpirun -np 2 hooke scene.xml
//
// Exit codes: 0 success; 1 bad input (scene, data file, option); 2 a step failed to converge
// (the last good state and a summary saying why are written); 3 an internal error; 4 an output
// could not be written during the run (full disk; earlier outputs stay whole); 128 + the
// signal (130 SIGINT, 143 SIGTERM) when interrupted (after a checkpoint and the outputs).

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/core/interrupt.hpp"
#include "hooke/core/mpi_start.hpp"
#include "hooke/core/version.hpp"
#include "hooke/io/parameter_text.hpp"
#include "hooke/scene/scene.hpp"
#include "hooke/scene/scene_parameters.hpp"
#include "hooke/simulation/simulation.hpp"

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <vector>

namespace {

constexpr int kInputError = 1, kSolverError = 2, kInternalError = 3, kOutputError = 4;
// The shell's convention for a process ended by a signal.
constexpr int kInterruptedBase = 128;

const char* kUsage = R"(Usage: hooke [scene.xml] [options]

Simulates a network of point masses joined by springs, implicitly in time (backward Euler,
Newton's method, Belos CG + Ifpack2 on Tpetra). Without a scene, runs the default scene
xml-params/default-scene.xml. Outputs go to Output/Directory (default ./hooke-output).

A scene is a Teuchos parameter list in XML (scene.xml) or in YAML (scene.yaml, scene.yml).

Options:
  --set 'Sublist/Key=value'  override one parameter (repeatable), e.g.
                             --set 'Time Integration/Time Step=1e-3'
  --output-dir DIR           write outputs to DIR (Output/Directory)
  --restart FILE             continue from a checkpoint (see the Checkpoint sublist)
  --linear-solver FILE       replace the Linear Solver list by the one in FILE, e.g.
                             xml-params/linear-solver/cg-riluk.xml
  --print-valid-parameters   print every parameter with its default and documentation
                             (XML; with --yaml, as a YAML scene with the documentation as
                             comments)
  --version                  print the version
  --help                     print this message (Kokkos's options: --kokkos-help)

SIGINT (Ctrl-C) or SIGTERM: the current step finishes, then a checkpoint (Checkpoint/File) and
the outputs are written, and hooke prints the command that resumes the run (--restart). A second
signal ends it at once. Under mpirun, give the step time to finish before mpirun kills the ranks:
OMPI_MCA_odls_base_sigkill_timeout=60 (seconds; Open MPI 4, default 1).

Exit codes: 0 success, 1 bad input, 2 a step did not converge, 3 internal error,
4 an output could not be written during the run (a full disk), 130 interrupted by SIGINT, 143 interrupted by SIGTERM (128 + the signal; mpirun itself
exits with 1 when it is the one signalled).
)";

/// The default scene: installed next to the binary, or in the source tree it was built from.
std::string defaultScene(const char* argv0) {
  namespace fs = std::filesystem;
  const fs::path exe = fs::weakly_canonical(fs::path(argv0));
  for (const fs::path& candidate :
       {exe.parent_path().parent_path() / "share/hooke/xml-params/default-scene.xml",
        fs::path(HOOKE_PARAMS_DIR) / "default-scene.xml"})
    if (fs::exists(candidate)) return candidate.string();
  return (fs::path(HOOKE_PARAMS_DIR) / "default-scene.xml").string();
}

/// An argument as a POSIX shell reads it back.
std::string shellQuoted(const std::string& arg) {
  const char* plain = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./=:,+-@%";
  if (!arg.empty() && arg.find_first_not_of(plain) == std::string::npos) return arg;
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// This run's command line with --restart `checkpoint` in place of any --restart it had.
std::string resumeCommand(int argc, char* argv[], const std::string& checkpoint, int ranks) {
  std::string command = ranks > 1 ? "mpirun -np " + std::to_string(ranks) + " " : "";
  command += shellQuoted(argv[0]);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--restart") == 0) {
      ++i;
      continue;
    }
    command += " " + shellQuoted(argv[i]);
  }
  return command + " --restart " + shellQuoted(checkpoint);
}

/// A message cut to a length a terminal can show: input can be made to echo megabytes.
std::string bounded(const std::string& message) {
  constexpr std::size_t kMax = 2000;
  if (message.size() <= kMax) return message;
  return message.substr(0, kMax) + "... (" + std::to_string(message.size() - kMax) +
         " more characters)";
}

/// The value of an option that needs one; an empty value (an unset shell variable) is an error.
std::string optionValue(int argc, char* argv[], int& i) {
  const std::string option = argv[i];
  if (i + 1 >= argc) throw hooke::InputError(option + " needs a value");
  const std::string value = argv[++i];
  if (value.empty()) throw hooke::InputError(option + " was given an empty value");
  return value;
}

/// Runs hooke; returns its exit code, with what it has to say of a failure in `message`.
int runHooke(int argc, char* argv[], bool help, const Teuchos::Comm<int>& comm,
             std::string& message) {
  const bool root = comm.getRank() == 0;
  std::string scenePath, restartFile;
  bool sceneGiven = false, printValid = false, yaml = false;
  hooke::SceneOptions options;
  if (help) {
    if (root) std::cout << kUsage;
    return 0;
  }
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--version") {
        if (root)
          std::cout << "hooke " << hooke::version() << " (" << hooke::gitRevision() << ")\n";
        return 0;
      } else if (arg == "--print-valid-parameters") {
        printValid = true;
      } else if (arg == "--yaml") {
        yaml = true;
      } else if (arg == "--set") {
        options.overrides.push_back(optionValue(argc, argv, i));
      } else if (arg == "--output-dir") {
        options.outputDirectory = optionValue(argc, argv, i);
      } else if (arg == "--restart") {
        restartFile = optionValue(argc, argv, i);
      } else if (arg == "--linear-solver") {
        options.linearSolverFile = optionValue(argc, argv, i);
      } else if (arg.size() > 1 && arg[0] == '-') {
        throw hooke::InputError("unknown option '" + arg +
                                "' (see hooke --help; a scene whose name starts with '-': ./" +
                                arg + ")");
      } else if (!sceneGiven) {
        if (arg.empty()) throw hooke::InputError("the scene was given as an empty path");
        scenePath = arg;
        sceneGiven = true;
      } else {
        throw hooke::InputError("more than one scene given: '" + scenePath + "' and '" + arg + "'");
      }
    }
    if (yaml && !printValid) throw hooke::InputError("--yaml goes with --print-valid-parameters");
    if (printValid) {
      if (root) {
        const auto valid = hooke::documentedSceneParameters();
        if (yaml)
          hooke::io::writeYaml(*valid, std::cout);
        else
          Teuchos::writeParameterListToXmlOStream(*valid, std::cout);
      }
      return 0;
    }
    if (!sceneGiven) scenePath = defaultScene(argv[0]);
    for (int i = 0; i < argc; ++i) options.commandLine += (i ? " " : "") + shellQuoted(argv[i]);

    hooke::Scene scene = hooke::loadScene(scenePath, options, comm);
    const auto directory = scene.params->sublist("Output").get<std::string>("Directory");
    // The network (rank 0's whole, or each rank's block) goes once each rank holds its part.
    hooke::Simulation simulation(std::move(scene), Teuchos::rcpFromRef(comm));
    if (!restartFile.empty()) simulation.restart(restartFile);
    const auto& summary = simulation.run();
    if (root) {
      for (const auto& warning : summary.warnings)
        std::cout << "hooke: warning: " << warning << '\n';
      std::cout << "hooke: " << summary.totals.steps << " steps of " << summary.nodes
                << " nodes on " << summary.ranks << " rank(s): " << summary.totals.newton
                << " Newton and " << summary.totals.linear << " linear iterations";
      if (!summary.warnings.empty())
        std::cout << "; " << summary.warnings.size() << " warning(s), listed above and in "
                  << "summary.json";
      std::cout << "; outputs in " << directory << '\n';
    }
    return 0;
  } catch (const hooke::InputError& e) {
    message = "hooke: error: " + bounded(e.what()) + '\n';
    return kInputError;
  } catch (const hooke::SolverError& e) {
    message = "hooke: step failed: " + bounded(e.what()) + '\n';
    return kSolverError;
  } catch (const hooke::OutputError& e) {
    message = "hooke: output failed: " + bounded(e.what()) + '\n';
    return kOutputError;
  } catch (const hooke::Interrupted& e) {
    message = "hooke: " + bounded(e.what()) + "; checkpoint written to " + e.checkpoint() +
              "\nhooke: resume with: " + resumeCommand(argc, argv, e.checkpoint(), comm.getSize()) +
              '\n';
    return kInterruptedBase + e.signal();
  } catch (const hooke::RankError& e) {
    message = "hooke: internal error on rank " + std::to_string(e.rank()) + ": " +
              bounded(e.what()) + '\n';
    return kInternalError;
  } catch (const std::bad_alloc&) {
    message = "hooke: out of memory on rank " + std::to_string(comm.getRank()) + '\n';
    return kInternalError;
  } catch (const std::exception& e) {
    message = "hooke: internal error on rank " + std::to_string(comm.getRank()) + ": " +
              bounded(e.what()) + '\n';
    return kInternalError;
  } catch (const char* e) {
    message = "hooke: internal error on rank " + std::to_string(comm.getRank()) + ": " +
              bounded(e) + '\n';
    return kInternalError;
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  // Kokkos answers --help with its own options; Hooke's come first (Kokkos's: --kokkos-help).
  bool help = false, kokkosHelp = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    kokkosHelp = kokkosHelp || std::strcmp(argv[i], "--kokkos-help") == 0;
    const bool isHelp = std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0;
    help = help || isHelp;
    if (!isHelp) args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  char** kept = args.data();
  hooke::chooseLocalMpiTransport();
  Tpetra::ScopeGuard tpetra(&count, &kept);
  // Destroyed before the guard finalizes MPI.
  hooke::ExitAgreement exitTogether;
  if (kokkosHelp) return exitTogether.finish(0, "");
  hooke::installInterruptHandlers();
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  std::string message;
  const int code = runHooke(count, kept, help, *comm, message);
  return exitTogether.finish(code, message);
}
