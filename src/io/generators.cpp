#include "hooke/io/generators.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/io/nearest_neighbours.hpp"

namespace hooke::io {

namespace {

enum class GeneratorType { Chain, Cloth, Lattice, RandomNetwork };

const char* const kOrigin = "Scene/Generator";

/// Uniform doubles in [0, 1) from the top 53 bits of each draw, identical on every platform.
class UnitRandom {
 public:
  explicit UnitRandom(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// As `count` calls would: the jitter of a block's first node is the draw the whole's would
  /// give it.
  void skip(std::uint64_t count) { engine_.discard(count); }

 private:
  std::mt19937_64 engine_;
};

template <class T>
Teuchos::RCP<Teuchos::EnhancedNumberValidator<T>> atLeast(T min) {
  auto validator = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<T>());
  validator->setMin(min);
  return validator;
}

using GridIndex = std::array<std::int64_t, 3>;

/// The Lattice, which with n[2] = 1 is the Cloth and with n[1] = n[2] = 1 the Chain, by
/// arithmetic: any node's position, and any link's ends, from its index alone, so that every rank
/// builds its own block. Its links come in groups, each in the order of its anchor nodes: the
/// axis links along x, y and z (one an anchor), then the diagonals of the faces normal to z, y
/// and x (two an anchor).
class Grid {
 public:
  Grid(const GridIndex& n, double spacing, double stiffness, double diagonalStiffness)
      : n_(n), spacing_(spacing) {
    for (std::int64_t axis = 0; axis < 3; ++axis) add(axis, -1, stiffness);
    if (diagonalStiffness > 0.0)
      for (const auto& [u, v] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}})
        add(u, v, diagonalStiffness);
  }

  std::int64_t numNodes() const { return n_[0] * n_[1] * n_[2]; }
  std::int64_t numLinks() const { return groups_.empty() ? 0 : groups_.back().end; }

  std::array<double, 3> position(std::int64_t id) const {
    const GridIndex index{id % n_[0], id / n_[0] % n_[1], id / (n_[0] * n_[1])};
    std::array<double, 3> x;
    for (std::int64_t axis = 0; axis < 3; ++axis)
      x[axis] = spacing_ * static_cast<double>(index[axis]);
    return x;
  }

  struct Link {
    std::int64_t i, j;
    double stiffness;
  };
  Link link(std::int64_t l) const {
    const Group* group = groups_.data();
    while (l >= group->end) ++group;
    const std::int64_t offset = l - (group->end - group->count);
    const std::int64_t perAnchor = group->v < 0 ? 1 : 2;
    const std::int64_t k = offset / perAnchor;
    const auto& m = group->anchors;
    const std::int64_t a = k % m[0] + n_[0] * (k / m[0] % m[1] + n_[1] * (k / (m[0] * m[1])));
    const std::int64_t su = stride(group->u);
    if (group->v < 0) return {a, a + su, group->stiffness};
    const std::int64_t sv = stride(group->v);
    return offset % perAnchor == 0 ? Link{a, a + su + sv, group->stiffness}
                                   : Link{a + su, a + sv, group->stiffness};
  }

 private:
  /// The links from the anchors (the nodes with room to go one step along u, and along v when
  /// v >= 0), up to link end - 1.
  struct Group {
    GridIndex anchors;
    std::int64_t u, v, count, end;
    double stiffness;
  };

  std::int64_t stride(std::int64_t axis) const {
    return axis == 0 ? 1 : axis == 1 ? n_[0] : n_[0] * n_[1];
  }

  void add(std::int64_t u, std::int64_t v, double stiffness) {
    GridIndex anchors = n_;
    --anchors[u];
    if (v >= 0) --anchors[v];
    const std::int64_t count = anchors[0] * anchors[1] * anchors[2] * (v < 0 ? 1 : 2);
    if (count > 0) groups_.push_back({anchors, u, v, count, numLinks() + count, stiffness});
  }

  GridIndex n_;
  double spacing_;
  std::vector<Group> groups_;
};

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> validGeneratorParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Generator"));
  // Teuchos can write a string-to-integral validator to XML only for the integral types it
  // registers, so the type travels as an int.
  Teuchos::setStringToIntegralParameter<int>(
      "Type", "Lattice", "Which network to build.",
      Teuchos::tuple<std::string>("Chain", "Cloth", "Lattice", "Random Network"),
      Teuchos::tuple<std::string>(
          "A line of 'Nodes X' nodes along +x.", "A 'Nodes X' x 'Nodes Y' grid in the z = 0 plane.",
          "A 'Nodes X' x 'Nodes Y' x 'Nodes Z' grid of cubes.",
          "'Number of Nodes' uniform random points, each linked to its 'Neighbours' nearest."),
      Teuchos::tuple<int>(
          static_cast<int>(GeneratorType::Chain), static_cast<int>(GeneratorType::Cloth),
          static_cast<int>(GeneratorType::Lattice), static_cast<int>(GeneratorType::RandomNetwork)),
      valid.get());

  const auto atLeastOne = atLeast<int>(1);
  valid->set("Nodes X", 10, "Nodes along x (Chain, Cloth, Lattice).", atLeastOne);
  valid->set("Nodes Y", 10, "Nodes along y (Cloth, Lattice).", atLeastOne);
  valid->set("Nodes Z", 10, "Nodes along z (Lattice).", atLeastOne);
  valid->set("Number of Nodes", 500, "Nodes of a Random Network.", atLeast<int>(2));
  valid->set("Spacing", 1.0,
             "Grid spacing, > 0. A Random Network fills a cube of side Spacing * cbrt(Number of "
             "Nodes), so its nodes are about Spacing apart.",
             atLeast<double>(std::numeric_limits<double>::min()));

  const auto nonNegative = atLeast<double>(0.0);
  valid->set("Stiffness", 100.0,
             "Stiffness of the axis-aligned links, and of all Random Network links unless "
             "Maximum Stiffness > 0.",
             nonNegative);
  valid->set("Diagonal Stiffness", 0.0,
             "Stiffness of the diagonals of every Cloth square and every Lattice cube face; 0 "
             "means no diagonal links.",
             nonNegative);
  valid->set("Maximum Stiffness", 0.0,
             "If > 0, each Random Network link's stiffness is log-uniform in [Stiffness, "
             "Maximum Stiffness].",
             nonNegative);
  valid->set("Neighbours", 6, "A Random Network links each node to this many nearest other nodes.",
             atLeastOne);
  valid->set("Rest Length Factor", 1.0,
             "Rest length of each link as a multiple of its initial (unjittered) length.",
             nonNegative);
  valid->set("Position Jitter", 0.0,
             "Each coordinate moves by a uniform random amount in [-j, j] * Spacing after the "
             "rest lengths are set, so a jittered network starts stressed.",
             nonNegative);
  valid->set("Seed", 1, "Seed of the random number generator.", atLeast<int>(0));
  return valid;
}

namespace {

/// Refuses, before allocating, a network this machine cannot hold its `share` of: an
/// allocation failing midway (or the kernel's out-of-memory killer) would say nothing the user
/// can act on.
void checkFitsInMemory(double nodes, double links, double share) {
  // A whole one-rank run's peak, per node and per link (docs/performance/memory.csv).
  constexpr double kBytesPerNode = 200, kBytesPerLink = 470;
  const double whole = kBytesPerNode * nodes + kBytesPerLink * links;
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
  const double pageSize = static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (pages <= 0 || pageSize <= 0 || share * whole <= pages * pageSize) return;
  std::ostringstream message;
  message.precision(3);
  message << "the network (" << nodes << " nodes, " << links << " links) needs about "
          << whole / 1e9 << " GB";
  if (share < 1) message << ", " << share * whole / 1e9 << " GB of it on this machine's ranks";
  message << ", more than this machine's " << pages * pageSize / 1e9 << " GB of memory";
  throw InputError::at(kOrigin, 0, message.str());
}

/// Links of the Lattice with `n` nodes along each axis (Cloth and Chain included).
double gridLinks(const GridIndex& n, bool diagonals) {
  const double nodes = static_cast<double>(n[0]) * n[1] * n[2];
  double links = 0;
  for (int a = 0; a < 3; ++a) links += nodes / n[a] * (n[a] - 1);
  if (diagonals)
    for (const auto& [u, v] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}})
      links += 2.0 * (n[u] - 1) * (n[v] - 1) * (nodes / n[u] / n[v]);
  return links;
}

GeneratorType typeOf(const Teuchos::ParameterList& generator) {
  return static_cast<GeneratorType>(Teuchos::getIntegralValue<int>(generator, "Type"));
}

/// The grid of a Chain, Cloth or Lattice, once this machine's `share` of it is known to fit
/// in its memory.
Grid gridOf(const Teuchos::ParameterList& generator, double share) {
  const auto type = typeOf(generator);
  const GridIndex n{generator.get<int>("Nodes X"),
                    type == GeneratorType::Chain ? 1 : generator.get<int>("Nodes Y"),
                    type == GeneratorType::Lattice ? generator.get<int>("Nodes Z") : 1};
  if (n[0] * n[1] > std::numeric_limits<std::int64_t>::max() / n[2]) {
    throw InputError::at(kOrigin, 0, "the grid has too many nodes to count");
  }
  const double diagonalStiffness =
      type == GeneratorType::Chain ? 0.0 : generator.get<double>("Diagonal Stiffness");
  checkFitsInMemory(static_cast<double>(n[0]) * n[1] * n[2], gridLinks(n, diagonalStiffness > 0),
                    share);
  return Grid(n, generator.get<double>("Spacing"), generator.get<double>("Stiffness"),
              diagonalStiffness);
}

/// Adds Position Jitter to the block's positions, if any: the draws of its nodes once
/// `drawsBefore` (those of the whole network's coordinates and stiffnesses) are skipped.
void jitter(const Teuchos::ParameterList& generator, std::uint64_t drawsBefore,
            NetworkBlock& block) {
  const double fraction = generator.get<double>("Position Jitter");
  if (!(fraction > 0.0)) return;
  const double amount = fraction * generator.get<double>("Spacing");
  UnitRandom random(static_cast<std::uint64_t>(generator.get<int>("Seed")));
  random.skip(drawsBefore + 3 * static_cast<std::uint64_t>(block.firstNode));
  for (double& x : block.positions) x += (2.0 * random() - 1.0) * amount;
}

/// Collective: this rank's block of a Random Network. Its coordinates are drawn node by node
/// (the draws of the nodes before skipped), its links found among every rank's points
/// (nearest_neighbours.hpp), numbered in order and dealt to the blocks of the links, and each
/// link's stiffness drawn after every coordinate, the links before it skipped.
NetworkBlock randomBlock(const Teuchos::ParameterList& generator, const Teuchos::Comm<int>& comm,
                         double machineShare) {
  const std::int64_t n = generator.get<int>("Number of Nodes");
  const std::int64_t k = std::min<std::int64_t>(generator.get<int>("Neighbours"), n - 1);
  const double stiffness = generator.get<double>("Stiffness");
  const double maxStiffness = generator.get<double>("Maximum Stiffness");
  if (maxStiffness > 0.0 && !(stiffness > 0.0 && stiffness <= maxStiffness)) {
    std::ostringstream message;
    message
        << "a log-uniform stiffness needs 0 < Stiffness <= Maximum Stiffness, found Stiffness = "
        << stiffness << " and Maximum Stiffness = " << maxStiffness;
    throw InputError::at(kOrigin, 0, message.str());
  }
  checkFitsInMemory(static_cast<double>(n), static_cast<double>(n * k), machineShare);
  const int ranks = comm.getSize(), rank = comm.getRank();
  const auto seed = static_cast<std::uint64_t>(generator.get<int>("Seed"));
  NetworkBlock block;
  block.whole.numNodes = n;
  block.firstNode = blockStart(n, ranks, rank);
  const std::int64_t numNodes = blockStart(n, ranks, rank + 1) - block.firstNode;
  const double side = generator.get<double>("Spacing") * std::cbrt(static_cast<double>(n));
  UnitRandom random(seed);
  random.skip(3 * static_cast<std::uint64_t>(block.firstNode));
  block.positions.resize(3 * numNodes);
  for (double& x : block.positions) x = side * random();

  // The pairs, numbered in order, to the blocks of the links.
  auto pairs =
      dealToLinkBlocks(nearestNeighbourPairs(block.positions, n, k, side, comm).pairs, block, comm);
  block.linkNodes.reserve(2 * pairs.size());
  block.restLength.reserve(pairs.size());
  const double factor = generator.get<double>("Rest Length Factor");
  for (const auto& [i, j, squared] : pairs) {
    block.linkNodes.insert(block.linkNodes.end(),
                           {static_cast<std::int64_t>(i), static_cast<std::int64_t>(j)});
    block.restLength.push_back(factor * std::sqrt(squared));
  }
  std::vector<std::array<double, 3>>().swap(pairs);

  block.stiffness.assign(block.restLength.size(), stiffness);
  std::uint64_t draws = 3 * static_cast<std::uint64_t>(n);
  if (maxStiffness > 0.0) {
    UnitRandom draw(seed);
    draw.skip(draws + static_cast<std::uint64_t>(block.firstLink));
    const double logMin = std::log(stiffness);
    const double logRange = std::log(maxStiffness) - logMin;
    for (double& s : block.stiffness) s = std::exp(logMin + draw() * logRange);
    draws += static_cast<std::uint64_t>(block.whole.numLinks);
  }
  block.velocities.assign(3 * numNodes, 0.0);
  block.masses.assign(numNodes, 1.0);
  jitter(generator, draws, block);
  return block;
}

}  // namespace

NetworkBlock generateGridBlock(const Teuchos::ParameterList& generator, int ranks, int rank,
                               double machineShare) {
  if (typeOf(generator) == GeneratorType::RandomNetwork)
    throw std::invalid_argument("generateGridBlock: a Random Network is built by generateBlock");
  const Grid grid = gridOf(generator, machineShare);
  NetworkBlock block;
  block.whole.numNodes = grid.numNodes();
  block.whole.numLinks = grid.numLinks();
  block.firstNode = blockStart(grid.numNodes(), ranks, rank);
  block.firstLink = blockStart(grid.numLinks(), ranks, rank);
  const std::int64_t numNodes = blockStart(grid.numNodes(), ranks, rank + 1) - block.firstNode;
  const std::int64_t numLinks = blockStart(grid.numLinks(), ranks, rank + 1) - block.firstLink;
  block.positions.reserve(3 * numNodes);
  for (std::int64_t a = 0; a < numNodes; ++a) {
    const auto x = grid.position(block.firstNode + a);
    block.positions.insert(block.positions.end(), x.begin(), x.end());
  }
  block.velocities.assign(3 * numNodes, 0.0);
  block.masses.assign(numNodes, 1.0);
  block.linkNodes.reserve(2 * numLinks);
  block.stiffness.reserve(numLinks);
  block.restLength.reserve(numLinks);
  const double factor = generator.get<double>("Rest Length Factor");
  for (std::int64_t e = 0; e < numLinks; ++e) {
    const auto link = grid.link(block.firstLink + e);
    block.linkNodes.insert(block.linkNodes.end(), {link.i, link.j});
    block.stiffness.push_back(link.stiffness);
    const auto xi = grid.position(link.i), xj = grid.position(link.j);
    double squared = 0.0;
    for (std::int64_t axis = 0; axis < 3; ++axis) {
      const double d = xi[axis] - xj[axis];
      squared += d * d;
    }
    block.restLength.push_back(factor * std::sqrt(squared));
  }
  jitter(generator, 0, block);
  return block;
}

NetworkBlock generateBlock(const Teuchos::ParameterList& generator, const Teuchos::Comm<int>& comm,
                           double machineShare) {
  if (typeOf(generator) == GeneratorType::RandomNetwork)
    return randomBlock(generator, comm, machineShare);
  return generateGridBlock(generator, comm.getSize(), comm.getRank(), machineShare);
}

Network generateNetwork(const Teuchos::ParameterList& generator) {
  Network network;
  moveArrays(generateBlock(generator, Teuchos::SerialComm<int>()), network);
  network.check("generator");
  return network;
}

}  // namespace hooke::io
