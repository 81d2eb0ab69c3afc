#include "hooke/effects/registry.hpp"

#include "hooke/core/error.hpp"
#include "hooke/effects/beams.hpp"
#include "hooke/effects/dashpots.hpp"
#include "hooke/effects/gravity.hpp"
#include "hooke/effects/ground.hpp"
#include "hooke/effects/pinned_nodes.hpp"
#include "hooke/effects/point_loads.hpp"
#include "hooke/effects/springs.hpp"
#include "hooke/effects/target_points.hpp"
#include "hooke/io/input_file.hpp"

namespace hooke {

std::array<double, 3> threeVector(const EffectInput& context, const std::string& key) {
  const auto& values = context.params.get<Teuchos::Array<double>>(key);
  if (values.size() != 3)
    throw InputError(context.origin + "/" + key + ": expected 3 components, got " +
                     std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

std::string effectFile(const EffectInput& context, const std::string& key) {
  const auto file = context.params.get<std::string>(key);
  return file.empty() ? file : io::inputPath(context.directory, file);
}

std::vector<NodeFile> nodeFiles(const EffectInput& input, const std::string& key,
                                const std::string& structureKey) {
  std::vector<NodeFile> files;
  if (const auto own = effectFile(input, key); !own.empty())
    files.push_back({own, 0, input.network.numStructureNodes()});
  for (const auto& structure : input.network.structures)
    if (const auto it = structure.effectFiles.find(structureKey); it != structure.effectFiles.end())
      files.push_back({it->second, structure.firstNode, structure.numNodes});
  return files;
}

io::OwnedRecords ownedRecords(const EffectContext& context, const NodeFile& file,
                              io::RecordReader::Kind kind) {
  const auto owners = [&](const std::vector<std::int64_t>& nodes) {
    std::vector<std::int64_t> global(nodes);
    for (auto& node : global) node += file.firstNode;
    return context.local.owners(global);
  };
  return io::OwnedRecords(file.path, kind, file.numNodes, *context.comm, owners, context.warnings);
}

const EffectRegistry& EffectRegistry::builtIn() {
  static const EffectRegistry registry = [] {
    EffectRegistry r;
    r.add(Springs::registration());
    r.add(Gravity::registration());
    r.add(PinnedNodes::registration());
    r.add(PointLoads::registration());
    r.add(Dashpots::registration());
    r.add(TargetPoints::registration());
    r.add(Ground::registration());
    r.add(Beams::registration());
    return r;
  }();
  return registry;
}

void EffectRegistry::add(EffectRegistration registration) {
  entries_.push_back(std::move(registration));
}

const EffectRegistration* EffectRegistry::find(const std::string& name) const {
  for (const auto& entry : entries_)
    if (entry.name == name) return &entry;
  return nullptr;
}

Teuchos::RCP<const Teuchos::ParameterList> EffectRegistry::validParameters() const {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Effects"));
  for (const auto& entry : entries_)
    valid->sublist(entry.name, false, entry.doc).setParameters(*entry.validParameters());
  return valid;
}

std::vector<PlannedEffect> EffectRegistry::plan(const Teuchos::ParameterList& effects,
                                                const NetworkInfo& network,
                                                Teuchos::RCP<const Comm> comm,
                                                const std::string& directory,
                                                const std::string& scenePath,
                                                std::vector<std::string>* warnings) const {
  std::vector<PlannedEffect> planned;
  const auto add = [&](const std::string& name, const Teuchos::ParameterList& params) {
    const auto* entry = find(name);
    if (!entry) throw std::logic_error("hooke: effect '" + name + "' is not registered");
    PlannedEffect effect{entry, &params, scenePath + ": Scene/Effects/" + name, Stencil()};
    if (entry->stencil)
      effect.stencil =
          entry->stencil(EffectInput{network, params, directory, effect.origin, comm, warnings});
    planned.push_back(std::move(effect));
  };
  static const Teuchos::ParameterList none;
  if (network.numLinks > 0)
    add("Springs", effects.isSublist("Springs") ? effects.sublist("Springs") : none);
  for (auto it = effects.begin(); it != effects.end(); ++it)
    if (effects.name(it) != "Springs") add(effects.name(it), effects.sublist(effects.name(it)));
  return planned;
}

std::vector<std::unique_ptr<Effect>> EffectRegistry::build(const std::vector<PlannedEffect>& plan,
                                                           const DistributedNetwork& local,
                                                           const NetworkValues& values,
                                                           const JacobianGraph& graph,
                                                           const std::string& directory,
                                                           std::vector<std::string>* warnings) {
  std::vector<std::unique_ptr<Effect>> built;
  static const DistributedNetwork::LocalStencil none;
  // The network holds one local stencil per effect that declared one, in the plan's order.
  size_t stencil = 0;
  for (const auto& effect : plan) {
    const bool declared = effect.stencil.arity > 0;
    built.push_back(effect.registration->make(EffectContext{
        {local.info(), *effect.params, directory, effect.origin, local.comm(), warnings},
        local,
        values,
        graph,
        effect.stencil,
        declared ? local.stencils().at(stencil++) : none}));
  }
  return built;
}

}  // namespace hooke
