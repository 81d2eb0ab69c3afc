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

/// Visits every node of an n[0] x n[1] x n[2] grid in id order, x fastest.
template <class Visit>
void forEachGridNode(const GridIndex& n, Visit&& visit) {
  std::int64_t id = 0;
  for (std::int64_t iz = 0; iz < n[2]; ++iz) {
    for (std::int64_t iy = 0; iy < n[1]; ++iy) {
      for (std::int64_t ix = 0; ix < n[0]; ++ix) {
        visit(id++, GridIndex{ix, iy, iz});
      }
    }
  }
}

/// The Lattice, which with n[2] = 1 is the Cloth and with n[1] = n[2] = 1 the Chain.
Network gridNetwork(const GridIndex& n, double spacing, double stiffness,
                    double diagonalStiffness) {
  if (n[0] * n[1] > std::numeric_limits<std::int64_t>::max() / n[2]) {
    throw InputError::at(kOrigin, 0, "the grid has too many nodes to count");
  }
  Network network = withNodes(n[0] * n[1] * n[2]);
  const GridIndex stride{1, n[0], n[0] * n[1]};
  forEachGridNode(n, [&](std::int64_t id, const GridIndex& index) {
    for (std::int64_t axis = 0; axis < 3; ++axis) {
      network.positions[3 * id + axis] = spacing * static_cast<double>(index[axis]);
    }
  });

  for (std::int64_t axis = 0; axis < 3; ++axis) {
    forEachGridNode(n, [&](std::int64_t id, const GridIndex& index) {
      if (index[axis] + 1 < n[axis]) {
        addLink(network, id, id + stride[axis], stiffness);
      }
    });
  }
  if (diagonalStiffness > 0.0) {
    // Edge axes (u, v) of the faces normal to z, y and x.
    const std::array<std::pair<std::int64_t, std::int64_t>, 3> faces{{{0, 1}, {0, 2}, {1, 2}}};
    for (const auto& face : faces) {
      // Named copies: lambdas cannot capture structured bindings before C++20.
      const std::int64_t u = face.first;
      const std::int64_t v = face.second;
      forEachGridNode(n, [&](std::int64_t a, const GridIndex& index) {
        if (index[u] + 1 < n[u] && index[v] + 1 < n[v]) {
          addLink(network, a, a + stride[u] + stride[v], diagonalStiffness);
          addLink(network, a + stride[u], a + stride[v], diagonalStiffness);
        }
      });
    }
  }
  return network;
}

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

/// Refuses, before allocating, a network this machine cannot hold: an allocation failing
/// midway (or the kernel's out-of-memory killer) would say nothing the user can act on.
void checkFitsInMemory(double nodes, double links) {
  // A whole one-rank run's peak, per node and per link (docs/performance/memory.csv).
  constexpr double kBytesPerNode = 200, kBytesPerLink = 470;
  const double needed = kBytesPerNode * nodes + kBytesPerLink * links;
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
  const double pageSize = static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (pages <= 0 || pageSize <= 0 || needed <= pages * pageSize) return;
  std::ostringstream message;
  message.precision(3);
  message << "the network (" << nodes << " nodes, " << links << " links) needs about "
          << needed / 1e9 << " GB, more than this machine's " << pages * pageSize / 1e9
          << " GB of memory";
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

Network generateNetwork(const Teuchos::ParameterList& generator) {
  const auto type = static_cast<GeneratorType>(Teuchos::getIntegralValue<int>(generator, "Type"));
  const std::int64_t nx = generator.get<int>("Nodes X");
  const std::int64_t ny = generator.get<int>("Nodes Y");
  const std::int64_t nz = generator.get<int>("Nodes Z");
  const double spacing = generator.get<double>("Spacing");
  const double stiffness = generator.get<double>("Stiffness");
  const double diagonalStiffness = generator.get<double>("Diagonal Stiffness");
  UnitRandom random(static_cast<std::uint64_t>(generator.get<int>("Seed")));

  const GridIndex grid = {nx, type == GeneratorType::Chain ? 1 : ny,
                          type == GeneratorType::Lattice ? nz : 1};
  if (type == GeneratorType::RandomNetwork) {
    const double nodes = generator.get<int>("Number of Nodes");
    checkFitsInMemory(nodes, nodes * generator.get<int>("Neighbours"));
  } else {
    checkFitsInMemory(static_cast<double>(grid[0]) * grid[1] * grid[2],
                      gridLinks(grid, type != GeneratorType::Chain && diagonalStiffness > 0));
  }

  Network network;
  switch (type) {
    case GeneratorType::Chain:
      network = gridNetwork({nx, 1, 1}, spacing, stiffness, 0.0);
      break;
    case GeneratorType::Cloth:
      network = gridNetwork({nx, ny, 1}, spacing, stiffness, diagonalStiffness);
      break;
    case GeneratorType::Lattice:
      network = gridNetwork({nx, ny, nz}, spacing, stiffness, diagonalStiffness);
      break;
    case GeneratorType::RandomNetwork:
      network =
          randomNetwork(generator.get<int>("Number of Nodes"), generator.get<int>("Neighbours"),
                        spacing, stiffness, generator.get<double>("Maximum Stiffness"), random);
      break;
  }
  setRestLengths(network, generator.get<double>("Rest Length Factor"));
  const double positionJitter = generator.get<double>("Position Jitter");
  if (positionJitter > 0.0) {
    jitter(network, positionJitter * spacing, random);
  }
  network.check("generator");
  return network;
}

}  // namespace hooke::io
