#include "hooke/scene/structures.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/io/block_files.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/io/mesh_blocks.hpp"
#include "hooke/io/mesh_files.hpp"
#include "hooke/io/network_files.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

namespace hooke {

namespace {

namespace fs = std::filesystem;
using Teuchos::ParameterList;

/// One structure's keys: Scene itself for a scene of one structure, else a sublist of
/// Scene/Structures. `prefix` names its keys in messages.
struct Source {
  std::string name;
  std::string prefix;
  const ParameterList* keys;
};

std::vector<Source> sources(const ParameterList& scene) {
  if (!scene.isSublist("Structures")) return {{"", "Scene/", &scene}};
  std::vector<Source> list;
  const auto& structures = scene.sublist("Structures");
  for (auto it = structures.begin(); it != structures.end(); ++it) {
    const std::string& name = structures.name(it);
    list.push_back({name, "Scene/Structures/" + name + "/", &structures.sublist(name)});
  }
  return list;
}

std::string file(const ParameterList& keys, const std::string& key, const std::string& directory) {
  const auto name = keys.get<std::string>(key);
  return name.empty() ? name : io::inputPath(directory, name);
}

/// Springs read from a file, the count of zero stiffness warned of.
void noteZeroStiffness(const std::string& path, const std::vector<double>& stiffness,
                       const std::string& remedy, std::vector<std::string>& warnings) {
  auto warning = io::zeroValuesWarning(path, stiffness, "springs", "stiffness", remedy);
  if (!warning.empty()) warnings.push_back(std::move(warning));
}

/// IBAMR's order (IBStandardInitializer): positions shifted then scaled, X = scale (X + shift);
/// rest lengths scaled; then the structure's uniform values (not scaled) replace its springs'.
template <class Part>
void applyStructureKeys(const ParameterList& scene, const Source& source, Part& part) {
  const double scale = scene.get<double>("Length Scale Factor");
  auto shift = scene.get<Teuchos::Array<double>>("Position Shift");
  // A planar run has no z to shift (IBAMR's 2-D posn_shift has two components).
  if (scene.get<int>("Dimension") == 2) shift[2] = 0;
  for (size_t i = 0; i < part.positions.size(); ++i)
    part.positions[i] = scale * (part.positions[i] + shift[i % 3]);
  for (double& restLength : part.restLength) restLength *= scale;
  const auto& keys = *source.keys;
  if (const double stiffness = keys.get<double>("Uniform Spring Stiffness"); stiffness >= 0)
    std::fill(part.stiffness.begin(), part.stiffness.end(), stiffness);
  if (const double restLength = keys.get<double>("Uniform Spring Rest Length"); restLength >= 0)
    std::fill(part.restLength.begin(), part.restLength.end(), restLength);
}

bool hasFiles(const ParameterList& keys) {
  return !keys.get<std::string>("Vertex File").empty() ||
         !keys.get<std::string>("Spring File").empty();
}

InputError noNodes(const std::string& vertexFile, const Source& source) {
  return InputError::at(
      vertexFile, 1,
      source.name.empty()
          ? "the vertex file lists no nodes: there is nothing to simulate"
          : "structure '" + source.name + "' lists no nodes; give it some or leave it out");
}

/// Collective: the same of the springs of a file read into blocks, on rank 0.
void noteZeroStiffness(const std::string& path, const NetworkBlock& block,
                       const std::string& remedy, const Teuchos::Comm<int>& comm,
                       std::vector<std::string>& warnings) {
  long long zero = std::count(block.stiffness.begin(), block.stiffness.end(), 0.0), all = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, zero, Teuchos::outArg(all));
  if (comm.getRank() != 0) return;
  auto warning =
      io::zeroValuesWarning(path, all, block.whole.numLinks, "springs", "stiffness", remedy);
  if (!warning.empty()) warnings.push_back(std::move(warning));
}

std::string zeroStiffnessRemedy(const Source& source) {
  return "; " + source.prefix + "Uniform Spring Stiffness gives them one";
}

/// The groups of a structure's mesh that Scene/Effects/Pinned Nodes/Mesh Groups names (with
/// Structures, as '<structure>/<group>'): the only ones whose points are kept.
io::GroupFilter pinnedGroups(const ParameterList& scene, const Source& source) {
  std::set<std::string> names;
  if (scene.isSublist("Effects") && scene.sublist("Effects").isSublist("Pinned Nodes")) {
    const auto& pinned = scene.sublist("Effects").sublist("Pinned Nodes");
    if (pinned.isParameter("Mesh Groups"))
      for (const auto& name : pinned.get<Teuchos::Array<std::string>>("Mesh Groups")) {
        if (source.name.empty())
          names.insert(name);
        else if (name.rfind(source.name + "/", 0) == 0)
          names.insert(name.substr(source.name.size() + 1));
      }
  }
  return [names](const std::string& group) { return names.count(group) > 0; };
}

/// One structure's nodes and springs, numbered from 0.
Network readStructure(const ParameterList& scene, const Source& source,
                      const std::string& directory, const std::string& scenePath,
                      std::vector<std::string>& warnings) {
  const auto& keys = *source.keys;
  const auto vertexFile = file(keys, "Vertex File", directory);
  const auto springFile = file(keys, "Spring File", directory);
  const auto meshFile = file(keys, "Mesh File", directory);
  Network part;
  if (!meshFile.empty()) {
    // The scene's validation checked the keys that go with a mesh.
    const double stiffness = keys.get<double>("Uniform Spring Stiffness");
    const auto mesh = io::readMeshFile(meshFile, pinnedGroups(scene, source));
    part.positions = mesh.positions;
    part.linkNodes = mesh.edges;
    part.nodeGroups = mesh.groups;
    part.stiffness.assign(mesh.edges.size() / 2, stiffness);
    part.restLength = mesh.edgeLengths;
    applyStructureKeys(scene, source, part);
    if (const double density = keys.get<double>("Mesh Density"); density > 0) {
      part.masses = io::lumpedMeasure(mesh, part.positions, meshFile);
      for (double& mass : part.masses) mass *= density;
    }
    return part;
  }
  if (scene.isSublist("Generator")) {
    if (hasFiles(keys))
      throw InputError::at(
          scenePath, 0, "Scene: give either a Generator sublist or Vertex/Spring Files, not both");
    part = io::generateNetwork(scene.sublist("Generator"));
  } else {
    if (vertexFile.empty())
      throw InputError::at(scenePath, 0,
                           source.name.empty()
                               ? "Scene: no nodes; give 'Vertex File' (and 'Spring File'), a "
                                 "'Mesh File', a 'Generator' sublist or 'Structures'"
                               : source.prefix + "Vertex File: every structure needs one");
    part.positions = io::readVertexFile(vertexFile, &warnings);
    if (part.positions.empty()) throw noNodes(vertexFile, source);
    if (!springFile.empty()) {
      auto springs = io::readSpringFile(
          springFile, static_cast<std::int64_t>(part.positions.size() / 3), &warnings);
      part.linkNodes = std::move(springs.nodes);
      part.stiffness = std::move(springs.stiffness);
      part.restLength = std::move(springs.restLength);
    }
  }
  applyStructureKeys(scene, source, part);
  if (!springFile.empty())
    noteZeroStiffness(springFile, part.stiffness, zeroStiffnessRemedy(source), warnings);
  return part;
}

/// IBAMR's cross springs: a structure's .xspring file numbers the nodes of all structures.
/// Their rest lengths are scaled as the structures' are.
void addCrossSprings(const ParameterList& scene, const Source& source, const std::string& directory,
                     Network& network, std::vector<std::string>& warnings) {
  const auto path = file(*source.keys, "Cross Spring File", directory);
  if (path.empty()) return;
  const auto springs =
      io::readSpringFile(path, static_cast<std::int64_t>(network.positions.size() / 3), &warnings);
  noteZeroStiffness(path, springs.stiffness, "", warnings);
  const double scale = scene.get<double>("Length Scale Factor");
  network.linkNodes.insert(network.linkNodes.end(), springs.nodes.begin(), springs.nodes.end());
  network.stiffness.insert(network.stiffness.end(), springs.stiffness.begin(),
                           springs.stiffness.end());
  for (const double restLength : springs.restLength)
    network.restLength.push_back(scale * restLength);
}

std::string looseMassivePoints(long long loose) {
  return "Scene: " + std::to_string(loose) + " massive point" + (loose == 1 ? " has" : "s have") +
         " zero stiffness: tied to nothing, they move on their own";
}

/// IBAMR's massive points (PenaltyIBMethod): a node of mass m on a zero-rest-length spring of
/// stiffness kappa to each structure node that has one, at the node's position and velocity.
/// They are appended, so the structures keep their node and spring numbers.
void addMassivePoints(const std::vector<Source>& list, const std::string& directory,
                      Network& network, std::vector<std::string>& warnings) {
  const std::int64_t n = network.numNodes();
  std::vector<double> mass(n, 0.0), stiffness(n, 0.0);
  for (std::size_t s = 0; s < list.size(); ++s) {
    const auto& keys = *list[s].keys;
    const std::int64_t first = network.structures.empty() ? 0 : network.structures[s].firstNode;
    const std::int64_t count = network.structures.empty() ? n : network.structures[s].numNodes;
    if (const auto path = file(keys, "Massive Points File", directory); !path.empty()) {
      const auto points = io::readMassivePointFile(path, count, &warnings);
      for (size_t p = 0; p < points.nodes.size(); ++p) {
        mass[first + points.nodes[p]] = points.mass[p];
        stiffness[first + points.nodes[p]] = points.stiffness[p];
      }
    }
    if (const double m = keys.get<double>("Uniform Boundary Mass"); m >= 0)
      std::fill(mass.begin() + first, mass.begin() + first + count, m);
    if (const double kappa = keys.get<double>("Uniform Boundary Mass Stiffness"); kappa >= 0)
      std::fill(stiffness.begin() + first, stiffness.begin() + first + count, kappa);
  }
  std::int64_t loose = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (mass[i] == 0) continue;
    const std::int64_t point = network.numNodes();
    for (int a = 0; a < 3; ++a) {
      network.positions.push_back(network.positions[3 * i + a]);
      network.velocities.push_back(network.velocities[3 * i + a]);
    }
    network.masses.push_back(mass[i]);
    network.linkNodes.insert(network.linkNodes.end(), {i, point});
    network.stiffness.push_back(stiffness[i]);
    network.restLength.push_back(0.0);
    ++network.numMassivePoints;
    loose += stiffness[i] == 0;
  }
  if (loose > 0) warnings.push_back(looseMassivePoints(loose));
}

InputError liftedOffThePlane(const std::string& scenePath, long long lifted, std::int64_t nodes) {
  return InputError::at(scenePath, 0,
                        "Scene/Generator builds " + std::to_string(lifted) + " of " +
                            std::to_string(nodes) +
                            " nodes off the plane z = 0, which a planar run (Scene/Dimension 2) "
                            "would pile onto it; give a network in the plane (a Chain or a "
                            "Cloth, or a Lattice with Nodes Z = 1)");
}

std::string flattenedWarning(const std::string& scenePath, long long lifted, long long moving) {
  return scenePath + ": Scene/Dimension is 2: the z of " + std::to_string(lifted) +
         " nodes and the z velocity of " + std::to_string(moving) +
         " were not 0 and are ignored (z = 0, as IBAMR's 2-D runs read them)";
}

/// A planar run (Dimension 2) reads x and y only, as IBAMR's 2-D reader does; what a third
/// column held is dropped, with a word when it was not 0.
void flatten(const std::string& scenePath, bool generated, Network& network,
             std::vector<std::string>& warnings) {
  network.dimension = 2;
  std::int64_t lifted = 0, moving = 0;
  for (std::int64_t k = 0; k < network.numNodes(); ++k) {
    lifted += network.positions[3 * k + 2] != 0;
    moving += network.velocities[3 * k + 2] != 0;
    network.positions[3 * k + 2] = 0;
    network.velocities[3 * k + 2] = 0;
  }
  // A file's third column is IBAMR's to ignore; a generator's z is the network's own shape.
  if (generated && lifted > 0) throw liftedOffThePlane(scenePath, lifted, network.numNodes());
  if (lifted + moving > 0) warnings.push_back(flattenedWarning(scenePath, lifted, moving));
}

}  // namespace

void setStructureKeys(ParameterList& valid, bool several) {
  // Checks the type only: a missing file is reported by its reader, with its path.
  const auto fileName = Teuchos::rcp(new Teuchos::FileNameValidator(false));
  const auto number = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  valid.set(
      "Vertex File", "",
      std::string("IBAMR .vertex file (first line N, then x y z a line), relative to the scene "
                  "file's folder") +
          (several ? " (required)" : "; give this, a Generator sublist or Structures"),
      fileName);
  valid.set("Spring File", "",
            "IBAMR .spring file (first line M, then i j stiffness rest_length a line), relative "
            "to the scene file's folder; omit for free particles",
            fileName);
  valid.set("Cross Spring File", "",
            "IBAMR .xspring file, as a .spring file but numbering the nodes of all structures "
            "(each structure's after the previous one's), as IBAMR's cross springs do",
            fileName);
  valid.set(
      "Mesh File", "",
      "A mesh (legacy VTK .vtk or Gmsh .msh, ASCII, or Wavefront .obj), relative to the "
      "scene file's folder, in place of Vertex and Spring Files: its points are the nodes and each "
      "edge of its cells one spring, of rest length the edge's length and stiffness "
      "Uniform Spring Stiffness (required)",
      fileName);
  valid.set("Mesh Density", 0.0,
            "When > 0, the mesh's nodes get lumped masses: Mesh Density times each node's "
            "share of the length, area or volume of the mesh's lines, polygons or tetrahedra "
            "(those of the highest dimension; the mesh after Length Scale Factor); 0: Node "
            "Mass",
            Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(
                0.0, std::numeric_limits<double>::max())));
  valid.set("Massive Points File", "",
            "IBAMR .mass file (first line M, then 'i mass kappa' a line): node i carries a "
            "massive point (IBAMR's PenaltyIBMethod), a node of that mass tied to it by a "
            "zero-rest-length spring of stiffness kappa; massive points are appended after all "
            "structures' nodes, their springs after all other springs",
            fileName);
  if (several)
    for (const auto& effectFile : kStructureEffectFiles)
      valid.set(effectFile.key, "",
                std::string("IBAMR ") + effectFile.what +
                    " file of this structure, numbering its nodes; read by Scene/Effects/" +
                    effectFile.effect + ", which the scene must name",
                fileName);
  valid.set("Uniform Spring Stiffness", -1.0,
            "IBAMR's uniform_spring_stiffness: when >= 0, the stiffness of every spring of the "
            "Spring File (and of the Mesh File, which needs it); negative: each spring's own",
            number);
  valid.set("Uniform Spring Rest Length", -1.0,
            "IBAMR's uniform_spring_rest_length: when >= 0, the rest length of every spring of "
            "the Spring File (not scaled by Length Scale Factor); negative: each spring's own",
            number);
  valid.set("Uniform Boundary Mass", -1.0,
            "IBAMR's uniform_bdry_mass: when >= 0, every node's massive point has this mass "
            "(0: none), Massive Points File or not; negative: the file's",
            number);
  valid.set("Uniform Boundary Mass Stiffness", -1.0,
            "IBAMR's uniform_bdry_mass_stiffness: when >= 0, the stiffness of every massive "
            "point's spring; negative: the file's",
            number);
}

namespace {

/// The structures a validated Scene sublist lists in Scene/Structures, in order, with their
/// effects' files found from `directory`, their nodes not yet counted; empty for one structure.
std::vector<Structure> listStructures(const ParameterList& scene, const std::string& directory) {
  std::vector<Structure> structures;
  if (!scene.isSublist("Structures")) return structures;
  for (const auto& source : sources(scene)) {
    Structure structure;
    structure.name = source.name;
    for (const auto& effectFile : kStructureEffectFiles)
      if (const auto path = file(*source.keys, effectFile.key, directory); !path.empty())
        structure.effectFiles[effectFile.key] = path;
    structures.push_back(std::move(structure));
  }
  return structures;
}

}  // namespace

Network readNetwork(const ParameterList& scene, const std::string& directory,
                    const std::string& scenePath, std::vector<std::string>& warnings) {
  const auto list = sources(scene);
  Network network;
  network.structures = listStructures(scene, directory);
  // Each structure's lumped masses (Mesh Density), by its first node.
  std::vector<std::pair<std::int64_t, std::vector<double>>> lumped;
  for (std::size_t s = 0; s < list.size(); ++s) {
    Network part = readStructure(scene, list[s], directory, scenePath, warnings);
    const std::int64_t first = static_cast<std::int64_t>(network.positions.size() / 3);
    // A generator's network comes with masses of 1, which the scene's Node Mass replaces.
    if (list[s].keys->get<double>("Mesh Density") > 0)
      lumped.emplace_back(first, std::move(part.masses));
    if (!network.structures.empty()) {
      network.structures[s].firstNode = first;
      network.structures[s].numNodes = static_cast<std::int64_t>(part.positions.size() / 3);
    }
    network.positions.insert(network.positions.end(), part.positions.begin(), part.positions.end());
    for (const auto node : part.linkNodes) network.linkNodes.push_back(first + node);
    for (const auto& [name, nodes] : part.nodeGroups) {
      auto& group = network.nodeGroups[list[s].name.empty() ? name : list[s].name + "/" + name];
      for (const auto node : nodes) group.push_back(first + node);
    }
    network.stiffness.insert(network.stiffness.end(), part.stiffness.begin(), part.stiffness.end());
    network.restLength.insert(network.restLength.end(), part.restLength.begin(),
                              part.restLength.end());
  }
  for (const auto& source : list) addCrossSprings(scene, source, directory, network, warnings);
  const auto n = static_cast<std::int64_t>(network.positions.size() / 3);
  const auto massFile = file(scene, "Mass File", directory);
  network.masses = massFile.empty() ? std::vector<double>(n, scene.get<double>("Node Mass"))
                                    : io::readMassFile(massFile, n);
  for (const auto& [first, masses] : lumped) {
    std::copy(masses.begin(), masses.end(), network.masses.begin() + first);
  }
  const auto velocityFile = file(scene, "Velocity File", directory);
  network.velocities = velocityFile.empty() ? std::vector<double>(3 * n, 0.0)
                                            : io::readVelocityFile(velocityFile, n);
  if (scene.get<int>("Dimension") == 2)
    flatten(scenePath, scene.isSublist("Generator"), network, warnings);
  addMassivePoints(list, directory, network, warnings);
  network.check(scenePath);
  return network;
}

void noteUnreadStructureFiles(const ParameterList& scene, const std::string& directory,
                              const std::vector<std::string>& inputs,
                              std::vector<std::string>& warnings) {
  if (scene.isSublist("Generator")) return;
  struct Kind {
    const char* extension;
    const char* key;        ///< the structure key that reads a file of this kind, if any
    const char* effectKey;  ///< for one structure: the effect sublist whose File reads it
  };
  static const Kind kKinds[] = {{".spring", "Spring File", nullptr},
                                {".xspring", "Cross Spring File", nullptr},
                                {".mass", "Massive Points File", nullptr},
                                {".target", "Target File", "Target Points"},
                                {".anchor", "Anchor File", "Pinned Nodes"},
                                {".beam", "Beam File", "Beams"},
                                {".rod", nullptr, nullptr},
                                {".director", nullptr, nullptr},
                                {".inst", nullptr, nullptr},
                                {".source", nullptr, nullptr}};
  const bool several = scene.isSublist("Structures");
  const ParameterList* effects = scene.isSublist("Effects") ? &scene.sublist("Effects") : nullptr;
  for (const auto& source : sources(scene)) {
    const fs::path vertex(file(*source.keys, "Vertex File", directory));
    if (vertex.extension() != ".vertex") continue;
    for (const auto& kind : kKinds) {
      fs::path sibling = vertex;
      sibling.replace_extension(kind.extension);
      std::error_code error;
      if (!fs::is_regular_file(sibling, error)) continue;
      // Another file of the kind replaces it.
      const bool ownKey = kind.key && (several || !kind.effectKey);
      if (ownKey && !source.keys->get<std::string>(kind.key).empty()) continue;
      if (!several && kind.effectKey && effects && effects->isSublist(kind.effectKey) &&
          !effects->sublist(kind.effectKey).get<std::string>("File").empty())
        continue;
      const auto isSibling = [&](const std::string& input) {
        return fs::equivalent(input, sibling, error);
      };
      if (std::any_of(inputs.begin(), inputs.end(), isSibling)) continue;
      const std::string what =
          !kind.key ? std::string("Hooke does not read IBAMR's ") + (kind.extension + 1) + " files"
          : ownKey  ? "give it as " + source.prefix + kind.key
                    : "give it as Scene/Effects/" + std::string(kind.effectKey) + "/File";
      warnings.push_back(sibling.string() +
                         " lies next to the vertex file, as IBAMR files of one structure do, but "
                         "the scene does not read it: " +
                         what);
    }
  }
}

bool readsInBlocks(const ParameterList& scene) {
  // What makes the scene an error is rank 0's to read.
  for (const auto& source : sources(scene)) {
    const auto& keys = *source.keys;
    if (!scene.isSublist("Generator") && keys.get<std::string>("Vertex File").empty() &&
        keys.get<std::string>("Mesh File").empty())
      return false;
  }
  return !scene.isSublist("Generator") || !hasFiles(scene);
}

namespace {

/// A structure's files as blocks, with its keys: readStructure's network of them.
NetworkBlock readStructureBlock(const ParameterList& scene, const Source& source,
                                const std::string& directory, const Teuchos::Comm<int>& comm,
                                std::vector<std::string>& warnings) {
  const auto& keys = *source.keys;
  if (const auto meshFile = file(keys, "Mesh File", directory); !meshFile.empty()) {
    auto mesh = io::readMeshBlock(meshFile, comm, pinnedGroups(scene, source));
    NetworkBlock block = std::move(mesh.network);
    block.stiffness.assign(block.restLength.size(), keys.get<double>("Uniform Spring Stiffness"));
    applyStructureKeys(scene, source, block);
    if (const double density = keys.get<double>("Mesh Density"); density > 0) {
      block.masses = io::lumpedMeasure(mesh.cells, block, meshFile, comm);
      for (double& mass : block.masses) mass *= density;
    }
    return block;
  }
  const auto vertexFile = file(keys, "Vertex File", directory);
  NetworkBlock block = io::readVertexBlock(vertexFile, comm, &warnings);
  if (block.whole.numNodes == 0) throw noNodes(vertexFile, source);
  const auto springFile = file(keys, "Spring File", directory);
  if (!springFile.empty()) io::readSpringBlock(springFile, block, comm, &warnings);
  applyStructureKeys(scene, source, block);
  if (!springFile.empty())
    noteZeroStiffness(springFile, block, zeroStiffnessRemedy(source), comm, warnings);
  return block;
}

/// Collective: addMassivePoints on blocks. Each structure's Massive Points File is read a chunk
/// at a time, each record sent to the holder of its node; the points are numbered in node order
/// by a prefix count, and the blocks joined again with them (io::joinBlocks).
void addMassivePointBlocks(const std::vector<Source>& list, const std::string& directory,
                           NetworkBlock& block, const Teuchos::Comm<int>& comm,
                           std::vector<std::string>& warnings) {
  const int ranks = comm.getSize();
  const std::int64_t n = block.whole.numNodes, here = block.numNodes();
  const auto& structures = block.whole.structures;
  std::vector<double> mass(here, 0.0), stiffness(here, 0.0);
  for (std::size_t s = 0; s < list.size(); ++s) {
    const auto& keys = *list[s].keys;
    const std::int64_t first = structures.empty() ? 0 : structures[s].firstNode;
    const std::int64_t count = structures.empty() ? n : structures[s].numNodes;
    if (const auto path = file(keys, "Massive Points File", directory); !path.empty()) {
      io::OwnedRecords points(
          path, io::RecordReader::Kind::MassivePoints, count, comm,
          [&](const std::vector<std::int64_t>& nodes) {
            std::vector<int> holder(nodes.size());
            for (std::size_t a = 0; a < nodes.size(); ++a)
              holder[a] = blockHolder(first + nodes[a], n, ranks);
            return holder;
          },
          &warnings);
      // In file order, so a later line replaces an earlier one, as in IBAMR.
      std::vector<long> lineOf(here, 0);
      std::vector<io::RecordReader::Repeat> repeats;
      const auto& values = points.values();
      for (std::size_t r = 0; r < points.records().size(); ++r) {
        const double* p = &values[4 * r];
        const auto node = static_cast<std::int64_t>(p[0]);
        const std::int64_t a = first + node - block.firstNode;
        const auto line = static_cast<long>(p[3]);
        if (lineOf[a] != 0) repeats.push_back({points.records()[r], node, 0, line, lineOf[a]});
        lineOf[a] = line;
        mass[a] = p[1];
        stiffness[a] = p[2];
      }
      points.finish(repeats);
    }
    // The structure's nodes in this block.
    const std::int64_t from = std::max(first, block.firstNode) - block.firstNode;
    const std::int64_t to = std::min(first + count, block.firstNode + here) - block.firstNode;
    if (const double m = keys.get<double>("Uniform Boundary Mass"); m >= 0)
      for (std::int64_t a = from; a < to; ++a) mass[a] = m;
    if (const double kappa = keys.get<double>("Uniform Boundary Mass Stiffness"); kappa >= 0)
      for (std::int64_t a = from; a < to; ++a) stiffness[a] = kappa;
  }
  NetworkBlock points;
  long long mine = 0, loose = 0, upTo = 0, all[2] = {0, 0};
  for (std::int64_t a = 0; a < here; ++a) mine += mass[a] != 0;
  Teuchos::scan(comm, Teuchos::REDUCE_SUM, mine, Teuchos::outArg(upTo));
  points.firstNode = points.firstLink = upTo - mine;
  for (std::int64_t a = 0; a < here; ++a) {
    if (mass[a] == 0) continue;
    const std::int64_t point = n + points.firstNode + points.numNodes();
    points.positions.insert(points.positions.end(), &block.positions[3 * a],
                            &block.positions[3 * a + 3]);
    points.velocities.insert(points.velocities.end(), &block.velocities[3 * a],
                             &block.velocities[3 * a + 3]);
    points.masses.push_back(mass[a]);
    points.linkNodes.insert(points.linkNodes.end(), {block.firstNode + a, point});
    points.stiffness.push_back(stiffness[a]);
    points.restLength.push_back(0.0);
    loose += stiffness[a] == 0;
  }
  const long long counts[2] = {mine, loose};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, counts, all);
  if (all[1] > 0 && comm.getRank() == 0) warnings.push_back(looseMassivePoints(all[1]));
  if (all[0] == 0) return;
  points.whole.numNodes = points.whole.numLinks = all[0];
  NetworkInfo whole = block.whole;
  std::vector<NetworkBlock> pieces;
  pieces.push_back(std::move(block));
  pieces.push_back(std::move(points));
  block = io::joinBlocks(std::move(pieces), true, comm);
  whole.numNodes = block.whole.numNodes;
  whole.numLinks = block.whole.numLinks;
  whole.numMassivePoints = all[0];
  block.whole = std::move(whole);
}

}  // namespace

NetworkBlock readBlock(const ParameterList& scene, const std::string& directory,
                       const std::string& scenePath, const Teuchos::Comm<int>& comm,
                       std::vector<std::string>& warnings) {
  const auto list = sources(scene);
  const bool generated = scene.isSublist("Generator");
  // Each structure's blocks, then each cross spring file's, as readNetwork appends them.
  std::vector<NetworkBlock> pieces;
  if (generated) {
    // A machine holds its ranks' blocks: on a cluster, a grid no one machine could hold.
    const double share = static_cast<double>(ranksOnThisMachine(comm)) / comm.getSize();
    NetworkBlock built;
    everyRankOrThrow(comm,
                     [&] { built = io::generateBlock(scene.sublist("Generator"), comm, share); });
    applyStructureKeys(scene, list.front(), built);
    pieces.push_back(std::move(built));
  } else {
    for (const auto& source : list)
      pieces.push_back(readStructureBlock(scene, source, directory, comm, warnings));
  }
  auto structures = listStructures(scene, directory);
  std::map<std::string, std::vector<std::int64_t>> groups;
  std::int64_t numNodes = 0;
  for (std::size_t s = 0; s < pieces.size(); ++s) {
    for (auto& node : pieces[s].linkNodes) node += numNodes;
    if (!structures.empty()) {
      structures[s].firstNode = numNodes;
      structures[s].numNodes = pieces[s].whole.numNodes;
    }
    for (const auto& [name, nodes] : pieces[s].whole.nodeGroups) {
      auto& group = groups[list[s].name.empty() ? name : list[s].name + "/" + name];
      for (const auto node : nodes) group.push_back(numNodes + node);
    }
    numNodes += pieces[s].whole.numNodes;
  }
  // A mesh's nodes come with their lumped masses, or NaN where the scene's masses are to be
  // theirs; the other structures' nodes with NaN, so that the masses join as the positions do.
  const bool meshes = std::any_of(list.begin(), list.end(), [](const Source& source) {
    return !source.keys->get<std::string>("Mesh File").empty();
  });
  if (meshes)
    for (auto& piece : pieces) {
      const auto here = piece.positions.size() / 3;
      if (piece.masses.size() != here)
        piece.masses.assign(here, std::numeric_limits<double>::quiet_NaN());
      piece.velocities.assign(3 * here, 0.0);
    }
  for (const auto& source : list) {
    const auto path = file(*source.keys, "Cross Spring File", directory);
    if (path.empty()) continue;
    NetworkBlock cross;
    cross.whole.numNodes = numNodes;
    io::readSpringBlock(path, cross, comm, &warnings);
    noteZeroStiffness(path, cross, "", comm, warnings);
    const double scale = scene.get<double>("Length Scale Factor");
    for (double& restLength : cross.restLength) restLength *= scale;
    cross.whole.numNodes = 0;  // its springs join the structures' nodes; it adds none
    pieces.push_back(std::move(cross));
  }
  NetworkBlock block = pieces.size() == 1 ? std::move(pieces.front())
                                          : io::joinBlocks(std::move(pieces), meshes, comm);
  block.whole.structures = std::move(structures);
  block.whole.nodeGroups = std::move(groups);
  std::vector<double> lumped;
  if (meshes) lumped = std::move(block.masses);
  if (const auto massFile = file(scene, "Mass File", directory); !massFile.empty())
    io::readMassBlock(massFile, block, comm);
  else
    block.masses.assign(block.positions.size() / 3, scene.get<double>("Node Mass"));
  for (std::size_t a = 0; a < lumped.size(); ++a)
    if (!std::isnan(lumped[a])) block.masses[a] = lumped[a];
  if (const auto velocityFile = file(scene, "Velocity File", directory); !velocityFile.empty())
    io::readVelocityBlock(velocityFile, block, comm);
  else
    block.velocities.assign(block.positions.size(), 0.0);
  if (scene.get<int>("Dimension") == 2) {
    block.whole.dimension = 2;
    long long off[2] = {0, 0}, all[2] = {0, 0};  // lifted, moving
    for (std::int64_t a = 0; a < block.numNodes(); ++a) {
      off[0] += block.positions[3 * a + 2] != 0;
      off[1] += block.velocities[3 * a + 2] != 0;
      block.positions[3 * a + 2] = 0;
      block.velocities[3 * a + 2] = 0;
    }
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, off, all);
    if (generated && all[0] > 0) throw liftedOffThePlane(scenePath, all[0], block.whole.numNodes);
    if (all[0] + all[1] > 0 && comm.getRank() == 0)
      warnings.push_back(flattenedWarning(scenePath, all[0], all[1]));
  }
  addMassivePointBlocks(list, directory, block, comm, warnings);
  checkBlock(block, scenePath, comm);
  return block;
}

}  // namespace hooke
