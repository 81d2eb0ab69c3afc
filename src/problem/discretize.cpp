#include "hooke/problem/discretize.hpp"

#include "hooke/assembly/jacobian_graph.hpp"
#include "hooke/effects/registry.hpp"
#include "hooke/network/network_part.hpp"
#include "hooke/network/partition.hpp"

namespace hooke {

namespace {

Discretization discretized(NetworkBlock block, const Teuchos::ParameterList& effects,
                           Teuchos::RCP<const Comm> comm, const std::string& directory,
                           const std::string& scenePath, const EffectRegistry& registry,
                           const Teuchos::ParameterList& distribution) {
  Discretization result;
  NetworkInfo info = describe(block, *comm);
  auto plan = registry.plan(effects, info, comm, directory, scenePath, &result.warnings);
  std::vector<const Stencil*> stencils;
  for (const auto& effect : plan)
    if (effect.stencil.arity > 0) stencils.push_back(&effect.stencil);
  {
    // The blocks and their owners are let go once each rank has its part.
    const NodeOwners owners = assignOwners(block, info, distribution, comm);
    for (auto& effect : plan)
      if (effect.stencil.arity > 0)
        effect.stencil = dealStencil(std::move(effect.stencil), block, owners, *comm);
    const NetworkPart part = dealBlocks(std::move(block), owners, *comm);
    NodePartition partition = orderPart(part, info, owners, distribution, comm);
    result.network = std::make_shared<const DistributedNetwork>(part, std::move(info), comm,
                                                                stencils, std::move(partition));
    result.values = localValues(*result.network, part);
  }
  JacobianGraph graph = buildJacobianGraph(*result.network);
  auto built = EffectRegistry::build(plan, *result.network, result.values, graph, directory,
                                     &result.warnings);
  result.problem = Teuchos::rcp(
      new StepProblem(result.network, result.values, std::move(graph), std::move(built)));
  return result;
}

}  // namespace

Discretization discretize(const Network& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath, const EffectRegistry& registry,
                          const Teuchos::ParameterList& distribution) {
  return discretized(scatterBlocks(global, *comm), effects, comm, directory, scenePath, registry,
                     distribution);
}

Discretization discretize(const Network& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution) {
  return discretize(global, effects, std::move(comm), directory, scenePath,
                    EffectRegistry::builtIn(), distribution);
}

Discretization discretize(Network&& global, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution) {
  // Before comm is moved into the call.
  NetworkBlock block = scatterBlocks(std::move(global), *comm);
  return discretized(std::move(block), effects, std::move(comm), directory, scenePath,
                     EffectRegistry::builtIn(), distribution);
}

Discretization discretize(NetworkBlock&& block, const Teuchos::ParameterList& effects,
                          Teuchos::RCP<const Comm> comm, const std::string& directory,
                          const std::string& scenePath,
                          const Teuchos::ParameterList& distribution) {
  return discretized(std::move(block), effects, std::move(comm), directory, scenePath,
                     EffectRegistry::builtIn(), distribution);
}

}  // namespace hooke
