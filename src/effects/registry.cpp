#include "hooke/effects/registry.hpp"

#include "hooke/core/error.hpp"
#include "hooke/effects/dashpots.hpp"
#include "hooke/effects/gravity.hpp"
#include "hooke/effects/ground.hpp"
#include "hooke/effects/pinned_nodes.hpp"
#include "hooke/effects/point_loads.hpp"
#include "hooke/effects/springs.hpp"
#include "hooke/effects/target_points.hpp"

#include <filesystem>

namespace hooke {

std::array<double, 3> threeVector(const EffectContext& context, const std::string& key) {
  const auto& values = context.params.get<Teuchos::Array<double>>(key);
  if (values.size() != 3)
    throw InputError(context.origin + "/" + key + ": expected 3 components, got " +
                     std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

std::string effectFile(const EffectContext& context, const std::string& key) {
  const auto file = context.params.get<std::string>(key);
  if (file.empty() || file.front() == '/') return file;
  return (std::filesystem::path(context.directory) / file).lexically_normal().string();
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

std::vector<std::unique_ptr<Effect>> EffectRegistry::build(const Teuchos::ParameterList& effects,
                                                           const Network& global,
                                                           const DistributedNetwork& local,
                                                           const std::string& directory,
                                                           const std::string& scenePath) const {
  std::vector<std::unique_ptr<Effect>> built;
  const auto make = [&](const std::string& name, const Teuchos::ParameterList& params) {
    const auto* entry = find(name);
    if (!entry) throw std::logic_error("hooke: effect '" + name + "' is not registered");
    built.push_back(entry->make(
        EffectContext{global, local, params, directory, scenePath + ": Scene/Effects/" + name}));
  };
  static const Teuchos::ParameterList none;
  if (global.numLinks() > 0)
    make("Springs", effects.isSublist("Springs") ? effects.sublist("Springs") : none);
  for (auto it = effects.begin(); it != effects.end(); ++it)
    if (effects.name(it) != "Springs") make(effects.name(it), effects.sublist(effects.name(it)));
  return built;
}

}  // namespace hooke
