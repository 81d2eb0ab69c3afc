#include "hooke/scene/scene.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/io/parameter_text.hpp"
#include "hooke/scene/overrides.hpp"
#include "hooke/scene/scene_parameters.hpp"
#include "hooke/scene/structures.hpp"
#include "hooke/scene/validation.hpp"
#include "hooke/solvers/linear_solver.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

namespace hooke {

namespace {

namespace fs = std::filesystem;
using Teuchos::ParameterList;

/// The files `list` names (the keys ending in "File", in every sublist), as the readers find them.
void collectFiles(const ParameterList& list, const std::string& directory,
                  std::vector<std::string>& files) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (list.isSublist(name)) {
      collectFiles(list.sublist(name), directory, files);
    } else if (name.size() >= 4 && name.compare(name.size() - 4, 4, "File") == 0 &&
               list.isType<std::string>(name) && !list.get<std::string>(name).empty()) {
      files.push_back(io::inputPath(directory, list.get<std::string>(name)));
    }
  }
}

/// A planar run holds z: what an effect is given along z alone does nothing, which is worth a
/// word (the default gravity points along z).
std::vector<std::string> planarWarnings(const ParameterList& params) {
  std::vector<std::string> warnings;
  const auto& scene = params.sublist("Scene");
  if (scene.get<int>("Dimension") != 2 || !scene.isSublist("Effects")) return warnings;
  const auto& effects = scene.sublist("Effects");
  if (effects.isSublist("Gravity")) {
    const auto& g = effects.sublist("Gravity").get<Teuchos::Array<double>>("Acceleration");
    if (g.size() == 3 && g[2] != 0)
      warnings.push_back(
          "Scene/Dimension is 2, so z is held: the z component of "
          "Scene/Effects/Gravity/Acceleration (" +
          messageNumber(g[2]) + ") moves nothing; give gravity in the plane, e.g. {0, -9.81, 0}");
  }
  if (effects.isSublist("Ground")) {
    const auto& n = effects.sublist("Ground").get<Teuchos::Array<double>>("Normal");
    if (n.size() == 3 && n[0] == 0 && n[1] == 0)
      warnings.push_back(
          "Scene/Dimension is 2, so z is held: Scene/Effects/Ground/Normal points "
          "along z and the ground stops nothing; give a normal in the plane");
  }
  return warnings;
}

}  // namespace

Scene makeScene(Network network, Teuchos::RCP<Teuchos::ParameterList> params,
                bool integersAsNumbers) {
  Scene scene;
  scene.path = "(scene built in code)";
  scene.directory = ".";
  // The network is given whole: the keys that read, build or change one would be ignored.
  if (params->isSublist("Scene")) {
    const auto& sceneList = params->sublist("Scene");
    for (auto it = sceneList.begin(); it != sceneList.end(); ++it)
      if (sceneList.name(it) != "Effects")
        throw InputError::at(scene.path, 0,
                             "'Scene/" + sceneList.name(it) +
                                 "' describes the network, which is given here (in code, or as "
                                 "arrays): only 'Scene/Effects' applies; leave it out");
  }
  scene.defaultLinearSolver = !params->isSublist("Linear Solver");
  if (scene.defaultLinearSolver) params->set("Linear Solver", *defaultLinearSolverParameters());
  validateScene(*params, *validSceneParameters(), scene.path,
                io::KeyLocator(scene.path, integersAsNumbers));
  network.check(scene.path);
  scene.params = params;
  scene.network = std::move(network);
  return scene;
}

Teuchos::RCP<ParameterList> readSceneParameters(const std::string& text, const std::string& path,
                                                const SceneOptions& options,
                                                const std::string& linearSolverText,
                                                bool* leftToHooke) {
  auto [params, where, rootName] = io::parseParameterText(text, path);
  const auto valid = validSceneParameters();
  // Teuchos reads the one top-level key as the list's name, and its sublists as the scene's.
  if (valid->isSublist(rootName))
    throw InputError::at(path, 1,
                         "the top-level key '" + rootName +
                             "' is taken as the name of the whole list; put the scene's lists "
                             "under one key, as 'Hooke:' with '" +
                             rootName + ":' indented below");

  if (leftToHooke)
    *leftToHooke =
        options.linearSolverFile.empty() && !params->isSublist("Linear Solver") &&
        std::none_of(options.overrides.begin(), options.overrides.end(),
                     [](const std::string& o) { return o.rfind("Linear Solver/", 0) == 0; });
  // Overrides of single solver keys refine the --linear-solver file's list, or Hooke's default
  // list, rather than replace it.
  if (!options.linearSolverFile.empty()) {
    const auto solver = io::parseParameterText(linearSolverText, options.linearSolverFile).params;
    params->set("Linear Solver",
                solver->isSublist("Linear Solver") ? solver->sublist("Linear Solver") : *solver);
  } else if (!params->isSublist("Linear Solver")) {
    params->set("Linear Solver", *defaultLinearSolverParameters());
  }
  applyOverrides(*params, *valid, options.overrides, where);
  if (!options.outputDirectory.empty())
    params->sublist("Output").set("Directory", options.outputDirectory);

  validateScene(*params, *valid, path, where);
  return params;
}

Scene loadScene(const std::string& path, const SceneOptions& options,
                const Teuchos::Comm<int>& comm) {
  Scene scene;
  scene.path = path;
  scene.directory = fs::path(path).parent_path().string();
  if (scene.directory.empty()) scene.directory = ".";

  // Rank 0 reads every input: the other ranks may not see the same folders.
  const auto readOnRoot = [&](const std::string& file) {
    std::vector<char> buffer;
    onRootOrThrow(comm, [&] {
      const std::string text = io::readTextFile(file);
      buffer.assign(text.begin(), text.end());
    });
    broadcastVector(comm, buffer);
    return std::string(buffer.begin(), buffer.end());
  };
  const std::string text = readOnRoot(path);
  const std::string solverText =
      options.linearSolverFile.empty() ? std::string() : readOnRoot(options.linearSolverFile);
  everyRankOrThrow(comm, [&] {
    scene.params = readSceneParameters(text, path, options, solverText, &scene.defaultLinearSolver);
  });
  const auto& params = scene.params;
  scene.warnings = planarWarnings(*params);
  for (auto& warning : unusedPreconditionerLists(params->sublist("Linear Solver")))
    scene.warnings.push_back(std::move(warning));
  printWarnings(comm, scene.warnings);
  scene.commandLine = options.commandLine;
  scene.linearSolverPath = options.linearSolverFile.empty() ? path : options.linearSolverFile;
  scene.inputs = {path};
  if (!options.linearSolverFile.empty()) scene.inputs.push_back(options.linearSolverFile);
  collectFiles(params->sublist("Scene"), scene.directory, scene.inputs);

  // No rank holds the whole network where it can reach the ranks as blocks; else rank 0 alone
  // reads it, and the simulation sends each rank its block.
  const auto& sceneList = params->sublist("Scene");
  const std::size_t before = scene.warnings.size();
  if (readsInBlocks(sceneList))
    scene.block = readBlock(sceneList, scene.directory, path, comm, scene.warnings);
  onRootOrThrow(comm, [&] {
    if (!scene.block) scene.network = readNetwork(sceneList, scene.directory, path, scene.warnings);
    if (!sceneList.isSublist("Generator"))
      noteUnreadStructureFiles(sceneList, scene.directory, scene.inputs, scene.warnings);
  });
  printWarnings(comm, scene.warnings, before);
  return scene;
}

}  // namespace hooke
