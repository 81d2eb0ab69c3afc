#pragma once
// Effects by name. The scene's `Scene/Effects` sublist decides what exists: each sublist it
// holds names a registered effect and gives its parameters; an effect it does not name is never
// constructed. Springs are the effect behind the network's links and exist whenever there are
// links (their sublist, `Effects/Springs`, is optional).

#include "hooke/core/collective.hpp"
#include "hooke/effects/effect.hpp"
#include "hooke/network/distribution.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hooke {

/// What an effect's factory may use.
struct EffectContext {
  const Network& global;
  const DistributedNetwork& local;
  const Teuchos::ParameterList& params;  ///< its validated sublist of Scene/Effects
  std::string directory;                 ///< the scene's folder: effect files are relative to it
  std::string origin;                    ///< "scene.xml: Scene/Effects/<name>", for messages
};

/// A 3-component Array(double) parameter; throws InputError naming the key otherwise.
std::array<double, 3> threeVector(const EffectContext& context, const std::string& key);

/// The scene-relative path of a file parameter, or "" when it is empty.
std::string effectFile(const EffectContext& context, const std::string& key);

/// Rank 0 runs `read`, which reads an effect's file into `vectors`; every rank then holds them
/// (the other ranks may not see the scene's folder), or raises rank 0's error.
template <class Read, class... Vectors>
void readOnRoot(const EffectContext& context, Read&& read, Vectors&... vectors) {
  const auto& comm = *context.local.comm();
  onRootOrThrow(comm, std::forward<Read>(read));
  (broadcastVector(comm, vectors), ...);
}

struct EffectRegistration {
  std::string name;
  std::string doc;
  std::function<Teuchos::RCP<const Teuchos::ParameterList>()> validParameters;
  std::function<std::unique_ptr<Effect>(const EffectContext&)> make;
};

class EffectRegistry {
 public:
  /// Every effect Hooke ships, one line each (effects/registry.cpp).
  static const EffectRegistry& builtIn();

  void add(EffectRegistration registration);
  const EffectRegistration* find(const std::string& name) const;

  /// The `Scene/Effects` sublist: one documented, validated sublist per effect.
  Teuchos::RCP<const Teuchos::ParameterList> validParameters() const;

  /// Springs when the network has links, then each effect `effects` names, in its order.
  std::vector<std::unique_ptr<Effect>> build(const Teuchos::ParameterList& effects,
                                             const Network& global, const DistributedNetwork& local,
                                             const std::string& directory,
                                             const std::string& scenePath) const;

 private:
  std::vector<EffectRegistration> entries_;
};

}  // namespace hooke
