#include "hooke/network/network.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <functional>

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/core/hash.hpp"
#include "hooke/network/network_block.hpp"

namespace hooke {

namespace {

// Shortest text that reads back as the same double, so a message shows exactly what was stored.
std::string toText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void checkSize(const std::string& origin, const char* what, std::size_t actual,
               std::int64_t expected, const std::string& why) {
  if (static_cast<std::int64_t>(actual) != expected) {
    throw InputError::at(origin, 0,
                         "network has " + std::to_string(actual) + " " + what + ", expected " +
                             std::to_string(expected) + " (" + why + ")");
  }
}

void checkNodeVector(const std::string& origin, const std::vector<double>& values,
                     std::int64_t firstNode, const char* what) {
  static const char* const kAxes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError::at(origin, 0,
                           "node " + std::to_string(firstNode + static_cast<std::int64_t>(i / 3)) +
                               " has " + what + " " + kAxes[i % 3] + " = " + toText(values[i]) +
                               ", which is not finite");
    }
  }
}

/// Network::check's rules for the values of nodes firstNode, firstNode + 1, ... and links
/// firstLink, ... of a network of `numNodes` nodes (`arrays`: a Network or a NetworkBlock), as
/// checks in the order they are made: every position, every velocity, every mass, every link.
template <class Arrays>
std::array<std::function<void()>, 4> valueChecks(const std::string& origin, const Arrays& arrays,
                                                 std::int64_t firstNode, std::int64_t firstLink,
                                                 std::int64_t numNodes) {
  const auto masses = [&, firstNode] {
    for (std::size_t a = 0; a < arrays.masses.size(); ++a) {
      const double mass = arrays.masses[a];
      // Written so that NaN fails too.
      if (!(mass > 0.0 && std::isfinite(mass))) {
        throw InputError::at(origin, 0,
                             "node " + std::to_string(firstNode + static_cast<std::int64_t>(a)) +
                                 " has mass " + toText(mass) +
                                 "; masses must be positive and finite");
      }
    }
  };
  const auto links = [&, firstLink, numNodes] {
    const auto& linkNodes = arrays.linkNodes;
    const auto& stiffness = arrays.stiffness;
    const auto& restLength = arrays.restLength;
    for (std::size_t e = 0; e < stiffness.size(); ++e) {
      const std::string link = "link " + std::to_string(firstLink + static_cast<std::int64_t>(e));
      const std::int64_t i = linkNodes[2 * e];
      const std::int64_t j = linkNodes[2 * e + 1];
      for (const std::int64_t node : {i, j}) {
        if (node < 0 || node >= numNodes) {
          throw InputError::at(origin, 0,
                               link + " refers to node " + std::to_string(node) +
                                   ", outside the valid range [0, " + std::to_string(numNodes) +
                                   ")");
        }
      }
      if (i == j) {
        throw InputError::at(origin, 0, link + " joins node " + std::to_string(i) + " to itself");
      }
      if (!(stiffness[e] >= 0.0 && std::isfinite(stiffness[e]))) {
        throw InputError::at(origin, 0,
                             link + " has stiffness " + toText(stiffness[e]) +
                                 "; stiffness must be non-negative and finite");
      }
      if (!(restLength[e] >= 0.0 && std::isfinite(restLength[e]))) {
        throw InputError::at(origin, 0,
                             link + " has rest length " + toText(restLength[e]) +
                                 "; rest lengths must be non-negative and finite");
      }
    }
  };
  return {[&, firstNode] { checkNodeVector(origin, arrays.positions, firstNode, "position"); },
          [&, firstNode] { checkNodeVector(origin, arrays.velocities, firstNode, "velocity"); },
          masses, links};
}

}  // namespace

double Network::positionScale() const {
  double largest = 0.0;
  for (double x : positions) largest = std::max(largest, std::abs(x));
  return std::max(lengthScale(), largest);
}

double Network::linkLengthScale() const {
  std::vector<double> lengths;
  for (std::int64_t l = 0; l < numLinks(); ++l) {
    double squared = 0;
    for (int a = 0; a < 3; ++a) {
      const double d =
          positions[3 * linkNodes[2 * l + 1] + a] - positions[3 * linkNodes[2 * l] + a];
      squared += d * d;
    }
    if (squared > 0) lengths.push_back(std::sqrt(squared));
  }
  if (lengths.empty()) {
    const double size = lengthScale();
    return size > 0 ? size : 1.0;
  }
  const auto middle = lengths.begin() + lengths.size() / 2;
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

Network::Bounds Network::bounds() const {
  Bounds box;
  for (std::size_t k = 0; 3 * k < positions.size(); ++k)
    for (std::size_t axis = 0; axis < 3; ++axis) {
      box.low[axis] = std::min(box.low[axis], positions[3 * k + axis]);
      box.high[axis] = std::max(box.high[axis], positions[3 * k + axis]);
    }
  return box;
}

double Network::lengthScale() const {
  if (positions.size() < 2 * 3) return 0.0;  // one node or none: no extent
  const Bounds box = bounds();
  double squared = 0.0;
  for (std::size_t axis = 0; axis < 3; ++axis)
    squared += (box.high[axis] - box.low[axis]) * (box.high[axis] - box.low[axis]);
  return std::sqrt(squared);
}

std::uint64_t Network::fingerprint() const {
  const auto mix = [](const auto& v, std::uint64_t hash) {
    return fnv1a(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]), hash);
  };
  std::uint64_t hash = fnv1a(nullptr, 0);
  hash = mix(linkNodes, hash);
  hash = mix(stiffness, hash);
  hash = mix(restLength, hash);
  hash = mix(masses, hash);
  // A planar run holds z at 0: its state is not a 3-D run's. Only then mixed in, so the
  // checkpoints of 3-D runs keep their fingerprints.
  if (dimension != 3) hash = fnv1a(reinterpret_cast<const char*>(&dimension), sizeof(int), hash);
  return hash;
}

NetworkInfo describe(const Network& network) {
  NetworkInfo info = shapeOf(network);
  info.bounds = network.bounds();
  info.lengthScale = network.lengthScale();
  info.positionScale = network.positionScale();
  info.linkLengthScale = network.linkLengthScale();
  info.fingerprint = network.fingerprint();
  return info;
}

void Network::check(const std::string& origin) const {
  const std::int64_t n = numNodes();
  const std::int64_t m = numLinks();
  if (n == 0)
    throw InputError::at(origin, 0, "the network has no nodes: there is nothing to simulate");
  const std::string perNode = "3 per node for " + std::to_string(n) + " nodes";
  checkSize(origin, "position values", positions.size(), 3 * n, perNode);
  checkSize(origin, "velocity values", velocities.size(), 3 * n, perNode);
  checkSize(origin, "link node indices", linkNodes.size(), 2 * m,
            "2 per link for " + std::to_string(m) + " links");
  checkSize(origin, "rest lengths", restLength.size(), m, "one per link, as many as stiffnesses");

  for (const auto& check : valueChecks(origin, *this, 0, 0, n)) check();
  std::int64_t next = 0;
  for (const auto& structure : structures) {
    if (structure.firstNode != next || structure.numNodes <= 0)
      throw InputError::at(origin, 0,
                           "structure '" + structure.name + "' holds nodes [" +
                               std::to_string(structure.firstNode) + ", " +
                               std::to_string(structure.firstNode + structure.numNodes) +
                               "), not the next ones from node " + std::to_string(next));
    next += structure.numNodes;
  }
  if (!structures.empty() && next != numStructureNodes())
    throw InputError::at(origin, 0,
                         "the structures hold " + std::to_string(next) + " nodes, not the " +
                             std::to_string(numStructureNodes()) + " structure nodes");
}

void checkBlock(const NetworkBlock& block, const std::string& origin,
                const Teuchos::Comm<int>& comm) {
  // Each check over every rank before the next, so that the error is the one the whole
  // network's check would raise.
  for (const auto& check :
       valueChecks(origin, block, block.firstNode, block.firstLink, block.whole.numNodes))
    everyRankOrThrow(comm, check);
}

}  // namespace hooke
