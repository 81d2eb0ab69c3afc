#pragma once
// Reading a scene: its file (XML or YAML) validated, its network read or generated.
//
// The file is read on rank 0 and broadcast; so is the network, so every error is found (and
// reported) once, with the file, the line and the offending value.

#include "hooke/simulation/scene.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace hooke {

/// How a run was asked for, beyond the scene file itself.
struct SceneOptions {
  std::vector<std::string> overrides;  ///< "Sublist/Key=value", applied in order after the file
  std::string outputDirectory;         ///< replaces Output/Directory when not empty
  std::string linearSolverFile;        ///< an XML or YAML file whose list replaces `Linear Solver`
  std::string commandLine;             ///< how hooke was called, for the summary
};

/// A scene from a network built in code and parameters (any subset of the keys; the rest take
/// their defaults); validated exactly as a file would be. Every rank passes the same network.
/// `integersAsNumbers`: an int where a key wants a double is taken for one (as from Python).
Scene makeScene(Network network, Teuchos::RCP<Teuchos::ParameterList> params,
                bool integersAsNumbers = false);

/// The parameters of a scene's text, XML or YAML by `path`'s extension (`path` names it in
/// messages), validated with every default filled in, without reading its data files or building
/// its network. Throws InputError naming the file, the line and the value. `linearSolverText` is
/// the text of options.linearSolverFile (read by the caller, which may be one rank of many).
/// `leftToHooke`, when given, says whether neither the text, a file nor an override named a
/// `Linear Solver` list or key (Scene::defaultLinearSolver).
Teuchos::RCP<Teuchos::ParameterList> readSceneParameters(const std::string& text,
                                                         const std::string& path,
                                                         const SceneOptions& options,
                                                         const std::string& linearSolverText = "",
                                                         bool* leftToHooke = nullptr);

/// Reads, validates and builds a scene; throws InputError naming the file, line and value.
Scene loadScene(const std::string& path, const SceneOptions& options,
                const Teuchos::Comm<int>& comm);

}  // namespace hooke
