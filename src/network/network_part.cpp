#include "hooke/network/network_part.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/network/partition.hpp"

#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace hooke {

namespace {

/// Items sent to their ranks: `order` lists the items by destination (each rank's in
/// increasing order), `counts` how many go to each rank.
struct Sending {
  std::vector<std::int64_t> order;
  std::vector<long long> counts;

  /// `width` values an item, from `values`, in the order sent; the counts are `width` times.
  template <class T>
  std::pair<std::vector<T>, std::vector<long long>> pack(const std::vector<T>& values,
                                                         int width) const {
    std::vector<T> packed;
    packed.reserve(width * order.size());
    for (const auto item : order)
      packed.insert(packed.end(), values.begin() + width * item,
                    values.begin() + width * (item + 1));
    std::vector<long long> sized(counts);
    for (auto& count : sized) count *= width;
    return {std::move(packed), std::move(sized)};
  }
};

/// Each of `count` items sent to `destinations(item, add)`, which calls add(rank) once for
/// each rank the item goes to.
template <class Destinations>
Sending sending(std::int64_t count, int ranks, Destinations destinations) {
  Sending result;
  result.counts.assign(ranks, 0);
  for (std::int64_t item = 0; item < count; ++item)
    destinations(item, [&](int p) { ++result.counts[p]; });
  std::vector<long long> next(ranks, 0);
  for (int p = 1; p < ranks; ++p) next[p] = next[p - 1] + result.counts[p - 1];
  result.order.resize(next.back() + result.counts.back());
  for (std::int64_t item = 0; item < count; ++item)
    destinations(item, [&](int p) { result.order[next[p]++] = item; });
  return result;
}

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

NetworkPart dealBlocks(NetworkBlock&& block, const NodeOwners& owners, const Comm& comm) {
  const int ranks = comm.getSize();
  NetworkPart mine;
  const auto count = [](std::int64_t first, std::int64_t size) {
    std::vector<GlobalOrdinal> indices(size);
    std::iota(indices.begin(), indices.end(), first);
    return indices;
  };
  if (ranks == 1) {
    // The block is the whole network, and the part.
    mine.nodes = count(0, block.numNodes());
    const auto links = count(0, block.numLinks());
    mine.links.assign(links.begin(), links.end());
    moveArrays(std::move(block), mine);
    mine.index();
    return mine;
  }
  // Each node to its owner; each link to the owners of its ends (to both when cut). The blocks
  // lie in rank order, so what arrives, in the senders' order, is in increasing global order.
  const Sending nodes =
      sending(block.numNodes(), ranks, [&](std::int64_t a, auto add) { add(owners.owner[a]); });
  const Sending links = sending(block.numLinks(), ranks, [&](std::int64_t e, auto add) {
    const int p = owners.endOwner[2 * e], q = owners.endOwner[2 * e + 1];
    add(p);
    if (q != p) add(q);
  });
  // Each array of the block is let go once packed.
  const auto deal = [&](const Sending& items, auto& values, int width) {
    auto [packed, counts] = items.pack(values, width);
    std::decay_t<decltype(values)>().swap(values);
    return allToAll(comm, std::move(packed), counts);
  };
  const auto indices = [&](const Sending& items, std::int64_t first) {
    std::vector<long long> global(items.order.size());
    for (size_t i = 0; i < global.size(); ++i) global[i] = first + items.order[i];
    return allToAll(comm, std::move(global), items.counts);
  };
  mine.nodes = indices(nodes, block.firstNode);
  mine.positions = deal(nodes, block.positions, 3);
  mine.velocities = deal(nodes, block.velocities, 3);
  mine.masses = deal(nodes, block.masses, 1);
  const auto linkIds = indices(links, block.firstLink);
  mine.links.assign(linkIds.begin(), linkIds.end());
  mine.linkNodes = deal(links, block.linkNodes, 2);
  mine.stiffness = deal(links, block.stiffness, 1);
  mine.restLength = deal(links, block.restLength, 1);
  mine.index();
  return mine;
}

Stencil dealStencil(Stencil&& share, const NetworkBlock& block, const NodeOwners& owners,
                    const Comm& comm) {
  const int ranks = comm.getSize();
  if (ranks == 1) return std::move(share);
  const int arity = share.arity;
  const NodeLookup<int> owner(comm, block, share.nodes, owners.owner, 1);
  // Each group once to each owner of its nodes.
  const Sending groups = sending(share.numGroups(), ranks, [&](std::int64_t g, auto add) {
    const auto* nodes = &share.nodes[arity * g];
    for (int a = 0; a < arity; ++a) {
      const int p = *owner(nodes[a]);
      bool earlier = false;
      for (int b = 0; b < a; ++b) earlier = earlier || *owner(nodes[b]) == p;
      if (!earlier) add(p);
    }
  });
  const auto deal = [&](auto& values, int width) {
    auto [packed, counts] = groups.pack(values, width);
    std::decay_t<decltype(values)>().swap(values);
    return allToAll(comm, std::move(packed), counts);
  };
  // The shares lie in rank order, so what arrives, in the senders' order, is in increasing order.
  Stencil mine{arity, {}, share.valuesPerGroup, {}, {}};
  mine.nodes = deal(share.nodes, arity);
  mine.values = deal(share.values, share.valuesPerGroup);
  mine.groups = deal(share.groups, 1);
  return mine;
}

}  // namespace hooke
