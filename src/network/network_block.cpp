#include "hooke/network/network_block.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/hash.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <array>
#include <cmath>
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

/// The `total / 2`-th smallest (from 0) of every rank's `lengths`, all positive (so ordered as
/// their bits are): nth_element's middle of the lengths of the whole, a byte of its bits a
/// round, from the highest; NaN when there are none.
double middleLength(const std::vector<double>& lengths, const Teuchos::Comm<int>& comm) {
  long long total = 0;
  const auto count = static_cast<long long>(lengths.size());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, count, Teuchos::outArg(total));
  if (total == 0) return NAN;
  long long wanted = total / 2;
  std::uint64_t prefix = 0;
  for (int shift = 56; shift >= 0; shift -= 8) {
    const std::uint64_t above = shift == 56 ? 0 : ~std::uint64_t{0} << (shift + 8);
    std::array<long long, 256> mine{}, all{};
    for (const double length : lengths) {
      std::uint64_t bits;
      std::memcpy(&bits, &length, sizeof bits);
      if ((bits & above) == prefix) ++mine[(bits >> shift) & 255];
    }
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 256, mine.data(), all.data());
    std::uint64_t byte = 0;
    while (wanted >= all[byte]) wanted -= all[byte++];
    prefix |= byte << shift;
  }
  double middle;
  std::memcpy(&middle, &prefix, sizeof middle);
  return middle;
}

/// FNV-1a over the ranks' `values` in rank order, from `hash`: that of the whole array.
template <class T>
std::uint64_t hashInTurn(const std::vector<T>& values, std::uint64_t hash,
                         const Teuchos::Comm<int>& comm) {
  const int rank = comm.getRank(), ranks = comm.getSize();
  auto passed = static_cast<long long>(hash);
  if (rank > 0) Teuchos::receive(comm, rank - 1, &passed);
  passed =
      static_cast<long long>(fnv1a(reinterpret_cast<const char*>(values.data()),
                                   values.size() * sizeof(T), static_cast<std::uint64_t>(passed)));
  if (rank + 1 < ranks) Teuchos::send(comm, passed, rank + 1);
  Teuchos::broadcast(comm, ranks - 1, &passed);
  return static_cast<std::uint64_t>(passed);
}

}  // namespace

std::int64_t blockStart(std::int64_t count, int ranks, int rank) {
  const std::int64_t each = count / ranks, more = count % ranks;
  return rank * each + std::min<std::int64_t>(rank, more);
}

int blockHolder(std::int64_t item, std::int64_t count, int ranks) {
  const std::int64_t each = count / ranks, more = count % ranks;
  const std::int64_t longer = more * (each + 1);  // items of the ranks that hold one more
  return static_cast<int>(item < longer ? item / (each + 1) : more + (item - longer) / each);
}

NetworkInfo shapeOf(const Network& global) {
  NetworkInfo shape;
  shape.numNodes = global.numNodes();
  shape.numLinks = global.numLinks();
  shape.numMassivePoints = global.numMassivePoints;
  shape.dimension = global.dimension;
  shape.structures = global.structures;
  shape.nodeGroups = global.nodeGroups;
  return shape;
}

std::vector<std::array<double, 3>> dealToLinkBlocks(std::vector<std::array<double, 3>> links,
                                                    NetworkBlock& block,
                                                    const Teuchos::Comm<int>& comm) {
  const int ranks = comm.getSize();
  const auto found = static_cast<long long>(links.size());
  long long upTo = 0, numLinks = 0;
  Teuchos::scan(comm, Teuchos::REDUCE_SUM, found, Teuchos::outArg(upTo));
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, found, Teuchos::outArg(numLinks));
  std::vector<long long> counts(ranks, 0);
  for (long long link = upTo - found; link < upTo; ++link)
    ++counts[blockHolder(link, numLinks, ranks)];
  block.whole.numLinks = numLinks;
  block.firstLink = blockStart(numLinks, ranks, comm.getRank());
  return allToAll(comm, std::move(links), counts);
}

void broadcastInfo(NetworkInfo& info, const Teuchos::Comm<int>& comm) {
  Writer out;
  if (comm.getRank() == 0) infoFields(out, info);
  broadcastVector(comm, out.data);
  if (comm.getRank() == 0) return;
  info = NetworkInfo();
  Reader in{out.data};
  infoFields(in, info);
}

namespace {

/// scatterBlocks, `global` let go on rank 0 (`release`) or copied from.
NetworkBlock scattered(const Network& global, Network* release, const Teuchos::Comm<int>& comm) {
  const int rank = comm.getRank(), ranks = comm.getSize();
  NetworkBlock block;
  if (rank == 0) block.whole = shapeOf(global);
  broadcastInfo(block.whole, comm);
  const auto n = block.whole.numNodes, m = block.whole.numLinks;
  block.firstNode = blockStart(n, ranks, rank);
  block.firstLink = blockStart(m, ranks, rank);
  if (rank != 0) {
    receiveVector(comm, 0, block.positions);
    receiveVector(comm, 0, block.velocities);
    receiveVector(comm, 0, block.masses);
    receiveVector(comm, 0, block.linkNodes);
    receiveVector(comm, 0, block.stiffness);
    receiveVector(comm, 0, block.restLength);
    return block;
  }
  // Rank p's part of an array of `width` values an item.
  const auto send = [&](const auto& values, std::int64_t count, int width, int p) {
    const auto begin = width * blockStart(count, ranks, p);
    sendVector(comm, values.data() + begin, width * blockStart(count, ranks, p + 1) - begin, p);
  };
  for (int p = 1; p < ranks; ++p) {
    send(global.positions, n, 3, p);
    send(global.velocities, n, 3, p);
    send(global.masses, n, 1, p);
    send(global.linkNodes, m, 2, p);
    send(global.stiffness, m, 1, p);
    send(global.restLength, m, 1, p);
  }
  // Rank 0's block is the arrays' start: on one rank, the arrays themselves.
  const auto keep = [&](auto whole, auto mine, std::int64_t count, int width) {
    const auto end = width * blockStart(count, ranks, 1);
    if (release) {
      block.*mine = std::move(release->*whole);
      (block.*mine).resize(end);
      (block.*mine).shrink_to_fit();
    } else {
      (block.*mine).assign((global.*whole).begin(), (global.*whole).begin() + end);
    }
  };
  keep(&Network::positions, &NetworkBlock::positions, n, 3);
  keep(&Network::velocities, &NetworkBlock::velocities, n, 3);
  keep(&Network::masses, &NetworkBlock::masses, n, 1);
  keep(&Network::linkNodes, &NetworkBlock::linkNodes, m, 2);
  keep(&Network::stiffness, &NetworkBlock::stiffness, m, 1);
  keep(&Network::restLength, &NetworkBlock::restLength, m, 1);
  if (release) *release = Network();
  return block;
}

}  // namespace

NetworkBlock scatterBlocks(const Network& global, const Teuchos::Comm<int>& comm) {
  return scattered(global, nullptr, comm);
}

NetworkBlock scatterBlocks(Network&& global, const Teuchos::Comm<int>& comm) {
  return scattered(global, &global, comm);
}

NetworkInfo describe(const NetworkBlock& block, const Teuchos::Comm<int>& comm) {
  NetworkInfo info = block.whole;
  Network::Bounds mine;
  double largest = 0;
  for (std::int64_t a = 0; a < block.numNodes(); ++a)
    for (int c = 0; c < 3; ++c) {
      const double x = block.positions[3 * a + c];
      mine.low[c] = std::min(mine.low[c], x);
      mine.high[c] = std::max(mine.high[c], x);
      largest = std::max(largest, std::abs(x));
    }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 3, mine.low.data(), info.bounds.low.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 3, mine.high.data(), info.bounds.high.data());
  double largestOfAll = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, largest, Teuchos::outArg(largestOfAll));
  // As Network's: one node or none has no extent.
  double squared = 0;
  for (int c = 0; c < 3; ++c)
    squared +=
        (info.bounds.high[c] - info.bounds.low[c]) * (info.bounds.high[c] - info.bounds.low[c]);
  info.lengthScale = info.numNodes < 2 ? 0.0 : std::sqrt(squared);
  info.positionScale = std::max(info.lengthScale, largestOfAll);

  const NodeLookup<double> position(comm, block, block.linkNodes, block.positions, 3);
  std::vector<double> lengths;
  lengths.reserve(block.numLinks());
  for (std::int64_t e = 0; e < block.numLinks(); ++e) {
    const double* xi = position(block.linkNodes[2 * e]);
    const double* xj = position(block.linkNodes[2 * e + 1]);
    double length = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = xj[c] - xi[c];
      length += d * d;
    }
    if (length > 0) lengths.push_back(std::sqrt(length));
  }
  const double middle = middleLength(lengths, comm);
  info.linkLengthScale = !std::isnan(middle)    ? middle
                         : info.lengthScale > 0 ? info.lengthScale
                                                : 1.0;

  std::uint64_t hash = kFnvOffset;
  hash = hashInTurn(block.linkNodes, hash, comm);
  hash = hashInTurn(block.stiffness, hash, comm);
  hash = hashInTurn(block.restLength, hash, comm);
  hash = hashInTurn(block.masses, hash, comm);
  // As Network::fingerprint: a planar run's state is not a 3-D run's.
  if (info.dimension != 3)
    hash = fnv1a(reinterpret_cast<const char*>(&info.dimension), sizeof(int), hash);
  info.fingerprint = hash;
  return info;
}

template <class T>
NodeLookup<T>::NodeLookup(const Teuchos::Comm<int>& comm, const NetworkBlock& block,
                          const std::vector<std::int64_t>& nodes, const std::vector<T>& values,
                          int width)
    : first_(block.firstNode), count_(block.numNodes()), values_(values), width_(width) {
  // Made unique whenever the list has doubled: a mesh's cells name each point many times.
  const auto unique = [&] {
    std::sort(remote_.begin(), remote_.end());
    remote_.erase(std::unique(remote_.begin(), remote_.end()), remote_.end());
  };
  std::size_t compactAt = std::size_t{1} << 16;
  for (const auto node : nodes) {
    if (node >= first_ && node < first_ + count_) continue;
    remote_.push_back(node);
    if (remote_.size() >= compactAt) {
      unique();
      compactAt = std::max(compactAt, 2 * remote_.size());
    }
  }
  unique();
  remote_.shrink_to_fit();
  const int ranks = comm.getSize();
  if (ranks == 1) return;
  // In increasing order, the nodes asked of each holder follow those asked of the one before.
  std::vector<long long> counts(ranks, 0);
  for (const auto node : remote_) ++counts[blockHolder(node, block.whole.numNodes, ranks)];
  std::vector<long long> from;
  const auto wanted =
      allToAll(comm, std::vector<long long>(remote_.begin(), remote_.end()), counts, &from);
  std::vector<T> answers(width * wanted.size());
  for (size_t r = 0; r < wanted.size(); ++r) {
    const auto a = wanted[r] - first_;
    if (a < 0 || a >= count_)
      throw std::logic_error("NodeLookup: node " + std::to_string(wanted[r]) +
                             " is not in the block of its holder");
    std::copy_n(values.begin() + width * a, width, answers.begin() + width * r);
  }
  for (auto& count : from) count *= width;
  fetched_ = allToAll(comm, std::move(answers), from);
}

template <class T>
const T* NodeLookup<T>::operator()(std::int64_t node) const {
  if (node >= first_ && node < first_ + count_) return values_.data() + width_ * (node - first_);
  const auto at = std::lower_bound(remote_.begin(), remote_.end(), node);
  if (at == remote_.end() || *at != node)
    throw std::logic_error("NodeLookup: node " + std::to_string(node) + " was not asked for");
  return fetched_.data() + width_ * (at - remote_.begin());
}

template class NodeLookup<double>;
template class NodeLookup<int>;

}  // namespace hooke
