#pragma once
// The recipe that makes a network ready to step, in the one order the pieces allow: the
// effects a scene names declare their stencils; the network is distributed as the links and
// those stencils ask; the Jacobian graph is built from both; the effects are made on them; and
// the step problem over it all.

#include "hooke/network/network_block.hpp"
#include "hooke/problem/step_problem.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hooke {

class EffectRegistry;

/// A network made ready to step. The effects a scene names declare their stencils; the network is
/// distributed as the links and those stencils ask, the Jacobian graph built from both, the
/// effects made on them, and the step problem over it all: the one recipe every caller uses.
struct Discretization {
  std::shared_ptr<const DistributedNetwork> network;  ///< shared with the problem
  Teuchos::RCP<StepProblem> problem;
  /// The initial values of this rank's part: for the run's initial state, then let go.
  NetworkValues values;
  /// What the effects' files hold that is allowed but often a mistake (complete on rank 0).
  std::vector<std::string> warnings;
};

/// Collective. `global`: the whole network on rank 0, which sends each rank its block (the
/// other ranks' is not read: theirs may be empty); `effects`: the scene's validated Scene/Effects
/// sublist; `directory` and `scenePath` locate the
/// effects' files and name them in messages; `distribution`: the scene's Distribution list
/// (empty: its defaults).
Discretization discretize(const Network& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath, const EffectRegistry& registry,
                          const Teuchos::ParameterList& distribution = Teuchos::ParameterList());
Discretization discretize(const Network& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution = Teuchos::ParameterList());
/// The same, letting `global` go as soon as its blocks are sent, before anything else is
/// built: rank 0 then holds no more than its block, as the other ranks do.
Discretization discretize(Network&& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution = Teuchos::ParameterList());
/// The same from this rank's `block` (network/network_block.hpp), each rank's own.
Discretization discretize(NetworkBlock&& block, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution = Teuchos::ParameterList());

}  // namespace hooke
