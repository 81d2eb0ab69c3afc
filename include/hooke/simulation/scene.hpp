#pragma once
// A scene as a simulation takes it: the validated parameter list of one run and the network it
// describes (scene/scene.hpp reads one from a file or builds one from code).

#include "hooke/network/network_block.hpp"

#include <Teuchos_ParameterList.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hooke {

struct Scene {
  std::string path;                             ///< the scene file (XML or YAML)
  std::string directory;                        ///< its folder: data files are found relative to it
  Teuchos::RCP<Teuchos::ParameterList> params;  ///< validated, every default filled in
  /// Where `Linear Solver` was written, for its messages: a --linear-solver file, or `path`.
  std::string linearSolverPath;
  /// True when the scene names no linear solver (no `Linear Solver` list, file or key): Hooke
  /// then chooses its preconditioner for the step (solvers/linear_solver.hpp's
  /// chooseLinearSolver) in place of the default list `params` holds.
  bool defaultLinearSolver = false;
  /// The whole network on rank 0, when a program builds it (makeScene); empty on the
  /// other ranks, which are sent their blocks when a simulation is built
  /// (problem/discretize.hpp). Empty on every rank when `block` is set.
  Network network;
  /// This rank's block of the network a scene file describes (a generator, IBAMR structures'
  /// files, meshes: scene/structures.hpp's readsInBlocks), so that no rank holds the whole.
  std::optional<NetworkBlock> block;
  /// Every file the run reads (the XML, its data and effect files, the solver file), which no
  /// output may overwrite.
  std::vector<std::string> inputs;
  std::string commandLine;  ///< SceneOptions::commandLine
  /// What the input holds that is allowed but often a mistake (repeated springs), on rank 0.
  std::vector<std::string> warnings;
};

}  // namespace hooke
