#pragma once
// Effects by name. The scene's `Scene/Effects` sublist decides what exists: each sublist it
// holds names a registered effect and gives its parameters; an effect it does not name is never
// constructed. Springs are the effect behind the network's links and exist whenever there are
// links (their sublist, `Effects/Springs`, is optional).
//
// Building takes two phases, because what an effect couples decides how the network is
// distributed: plan() asks each named effect for its stencil (the groups of nodes its terms join,
// beyond the links: network/stencil.hpp), each rank for its share; build() then makes the
// effects on the distributed network and the Jacobian graph those stencils shaped. A new stencil is
// a new effect file with a stencil hook and a registration line, as a new link effect is.

#include "hooke/effects/effect.hpp"
#include "hooke/io/block_files.hpp"
#include "hooke/network/distribution.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hooke {

struct JacobianGraph;

/// What an effect's stencil hook may use: the scene's data, before the network is distributed.
struct EffectInput {
  const NetworkInfo& network;            ///< the whole network's sizes, structures and groups
  const Teuchos::ParameterList& params;  ///< its validated sublist of Scene/Effects
  std::string directory;                 ///< the scene's folder: effect files are relative to it
  std::string origin;                    ///< "scene.xml: Scene/Effects/<name>", for messages
  Teuchos::RCP<const Comm> comm;
  /// Where its files' readers put their warnings (on the rank that reads); may be null.
  std::vector<std::string>* warnings = nullptr;
};

/// What an effect's factory may use: also the distributed network, the graph, and the stencil
/// its hook declared with this rank's part of it (both empty without a hook).
struct EffectContext : EffectInput {
  const DistributedNetwork& local;
  const NetworkValues& values;  ///< the initial values of the rank's part, in local order
  const JacobianGraph& graph;
  const Stencil& stencil;
  const DistributedNetwork::LocalStencil& localStencil;
};

/// A 3-component Array(double) parameter; throws InputError naming the key otherwise.
std::array<double, 3> threeVector(const EffectInput& context, const std::string& key);

/// The scene-relative path of a file parameter, or "" when it is empty.
std::string effectFile(const EffectInput& context, const std::string& key);

/// A file of node records an effect reads, and where its nodes are in the network.
struct NodeFile {
  std::string path;
  std::int64_t firstNode = 0;  ///< its node i is the network's node firstNode + i
  std::int64_t numNodes = 0;   ///< how many nodes it may name
};

/// The files of node records an effect reads: its own `key` (numbering all structure nodes, the
/// structures in order) and each structure's `structureKey` (numbering the structure's own
/// nodes, as IBAMR's files do), in that order.
std::vector<NodeFile> nodeFiles(const EffectInput& input, const std::string& key,
                                const std::string& structureKey);

/// Collective: an effect's file of node records at the owners of their nodes
/// (io::OwnedRecords); the file's node i is the network's node file.firstNode + i.
io::OwnedRecords ownedRecords(const EffectContext& context, const NodeFile& file,
                              io::RecordReader::Kind kind);

struct EffectRegistration {
  std::string name;
  std::string doc;
  std::function<Teuchos::RCP<const Teuchos::ParameterList>()> validParameters;
  std::function<std::unique_ptr<Effect>(const EffectContext&)> make;
  /// The groups of nodes it couples beyond the links, this rank's share of them (a block of a
  /// file's records, io::readRecordBlock); none when empty (effects over links or single
  /// nodes). Collective.
  std::function<Stencil(const EffectInput&)> stencil = {};
};

/// One effect a scene names, with the stencil its hook declared.
struct PlannedEffect {
  const EffectRegistration* registration;
  const Teuchos::ParameterList* params;
  std::string origin;
  Stencil stencil;
};

class EffectRegistry {
 public:
  /// Every effect Hooke ships, one line each (effects/registry.cpp).
  static const EffectRegistry& builtIn();

  void add(EffectRegistration registration);
  const EffectRegistration* find(const std::string& name) const;

  /// The `Scene/Effects` sublist: one documented, validated sublist per effect.
  Teuchos::RCP<const Teuchos::ParameterList> validParameters() const;

  /// Springs when the network has links, then each effect `effects` names, in its order, each
  /// with its stencil. The effects' files' warnings go to `warnings` (rank 0's list holds them
  /// all); `effects` must outlive the plan.
  std::vector<PlannedEffect> plan(const Teuchos::ParameterList& effects, const NetworkInfo& network,
                                  Teuchos::RCP<const Comm> comm, const std::string& directory,
                                  const std::string& scenePath,
                                  std::vector<std::string>* warnings) const;

  /// The planned effects, on the network distributed with their stencils and its graph.
  static std::vector<std::unique_ptr<Effect>> build(const std::vector<PlannedEffect>& plan,
                                                    const DistributedNetwork& local,
                                                    const NetworkValues& values,
                                                    const JacobianGraph& graph,
                                                    const std::string& directory,
                                                    std::vector<std::string>* warnings);

 private:
  std::vector<EffectRegistration> entries_;
};

}  // namespace hooke
