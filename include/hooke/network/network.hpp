#pragma once
// The whole network as read or generated: node data and link topology in global node order.
// Plain host arrays, free of Trilinos, so readers, generators and fuzzers can use it alone.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hooke {

/// One of the structures of a scene that lists several (Scene/Structures), as IBAMR numbers
/// them: each structure's nodes follow the previous one's, so its files' node i is node
/// firstNode + i of the network.
struct Structure {
  std::string name;
  std::int64_t firstNode = 0;
  std::int64_t numNodes = 0;
  /// The files it gives for effects to read ("Beam File", "Target File", "Anchor File"), by
  /// key, as their readers find them.
  std::map<std::string, std::string> effectFiles;
};

struct Network {
  /// x y z of node k at 3k, 3k+1, 3k+2.
  std::vector<double> positions;
  /// Initial velocities, same layout; zero when the scene gives none.
  std::vector<double> velocities;
  /// One mass per node, all > 0.
  std::vector<double> masses;
  /// Link l joins linkNodes[2l] and linkNodes[2l+1] (0-based global node indices).
  std::vector<std::int64_t> linkNodes;
  /// Hookean stiffness S and rest length R0 of each link.
  std::vector<double> stiffness;
  std::vector<double> restLength;
  /// 3, or 2 for a planar run (IBAMR's 2-D): every z is 0 and held there.
  int dimension = 3;
  /// IBAMR's massive points, appended after the structure's nodes (and their springs after its
  /// springs): the last numMassivePoints nodes and links.
  std::int64_t numMassivePoints = 0;
  /// The structures in order, tiling the structure nodes; empty for a scene of one structure.
  std::vector<Structure> structures;
  /// The named parts of the mesh files (io/mesh_files.hpp: Gmsh's physical groups, OBJ's
  /// groups), their nodes by global index; with several structures named
  /// "<structure>/<group>".
  std::map<std::string, std::vector<std::int64_t>> nodeGroups;

  std::int64_t numNodes() const { return static_cast<std::int64_t>(masses.size()); }
  /// The nodes the structure's files number: all but the massive points.
  std::int64_t numStructureNodes() const { return numNodes() - numMassivePoints; }
  std::int64_t numLinks() const { return static_cast<std::int64_t>(stiffness.size()); }

  /// The box of the positions, per axis: low > high when there are none.
  struct Bounds {
    std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  };
  Bounds bounds() const;

  /// Diagonal of the bounding box of the positions: the length scale of the network.
  double lengthScale() const;

  /// The larger of lengthScale() and the largest coordinate's magnitude: the scale of the
  /// round-off in positions (a single node, or a small network far from the origin, has a
  /// round-off floor set by its coordinates, not by its size).
  double positionScale() const;

  /// The median initial length of the links (0-length ones left out), else lengthScale(),
  /// else 1: the local length Newton's update test measures a node near the origin against.
  double linkLengthScale() const;

  /// Of what a run's state belongs to: the links, stiffnesses, rest lengths, masses and a
  /// planar dimension (a checkpoint is refused by another network).
  std::uint64_t fingerprint() const;

  /// Throws InputError (naming `origin`) if sizes disagree, a value is not finite, a mass is not
  /// positive, a link index is out of range, a link joins a node to itself, S or R0 is negative,
  /// or the structures do not tile the structure nodes.
  void check(const std::string& origin) const;
};

/// What every rank knows of the whole network once each holds only its part of the arrays:
/// sizes, structures, named groups, and the scales and fingerprint computed from the whole.
struct NetworkInfo {
  std::int64_t numNodes = 0;
  std::int64_t numLinks = 0;
  std::int64_t numMassivePoints = 0;
  int dimension = 3;
  std::vector<Structure> structures;
  std::map<std::string, std::vector<std::int64_t>> nodeGroups;
  Network::Bounds bounds;
  double lengthScale = 0;      ///< Network::lengthScale
  double positionScale = 0;    ///< Network::positionScale
  double linkLengthScale = 1;  ///< Network::linkLengthScale
  std::uint64_t fingerprint = 0;

  std::int64_t numStructureNodes() const { return numNodes - numMassivePoints; }
};

NetworkInfo describe(const Network& network);

}  // namespace hooke
