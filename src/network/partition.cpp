#include "hooke/network/partition.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/network/network_block.hpp"

#include <mpi.h>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_Map.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>
#include <Zoltan2_XpetraCrsGraphAdapter.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace hooke {
namespace {

/// Automatic takes the coordinates' partition only when it cuts clearly fewer links than the
/// blocks: a network numbered along its geometry keeps its blocks (and its results, bit for bit).
constexpr double kClearlyFewerCuts = 0.8;
/// Automatic renumbers when the links among a rank's nodes join nodes that lie, in geometric
/// mean, more than this many times farther apart in the input's order than in RCM's: a lattice
/// in its natural order is nearer than RCM's levels (it keeps its order, and its results); a
/// shuffled lattice is 9 (12³) to 52 (40³) times farther.
constexpr double kClearlyFarther = 4;
constexpr int kHilbertBits = 21;  // three coordinates in one 63-bit key

/// Links whose two ends have different owners, over every rank's block (`endOwner`: two a
/// link of the block).
long long cutLinks(const std::vector<int>& endOwner, const Comm& comm) {
  long long mine = 0, cut = 0;
  for (size_t e = 0; 2 * e < endOwner.size(); ++e) mine += endOwner[2 * e] != endOwner[2 * e + 1];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, mine, Teuchos::outArg(cut));
  return cut;
}

/// The links among `count` nodes as compressed rows, in the nodes' places (`place(node)`, or
/// -1 for a node not among them): the node at place a has its neighbours at places
/// adjacent[start[a]], ..., adjacent[start[a + 1] - 1], in the order of `linkNodes` (two ends
/// a link; a link given twice is there twice). Links to other nodes are left out.
struct Adjacency {
  std::vector<GlobalOrdinal> start, adjacent;
};

template <class Place>
Adjacency linkAdjacency(const std::vector<std::int64_t>& linkNodes, GlobalOrdinal count,
                        Place place) {
  const auto numLinks = static_cast<std::int64_t>(linkNodes.size() / 2);
  const auto end = [&](std::int64_t l, int side) -> GlobalOrdinal {
    return place(linkNodes[2 * l + side]);
  };
  Adjacency rows;
  rows.start.assign(count + 1, 0);
  for (std::int64_t l = 0; l < numLinks; ++l)
    if (end(l, 0) >= 0 && end(l, 1) >= 0) {
      ++rows.start[end(l, 0) + 1];
      ++rows.start[end(l, 1) + 1];
    }
  for (GlobalOrdinal a = 0; a < count; ++a) rows.start[a + 1] += rows.start[a];
  rows.adjacent.resize(rows.start[count]);
  std::vector<GlobalOrdinal> next(rows.start.begin(), rows.start.end() - 1);
  for (std::int64_t l = 0; l < numLinks; ++l)
    if (end(l, 0) >= 0 && end(l, 1) >= 0) {
      rows.adjacent[next[end(l, 0)]++] = end(l, 1);
      rows.adjacent[next[end(l, 1)]++] = end(l, 0);
    }
  return rows;
}

/// Zoltan2's multi-jagged cuts of the coordinates, from the blocks: the parts of this rank's
/// block's nodes.
std::vector<int> coordinateOwners(const NetworkBlock& block, const NetworkInfo& info,
                                  const Teuchos::RCP<const Comm>& comm, double imbalance) {
  const auto count = static_cast<LocalOrdinal>(block.numNodes());
  std::vector<GlobalOrdinal> ids(count);
  std::iota(ids.begin(), ids.end(), block.firstNode);
  // Relative to the network's lowest corner: far from the origin (coordinates of 1e9) the
  // cuts lose the digits that balance them. Never empty: a rank of no nodes (more ranks than
  // nodes) still hands Zoltan2 three strided pointers, which must point into an array.
  const auto& low = info.bounds.low;
  std::vector<double> shifted(3 * std::max<size_t>(count, 1));
  for (LocalOrdinal k = 0; k < count; ++k)
    for (int c = 0; c < 3; ++c) shifted[3 * k + c] = block.positions[3 * k + c] - low[c];
  using Adapter =
      Zoltan2::BasicVectorAdapter<Zoltan2::BasicUserTypes<double, LocalOrdinal, GlobalOrdinal>>;
  const double* x = shifted.data();
  Adapter adapter(count, ids.data(), x, x + 1, info.dimension == 3 ? x + 2 : nullptr, 3, 3, 3);
  Teuchos::ParameterList params("Zoltan2");
  params.set("algorithm", "multijagged");
  params.set("num_global_parts", comm->getSize());
  params.set("imbalance_tolerance", imbalance);
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, comm);
  problem.solve();
  const int* parts = problem.getSolution().getPartListView();
  return std::vector<int>(parts, parts + count);
}

/// Zoltan2 + Scotch on the whole link graph, gathered on rank 0 and partitioned there alone
/// (spread over 4 ranks, Debian's threaded PT-Scotch now and then crashed Open MPI's finalize
/// and once hung: an adversarial review): the parts of this rank's block's nodes.
std::vector<int> graphOwners(const NetworkBlock& block, const Teuchos::RCP<const Comm>& comm,
                             double imbalance) {
  const GlobalOrdinal n = block.whole.numNodes;
  const int ranks = comm->getSize();
  std::vector<int> owner;
  std::vector<std::int64_t> linkNodes;
  if (comm->getRank() != 0) {
    sendVector(*comm, block.linkNodes, 0);
  } else {
    linkNodes = block.linkNodes;
    for (int p = 1; p < ranks; ++p) {
      std::vector<std::int64_t> theirs;
      receiveVector(*comm, p, theirs);
      linkNodes.insert(linkNodes.end(), theirs.begin(), theirs.end());
    }
  }
  onRootOrThrow(*comm, [&] {
    const auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    auto rows = linkAdjacency(linkNodes, n, [](GlobalOrdinal node) { return node; });
    // Scotch wants each neighbour once.
    std::vector<size_t> lengths(n);
    for (GlobalOrdinal k = 0; k < n; ++k) {
      const auto begin = rows.adjacent.begin() + rows.start[k];
      const auto end = rows.adjacent.begin() + rows.start[k + 1];
      std::sort(begin, end);
      lengths[k] = static_cast<size_t>(std::unique(begin, end) - begin);
    }
    const auto graph = Teuchos::rcp(
        new CrsGraph(Teuchos::rcp(new Map(n, 0, self)), Teuchos::ArrayView<const size_t>(lengths)));
    for (GlobalOrdinal k = 0; k < n; ++k)
      graph->insertGlobalIndices(k, static_cast<LocalOrdinal>(lengths[k]),
                                 rows.adjacent.data() + rows.start[k]);
    graph->fillComplete();
    using Adapter = Zoltan2::XpetraCrsGraphAdapter<CrsGraph>;
    Adapter adapter(Teuchos::rcp_implicit_cast<const CrsGraph>(graph));
    Teuchos::ParameterList params("Zoltan2");
    params.set("algorithm", "scotch");
    params.set("num_global_parts", comm->getSize());
    params.set("imbalance_tolerance", imbalance);
    Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params,
                                                  Teuchos::rcp_implicit_cast<const Comm>(self));
    // Scotch seeds its generator from the clock unless told otherwise.
    Zoltan2::SCOTCH_randomSeed(1);
    Zoltan2::SCOTCH_randomReset();
    problem.solve();
    const int* parts = problem.getSolution().getPartListView();
    owner.assign(parts, parts + n);
  });
  if (comm->getRank() != 0) {
    receiveVector(*comm, 0, owner);
    return owner;
  }
  for (int p = 1; p < ranks; ++p)
    sendVector(*comm, owner.data() + blockStart(n, ranks, p),
               blockStart(n, ranks, p + 1) - blockStart(n, ranks, p), p);
  owner.resize(block.numNodes());
  return owner;
}

/// Skilling's transposed Hilbert index ("Programming the Hilbert curve", AIP Conf. Proc. 707,
/// 2004), its bits interleaved into one key: nodes sorted by it are near in memory where they are
/// near in space.
std::uint64_t hilbertKey(std::array<std::uint32_t, 3> x) {
  const std::uint32_t top = 1u << (kHilbertBits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (x[i] & q) {
        x[0] ^= p;
      } else {
        const std::uint32_t t = (x[0] ^ x[i]) & p;
        x[0] ^= t;
        x[i] ^= t;
      }
    }
  }
  for (int i = 1; i < 3; ++i) x[i] ^= x[i - 1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (x[2] & q) t ^= q - 1;
  for (auto& c : x) c ^= t;
  std::uint64_t key = 0;
  for (int b = kHilbertBits - 1; b >= 0; --b)
    for (const auto c : x) key = (key << 1) | ((c >> b) & 1u);
  return key;
}

/// The part's nodes along the curve through the network's box.
std::vector<GlobalOrdinal> alongHilbertCurve(const NetworkPart& part, const Network::Bounds& box) {
  std::vector<GlobalOrdinal> nodes = part.nodes;
  const auto& lo = box.low;
  std::array<double, 3> span;
  for (int c = 0; c < 3; ++c) span[c] = box.high[c] > lo[c] ? box.high[c] - lo[c] : 1;
  const double cells = static_cast<double>((1u << kHilbertBits) - 1);
  std::vector<std::pair<std::uint64_t, GlobalOrdinal>> keyed(nodes.size());
  for (size_t a = 0; a < nodes.size(); ++a) {
    std::array<std::uint32_t, 3> cell;
    for (int c = 0; c < 3; ++c)
      cell[c] = static_cast<std::uint32_t>(
          std::clamp((part.positions[3 * a + c] - lo[c]) / span[c], 0.0, 1.0) * cells);
    keyed[a] = {hilbertKey(cell), nodes[a]};
  }
  std::sort(keyed.begin(), keyed.end());
  for (size_t a = 0; a < nodes.size(); ++a) nodes[a] = keyed[a].second;
  return nodes;
}

/// Reverse Cuthill-McKee on the links among the part's nodes (this rank's): breadth first from
/// a pseudo-peripheral node of each component, neighbours by increasing degree, then reversed.
/// Level by level, as a lattice's natural order goes plane by plane, which is what a
/// Gauss-Seidel sweep converges best in.
std::vector<GlobalOrdinal> reverseCuthillMcKee(const NetworkPart& part) {
  const auto& nodes = part.nodes;
  const auto count = static_cast<std::int64_t>(nodes.size());
  const Adjacency links =
      linkAdjacency(part.linkNodes, count, [&](GlobalOrdinal node) { return part.place(node); });
  const auto& start = links.start;
  const auto& adjacent = links.adjacent;
  const auto degree = [&](std::int64_t a) { return start[a + 1] - start[a]; };
  std::vector<std::int64_t> order, level(count, -1);
  order.reserve(count);
  // Breadth first from `root` over the unvisited nodes, appending them to order, and returns
  // root; with `probe`, forgets the search and returns the far node it found instead.
  const auto search = [&](std::int64_t root, bool probe) {
    const size_t begin = order.size();
    order.push_back(root);
    level[root] = 0;
    for (size_t q = begin; q < order.size(); ++q) {
      const std::int64_t a = order[q];
      const size_t first = order.size();
      for (std::int64_t e = start[a]; e < start[a + 1]; ++e)
        if (level[adjacent[e]] < 0) {
          level[adjacent[e]] = level[a] + 1;
          order.push_back(adjacent[e]);
        }
      std::stable_sort(order.begin() + first, order.end(),
                       [&](std::int64_t u, std::int64_t v) { return degree(u) < degree(v); });
    }
    if (probe) {
      // The last level's node of least degree: farther from everything than root was.
      std::int64_t far = order.back();
      for (size_t q = begin; q < order.size(); ++q)
        if (level[order[q]] == level[order.back()] && degree(order[q]) < degree(far))
          far = order[q];
      for (size_t q = begin; q < order.size(); ++q) level[order[q]] = -1;
      order.resize(begin);
      return far;
    }
    return root;
  };
  for (std::int64_t a = 0; a < count; ++a) {
    if (level[a] >= 0) continue;
    std::int64_t root = a;
    for (int probe = 0; probe < 2; ++probe) root = search(root, true);
    search(root, false);
  }
  std::vector<GlobalOrdinal> result(count);
  for (std::int64_t q = 0; q < count; ++q) result[count - 1 - q] = nodes[order[q]];
  return result;
}

/// Over the links between this rank's own nodes: the sum of log2(1 + the distance of their ends
/// in `order`), and their number.
std::array<double, 2> logDistances(const NetworkPart& part,
                                   const std::vector<GlobalOrdinal>& order) {
  std::vector<std::int64_t> at(order.size());  // by place in part.nodes
  for (size_t a = 0; a < order.size(); ++a) at[part.place(order[a])] = static_cast<std::int64_t>(a);
  std::array<double, 2> sum{0, 0};
  for (size_t e = 0; e < part.links.size(); ++e) {
    const auto i = part.place(part.linkNodes[2 * e]), j = part.place(part.linkNodes[2 * e + 1]);
    if (i < 0 || j < 0) continue;
    sum[0] += std::log2(1.0 + static_cast<double>(std::abs(at[i] - at[j])));
    sum[1] += 1;
  }
  return sum;
}

struct Settings {
  std::string partition, renumber;
  double imbalance;
};

Settings settings(const Teuchos::ParameterList& distribution) {
  Teuchos::ParameterList list(distribution);
  list.validateParametersAndSetDefaults(*validDistributionParameters());
  return {list.get<std::string>("Partition"), list.get<std::string>("Renumber"),
          list.get<double>("Imbalance Tolerance")};
}

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> validDistributionParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Distribution"));
  Teuchos::setStringToIntegralParameter<int>(
      "Partition", "Automatic",
      "Which rank owns which node: Blocks (contiguous blocks of node index, the input's order), "
      "Coordinates (Zoltan2's multi-jagged cuts of the node positions), Graph (Zoltan2 with "
      "Scotch on the link graph, on rank 0; the fewest cut links, but Scotch cuts differently "
      "run to run, so reruns agree only to the solver tolerance), Automatic (Coordinates when "
      "its cut is under 0.8 of the blocks', else Blocks; one rank: Blocks)",
      Teuchos::tuple<std::string>("Automatic", "Blocks", "Coordinates", "Graph"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Renumber", "Automatic",
      "The order in which each rank keeps its own nodes (the outputs keep the input's): None "
      "(increasing node index), RCM (reverse Cuthill-McKee on the links: level by level, the "
      "order Gauss-Seidel converges best in), Hilbert (along a Hilbert curve through the "
      "positions), Automatic (RCM when the links join nodes over 4 times farther apart in the "
      "input's order than in RCM's, in geometric mean; docs/performance.md)",
      Teuchos::tuple<std::string>("Automatic", "None", "RCM", "Hilbert"), valid.get());
  valid->set("Imbalance Tolerance", 1.05,
             "Zoltan2's largest part over the average part (Coordinates and Graph)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(1.0, 10.0, 0.01)));
  return valid;
}

NodeOwners assignOwners(const NetworkBlock& block, const NetworkInfo& info,
                        const Teuchos::ParameterList& distribution,
                        const Teuchos::RCP<const Comm>& comm) {
  const auto [partition, renumber, imbalance] = settings(distribution);
  const int ranks = comm->getSize();
  NodeOwners result;
  result.owner.assign(block.numNodes(), comm->getRank());
  result.endOwner.resize(block.linkNodes.size());
  for (size_t e = 0; e < block.linkNodes.size(); ++e)
    result.endOwner[e] = blockHolder(block.linkNodes[e], info.numNodes, ranks);
  result.cutLinks = cutLinks(result.endOwner, *comm);
  if (ranks == 1 || partition == "Blocks") return result;
  auto shaped = partition == "Graph" ? graphOwners(block, comm, imbalance)
                                     : coordinateOwners(block, info, comm, imbalance);
  const NodeLookup<int> shapedOwner(*comm, block, block.linkNodes, shaped, 1);
  std::vector<int> endOwner(block.linkNodes.size());
  for (size_t e = 0; e < endOwner.size(); ++e) endOwner[e] = *shapedOwner(block.linkNodes[e]);
  const long long cut = cutLinks(endOwner, *comm);
  if (partition != "Automatic" || cut < kClearlyFewerCuts * result.cutLinks) {
    result.owner = std::move(shaped);
    result.endOwner = std::move(endOwner);
    result.cutLinks = cut;
    result.method = partition == "Graph" ? "Graph" : "Coordinates";
  }
  return result;
}

NodePartition orderPart(const NetworkPart& part, const NetworkInfo& info, const NodeOwners& owners,
                        const Teuchos::ParameterList& distribution,
                        const Teuchos::RCP<const Comm>& comm) {
  const auto renumber = settings(distribution).renumber;
  NodePartition result;
  result.method = owners.method;
  result.cutLinks = owners.cutLinks;
  result.owned = part.nodes;
  if (renumber == "None") return result;
  auto renumbered =
      renumber == "Hilbert" ? alongHilbertCurve(part, info.bounds) : reverseCuthillMcKee(part);
  if (renumber == "Automatic") {
    const auto input = logDistances(part, result.owned);
    const auto rcm = logDistances(part, renumbered);
    const std::array<double, 3> mine{input[0], rcm[0], input[1]};
    std::array<double, 3> sums{};
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 3, mine.data(), sums.data());
    if (sums[2] == 0 || sums[0] - sums[1] <= std::log2(kClearlyFarther) * sums[2]) return result;
  }
  result.owned = std::move(renumbered);
  result.renumbered = true;
  return result;
}

}  // namespace hooke
