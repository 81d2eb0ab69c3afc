#include "hooke/io/generators.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "hooke/core/error.hpp"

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

Network withNodes(std::int64_t numNodes) {
  Network network;
  network.positions.assign(3 * numNodes, 0.0);
  network.velocities.assign(3 * numNodes, 0.0);
  network.masses.assign(numNodes, 1.0);
  return network;
}

void addLink(Network& network, std::int64_t i, std::int64_t j, double stiffness) {
  network.linkNodes.push_back(i);
  network.linkNodes.push_back(j);
  network.stiffness.push_back(stiffness);
}

double squaredDistance(const std::vector<double>& x, std::int64_t i, std::int64_t j) {
  double sum = 0.0;
  for (std::int64_t axis = 0; axis < 3; ++axis) {
    const double d = x[3 * i + axis] - x[3 * j + axis];
    sum += d * d;
  }
  return sum;
}

void setRestLengths(Network& network, double factor) {
  network.restLength.resize(network.stiffness.size());
  for (std::size_t l = 0; l < network.restLength.size(); ++l) {
    network.restLength[l] =
        factor * std::sqrt(squaredDistance(network.positions, network.linkNodes[2 * l],
                                           network.linkNodes[2 * l + 1]));
  }
}

void jitter(Network& network, double amount, UnitRandom& random) {
  for (double& x : network.positions) {
    x += (2.0 * random() - 1.0) * amount;
  }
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

/// The pairs (i, j), i < j, sorted, where j is among the k nearest points to i or i among the k
/// nearest to j; ties go to the lower index. Points are binned into a uniform grid of cells that
/// hold about k/2 points each, and each search grows ring by ring around the point's cell until no
/// unsearched cell can hold a nearer point, which keeps the cost near O(N k) instead of O(N^2).
std::vector<std::pair<std::int64_t, std::int64_t>> nearestNeighbourPairs(
    const std::vector<double>& x, std::int64_t numPoints, std::int64_t k, double side) {
  const double pointsPerCell = std::max(1.0, 0.5 * static_cast<double>(k));
  const std::int64_t g = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::cbrt(static_cast<double>(numPoints) / pointsPerCell)));
  const double cellSize = side / static_cast<double>(g);
  const auto cellIndex = [&](std::int64_t point) {
    GridIndex cell;
    for (std::int64_t axis = 0; axis < 3; ++axis) {
      cell[axis] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(x[3 * point + axis] / cellSize), 0, g - 1);
    }
    return cell;
  };
  const auto cellId = [g](const GridIndex& cell) { return cell[0] + g * (cell[1] + g * cell[2]); };

  // Counting sort of the points by cell: cell c holds members[cellStart[c] .. cellStart[c+1]).
  std::vector<std::int64_t> cellStart(g * g * g + 1, 0);
  for (std::int64_t p = 0; p < numPoints; ++p) {
    ++cellStart[cellId(cellIndex(p)) + 1];
  }
  for (std::size_t c = 1; c < cellStart.size(); ++c) {
    cellStart[c] += cellStart[c - 1];
  }
  std::vector<std::int64_t> members(numPoints);
  std::vector<std::int64_t> fill(cellStart.begin(), cellStart.end() - 1);
  for (std::int64_t p = 0; p < numPoints; ++p) {
    members[fill[cellId(cellIndex(p))]++] = p;
  }

  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  pairs.reserve(numPoints * k);
  std::vector<std::pair<double, std::int64_t>> candidates;
  for (std::int64_t p = 0; p < numPoints; ++p) {
    const GridIndex c = cellIndex(p);
    candidates.clear();
    for (std::int64_t r = 0;; ++r) {
      GridIndex lo;
      GridIndex hi;
      // Every unsearched point lies beyond a face of the searched block that has cells behind it.
      double reach = std::numeric_limits<double>::infinity();
      for (std::int64_t axis = 0; axis < 3; ++axis) {
        lo[axis] = std::max<std::int64_t>(0, c[axis] - r);
        hi[axis] = std::min<std::int64_t>(g - 1, c[axis] + r);
        const double coordinate = x[3 * p + axis];
        if (lo[axis] > 0) {
          reach = std::min(reach, coordinate - static_cast<double>(lo[axis]) * cellSize);
        }
        if (hi[axis] < g - 1) {
          reach = std::min(reach, static_cast<double>(hi[axis] + 1) * cellSize - coordinate);
        }
      }
      GridIndex cell;
      for (cell[2] = lo[2]; cell[2] <= hi[2]; ++cell[2]) {
        for (cell[1] = lo[1]; cell[1] <= hi[1]; ++cell[1]) {
          for (cell[0] = lo[0]; cell[0] <= hi[0]; ++cell[0]) {
            const std::int64_t ring = std::max(
                {std::abs(cell[0] - c[0]), std::abs(cell[1] - c[1]), std::abs(cell[2] - c[2])});
            if (ring != r) {
              continue;  // searched in an earlier ring
            }
            const std::int64_t id = cellId(cell);
            for (std::int64_t m = cellStart[id]; m < cellStart[id + 1]; ++m) {
              if (members[m] != p) {
                candidates.emplace_back(squaredDistance(x, p, members[m]), members[m]);
              }
            }
          }
        }
      }
      if (static_cast<std::int64_t>(candidates.size()) >= k) {
        std::nth_element(candidates.begin(), candidates.begin() + (k - 1), candidates.end());
        if (candidates[k - 1].first <= reach * reach) {
          break;
        }
      }
    }
    for (std::int64_t i = 0; i < k; ++i) {
      const std::int64_t q = candidates[i].second;
      pairs.emplace_back(std::min(p, q), std::max(p, q));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

Network randomNetwork(std::int64_t numNodes, std::int64_t neighbours, double spacing,
                      double stiffness, double maxStiffness, UnitRandom& random) {
  if (maxStiffness > 0.0 && !(stiffness > 0.0 && stiffness <= maxStiffness)) {
    std::ostringstream message;
    message
        << "a log-uniform stiffness needs 0 < Stiffness <= Maximum Stiffness, found Stiffness = "
        << stiffness << " and Maximum Stiffness = " << maxStiffness;
    throw InputError::at(kOrigin, 0, message.str());
  }
  Network network = withNodes(numNodes);
  const double side = spacing * std::cbrt(static_cast<double>(numNodes));
  for (double& x : network.positions) {
    x = side * random();
  }
  for (const auto& [i, j] : nearestNeighbourPairs(network.positions, numNodes,
                                                  std::min(neighbours, numNodes - 1), side)) {
    addLink(network, i, j, stiffness);
  }
  if (maxStiffness > 0.0) {
    const double logMin = std::log(stiffness);
    const double logRange = std::log(maxStiffness) - logMin;
    for (double& s : network.stiffness) {
      s = std::exp(logMin + random() * logRange);
    }
  }
  return network;
}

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

}  // namespace

bool generatesInBlocks(const Teuchos::ParameterList& generator) {
  return typeOf(generator) != GeneratorType::RandomNetwork;
}

NetworkBlock generateBlock(const Teuchos::ParameterList& generator, int ranks, int rank,
                           double machineShare) {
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
  if (const double jitter = generator.get<double>("Position Jitter"); jitter > 0.0) {
    const double amount = jitter * generator.get<double>("Spacing");
    UnitRandom random(static_cast<std::uint64_t>(generator.get<int>("Seed")));
    random.skip(3 * static_cast<std::uint64_t>(block.firstNode));
    for (double& x : block.positions) x += (2.0 * random() - 1.0) * amount;
  }
  return block;
}

Network generateNetwork(const Teuchos::ParameterList& generator) {
  Network network;
  if (generatesInBlocks(generator)) {
    moveArrays(generateBlock(generator, 1, 0), network);
  } else {
    const double nodes = generator.get<int>("Number of Nodes");
    checkFitsInMemory(nodes, nodes * generator.get<int>("Neighbours"), 1.0);
    UnitRandom random(static_cast<std::uint64_t>(generator.get<int>("Seed")));
    network = randomNetwork(generator.get<int>("Number of Nodes"), generator.get<int>("Neighbours"),
                            generator.get<double>("Spacing"), generator.get<double>("Stiffness"),
                            generator.get<double>("Maximum Stiffness"), random);
    setRestLengths(network, generator.get<double>("Rest Length Factor"));
    if (const double amount = generator.get<double>("Position Jitter"); amount > 0.0)
      jitter(network, amount * generator.get<double>("Spacing"), random);
  }
  network.check("generator");
  return network;
}

}  // namespace hooke::io
