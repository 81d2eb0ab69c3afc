#include "hooke/network/network_part.hpp"

#include "hooke/core/collective.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hooke {

namespace {

/// Every field of a structure and of a network's description, in one order, for both ways
/// (Writer and Reader).
template <class Archive, class S>
void structureFields(Archive& bytes, S& structure) {
  bytes(structure.name);
  bytes(structure.firstNode);
  bytes(structure.numNodes);
  bytes(structure.effectFiles);
}

template <class Archive, class I>
void infoFields(Archive& bytes, I& info) {
  bytes(info.numNodes);
  bytes(info.numLinks);
  bytes(info.numMassivePoints);
  bytes(info.dimension);
  bytes(info.bounds);
  bytes(info.lengthScale);
  bytes(info.positionScale);
  bytes(info.linkLengthScale);
  bytes(info.fingerprint);
  bytes(info.structures);
  bytes(info.nodeGroups);
}

/// NetworkInfo as bytes: numbers as they lie in memory (every rank runs the same build),
/// containers after their sizes.
struct Writer {
  std::vector<char> data;

  template <class T>
  void operator()(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    data.insert(data.end(), p, p + sizeof value);
  }
  void operator()(const std::string& text) {
    (*this)(static_cast<std::uint64_t>(text.size()));
    data.insert(data.end(), text.begin(), text.end());
  }
  void operator()(const std::vector<std::int64_t>& values) {
    (*this)(static_cast<std::uint64_t>(values.size()));
    for (const auto v : values) (*this)(v);
  }
  void operator()(const std::vector<Structure>& structures) {
    (*this)(static_cast<std::uint64_t>(structures.size()));
    for (const auto& structure : structures) structureFields(*this, structure);
  }
  template <class V>
  void operator()(const std::map<std::string, V>& entries) {
    (*this)(static_cast<std::uint64_t>(entries.size()));
    for (const auto& [key, value] : entries) {
      (*this)(key);
      (*this)(value);
    }
  }
};

struct Reader {
  const std::vector<char>& data;
  size_t at = 0;

  template <class T>
  void operator()(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(&value, data.data() + at, sizeof value);
    at += sizeof value;
  }
  std::uint64_t size() {
    std::uint64_t count = 0;
    (*this)(count);
    return count;
  }
  void operator()(std::string& text) {
    const auto count = size();
    text.assign(data.data() + at, count);
    at += count;
  }
  void operator()(std::vector<std::int64_t>& values) {
    values.resize(size());
    for (auto& v : values) (*this)(v);
  }
  void operator()(std::vector<Structure>& structures) {
    structures.resize(size());
    for (auto& structure : structures) structureFields(*this, structure);
  }
  template <class V>
  void operator()(std::map<std::string, V>& entries) {
    for (auto count = size(); count > 0; --count) {
      std::string key;
      (*this)(key);
      (*this)(entries[key]);
    }
  }
};

/// Indices 0 ... count - 1 grouped by `key`, in increasing order within each group:
/// members[start[p]] ... members[start[p + 1] - 1] are those of group p.
struct Groups {
  std::vector<std::int64_t> start, members;
};

}  // namespace

std::int64_t NetworkPart::place(GlobalOrdinal node) const {
  if (!indexed_) throw std::logic_error("NetworkPart::place before index()");
  if (places_.empty()) {
    const bool in = !nodes.empty() && node >= nodes.front() && node <= nodes.back();
    return in ? node - nodes.front() : -1;
  }
  const auto it = places_.find(node);
  return it == places_.end() ? -1 : it->second;
}

void NetworkPart::index() {
  places_.clear();
  // Every link end and stencil node of the rank is looked up: bisection costs a tenth of a
  // second on a 40^3 lattice.
  if (!nodes.empty() &&
      nodes.back() - nodes.front() + 1 != static_cast<GlobalOrdinal>(nodes.size())) {
    places_.reserve(nodes.size());
    for (size_t a = 0; a < nodes.size(); ++a)
      places_.emplace(nodes[a], static_cast<std::int64_t>(a));
  }
  indexed_ = true;
}

NetworkInfo shareInfo(const Network& global, const Comm& comm) {
  Writer out;
  if (comm.getRank() == 0) {
    const NetworkInfo described = describe(global);
    infoFields(out, described);
  }
  broadcastVector(comm, out.data);
  NetworkInfo info;
  Reader in{out.data};
  infoFields(in, info);
  return info;
}

NetworkPart dealNetwork(const Network& global, const std::vector<int>& owner, const Comm& comm) {
  NetworkPart mine;
  if (comm.getRank() != 0) {
    receiveVector(comm, 0, mine.nodes);
    receiveVector(comm, 0, mine.positions);
    receiveVector(comm, 0, mine.velocities);
    receiveVector(comm, 0, mine.masses);
    receiveVector(comm, 0, mine.links);
    receiveVector(comm, 0, mine.linkNodes);
    receiveVector(comm, 0, mine.stiffness);
    receiveVector(comm, 0, mine.restLength);
    mine.index();
    return mine;
  }
  const int ranks = comm.getSize();
  // Each node once, under its owner; each link under the owners of its ends (twice when cut).
  Groups nodes, links;
  nodes.start.assign(ranks + 1, 0);
  links.start.assign(ranks + 1, 0);
  const auto ends = [&](std::int64_t l) {
    const int p = owner[global.linkNodes[2 * l]], q = owner[global.linkNodes[2 * l + 1]];
    return std::make_pair(p, q);
  };
  for (std::int64_t k = 0; k < global.numNodes(); ++k) ++nodes.start[owner[k] + 1];
  for (std::int64_t l = 0; l < global.numLinks(); ++l) {
    const auto [p, q] = ends(l);
    ++links.start[p + 1];
    if (q != p) ++links.start[q + 1];
  }
  for (int p = 0; p < ranks; ++p) {
    nodes.start[p + 1] += nodes.start[p];
    links.start[p + 1] += links.start[p];
  }
  nodes.members.resize(nodes.start[ranks]);
  links.members.resize(links.start[ranks]);
  std::vector<std::int64_t> nextNode(nodes.start.begin(), nodes.start.end() - 1),
      nextLink(links.start.begin(), links.start.end() - 1);
  for (std::int64_t k = 0; k < global.numNodes(); ++k) nodes.members[nextNode[owner[k]]++] = k;
  for (std::int64_t l = 0; l < global.numLinks(); ++l) {
    const auto [p, q] = ends(l);
    links.members[nextLink[p]++] = l;
    if (q != p) links.members[nextLink[q]++] = l;
  }
  const auto partOf = [&](int p) {
    NetworkPart part;
    const auto numNodes = nodes.start[p + 1] - nodes.start[p];
    const auto numLinks = links.start[p + 1] - links.start[p];
    part.nodes.reserve(numNodes);
    part.masses.reserve(numNodes);
    part.positions.reserve(3 * numNodes);
    part.velocities.reserve(3 * numNodes);
    part.links.reserve(numLinks);
    part.linkNodes.reserve(2 * numLinks);
    part.stiffness.reserve(numLinks);
    part.restLength.reserve(numLinks);
    for (std::int64_t e = nodes.start[p]; e < nodes.start[p + 1]; ++e) {
      const std::int64_t k = nodes.members[e];
      part.nodes.push_back(k);
      part.masses.push_back(global.masses[k]);
      for (int c = 0; c < 3; ++c) {
        part.positions.push_back(global.positions[3 * k + c]);
        part.velocities.push_back(global.velocities[3 * k + c]);
      }
    }
    for (std::int64_t e = links.start[p]; e < links.start[p + 1]; ++e) {
      const std::int64_t l = links.members[e];
      part.links.push_back(l);
      part.linkNodes.push_back(global.linkNodes[2 * l]);
      part.linkNodes.push_back(global.linkNodes[2 * l + 1]);
      part.stiffness.push_back(global.stiffness[l]);
      part.restLength.push_back(global.restLength[l]);
    }
    part.index();
    return part;
  };
  for (int p = 1; p < ranks; ++p) {
    const NetworkPart part = partOf(p);
    sendVector(comm, part.nodes, p);
    sendVector(comm, part.positions, p);
    sendVector(comm, part.velocities, p);
    sendVector(comm, part.masses, p);
    sendVector(comm, part.links, p);
    sendVector(comm, part.linkNodes, p);
    sendVector(comm, part.stiffness, p);
    sendVector(comm, part.restLength, p);
  }
  return partOf(0);
}

}  // namespace hooke
