#pragma once
// The network a scene describes, read as IBAMR reads its structures.
//
// A scene gives one structure with Scene's own keys (Vertex File, Spring File, ...), a Generator,
// or several structures as Scene/Structures, one sublist each in the order of IBAMR's
// structure_names. Each structure's files number its own nodes, which follow the previous
// structure's in the network (IBAMR's index offsets); cross springs (.xspring) number the nodes
// of all structures, as IBAMR's do. Massive points come last, after every structure's nodes.

#include "hooke/network/network_block.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace hooke {

/// A structure's file that an effect reads, and that effect.
struct StructureEffectFile {
  const char* key;     ///< the key of Scene/Structures/<name>
  const char* effect;  ///< the sublist of Scene/Effects that reads it
  const char* what;    ///< IBAMR's extension
};
inline constexpr std::array<StructureEffectFile, 3> kStructureEffectFiles = {
    {{"Beam File", "Beams", ".beam"},
     {"Target File", "Target Points", ".target"},
     {"Anchor File", "Pinned Nodes", ".anchor"}}};

/// Adds to `valid` the keys of one structure: its files and IBAMR's per-structure values.
/// `several`: the keys of a sublist of Scene/Structures, which also names its effects' files
/// (kStructureEffectFiles); a scene of one structure gives those as the effects' own File.
void setStructureKeys(Teuchos::ParameterList& valid, bool several);

/// The network of a validated Scene sublist: generated, or read from its files (found from
/// `directory`), with IBAMR's structure keys applied. `scenePath` names the scene in messages;
/// `warnings` gets what the files hold that is allowed but often a mistake.
Network readNetwork(const Teuchos::ParameterList& scene, const std::string& directory,
                    const std::string& scenePath, std::vector<std::string>& warnings);

/// Whether the network of a validated Scene sublist can reach the ranks as blocks without any
/// rank holding it whole (readBlock): a generator, or the Vertex and Spring Files or a Mesh File
/// of each of one structure or several, with their cross springs and massive points, with or
/// without a Mass File and a Velocity File. Not a scene that gives no nodes, whose error
/// readNetwork gives.
bool readsInBlocks(const Teuchos::ParameterList& scene);

/// Collective: this rank's block of readNetwork(scene, ...), bit for bit: a generator's built
/// by every rank for itself, files read by rank 0 a chunk of records at a time
/// (io/block_files.hpp, io/mesh_blocks.hpp), each structure's and each cross spring file's into
/// blocks of their own,
/// then joined into the network's, and the massive points after them; readsInBlocks(scene) must
/// hold. Errors as readNetwork's, on every rank; its warnings, in their order, on rank 0.
NetworkBlock readBlock(const Teuchos::ParameterList& scene, const std::string& directory,
                       const std::string& scenePath, const Teuchos::Comm<int>& comm,
                       std::vector<std::string>& warnings);

/// IBAMR finds a structure's files by its name (name.spring, name.beam, ...); Hooke reads only
/// the files a scene names. A warning names each file lying next to a structure's vertex file
/// that is none of `inputs` (the files the run reads), with the key that would read it.
void noteUnreadStructureFiles(const Teuchos::ParameterList& scene, const std::string& directory,
                              const std::vector<std::string>& inputs,
                              std::vector<std::string>& warnings);

}  // namespace hooke
