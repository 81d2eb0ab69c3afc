#include "hooke/io/mesh_blocks.hpp"

#include "hooke/core/collective.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hooke::io {

namespace {

/// What rank 0 sends a rank, each message's first number.
enum Message : std::int64_t { kEnd, kPoints, kCells };

/// Points rank 0 sends a rank at a time: 1.5 MB.
constexpr std::size_t kPointChunk = std::size_t{1} << 16;

/// What a rank is given of the mesh: its block's points, in order, and its cells.
struct Share {
  std::vector<double> positions;
  MeshCells cells;

  /// Cell records: shape, index, count, points, ... from records[from] on.
  void addCells(const std::vector<std::int64_t>& records, std::size_t from) {
    for (std::size_t r = from; r < records.size();) {
      const auto shape = static_cast<CellShape>(records[r]);
      const auto count = static_cast<std::size_t>(records[r + 2]);
      cells.add(shape, records.data() + r + 3, count, records[r + 1]);
      r += 3 + count;
    }
  }
};

/// Rank 0's sink: the points to the holders of their blocks, the cells a chunk at a time to
/// each rank in turn (rank 0's own kept in `own`).
class Dealer final : public MeshSink {
 public:
  Dealer(const Teuchos::Comm<int>& comm, Share& own, std::int64_t chunk)
      : comm_(comm), own_(own), chunk_(static_cast<std::size_t>(chunk)) {}

  void beginPoints(std::int64_t count) override {
    count_ = count;
    end_ = blockStart(count, comm_.getSize(), 1);
  }
  void point(const std::array<double, 3>& x) override {
    while (index_ == end_) {
      if (holder_ + 1 == comm_.getSize())
        throw std::logic_error("readMeshBlock: more points than the mesh said it has");
      sendPoints();
      ++holder_;
      end_ = blockStart(count_, comm_.getSize(), holder_ + 1);
    }
    points_.insert(points_.end(), x.begin(), x.end());
    ++index_;
    if (points_.size() >= 3 * kPointChunk) sendPoints();
  }
  void cell(CellShape shape, const std::vector<std::int64_t>& points) override {
    records_.insert(records_.end(),
                    {static_cast<std::int64_t>(shape), cellCounts_[dimensionOf(shape)]++,
                     static_cast<std::int64_t>(points.size())});
    records_.insert(records_.end(), points.begin(), points.end());
    if (records_.size() >= chunk_) sendCells();
  }

  /// What is left (unless the parse `failed`), then the end to every rank.
  void finish(bool failed) {
    if (!failed) {
      sendPoints();
      sendCells();
    }
    for (int rank = 1; rank < comm_.getSize(); ++rank)
      sendVector(comm_, std::vector<std::int64_t>{kEnd, count_}, rank);
  }
  std::int64_t count() const { return count_; }

 private:
  void sendPoints() {
    if (points_.empty()) return;
    if (holder_ == 0) {
      own_.positions.insert(own_.positions.end(), points_.begin(), points_.end());
    } else {
      sendVector(comm_, std::vector<std::int64_t>{kPoints}, holder_);
      sendVector(comm_, points_, holder_);
    }
    points_.clear();
  }
  void sendCells() {
    if (records_.size() <= 1) return;
    const int to = static_cast<int>(chunks_++ % comm_.getSize());
    if (to == 0)
      own_.addCells(records_, 1);
    else
      sendVector(comm_, records_, to);
    records_.assign(1, kCells);
  }

  const Teuchos::Comm<int>& comm_;
  Share& own_;
  std::size_t chunk_;
  std::int64_t count_ = 0, index_ = 0, end_ = 0, chunks_ = 0;
  int holder_ = 0;
  std::vector<double> points_;
  std::vector<std::int64_t> records_ = {kCells};
  std::array<std::int64_t, 4> cellCounts_{};
};

/// A rank but 0: what rank 0 sends, up to the end. Returns the number of points; a failure
/// here (`failure`) still takes every message, and rank 0's is raised on every rank after.
std::int64_t receive(const Teuchos::Comm<int>& comm, Share& share, std::exception_ptr& failure) {
  std::vector<std::int64_t> message;
  std::vector<double> points;
  for (;;) {
    receiveVector(comm, 0, message);
    if (message.at(0) == kEnd) return message.at(1);
    if (message[0] == kPoints) receiveVector(comm, 0, points);
    if (failure) continue;
    try {
      if (message[0] == kPoints)
        share.positions.insert(share.positions.end(), points.begin(), points.end());
      else
        share.addCells(message, 1);
    } catch (...) {
      failure = std::current_exception();
    }
  }
}

/// Collective: the mesh's edges (i, j) of this rank's cells, made unique by the holders of
/// their i: those of this rank's points, sorted, each once.
std::vector<std::pair<std::int64_t, std::int64_t>> edgesOfMyPoints(MeshCells& cells,
                                                                   std::int64_t numPoints,
                                                                   const Teuchos::Comm<int>& comm) {
  const int ranks = comm.getSize();
  std::vector<std::int64_t> flat;
  std::vector<long long> counts(ranks, 0);
  {
    auto& edges = cells.uniqueEdges();
    flat.reserve(2 * edges.size());
    // Sorted by i, so by holder.
    for (const auto& [i, j] : edges) {
      flat.insert(flat.end(), {i, j});
      counts[blockHolder(i, numPoints, ranks)] += 2;
    }
    std::vector<std::pair<std::int64_t, std::int64_t>>().swap(edges);
  }
  flat = allToAll(comm, std::move(flat), counts);
  std::vector<std::pair<std::int64_t, std::int64_t>> edges(flat.size() / 2);
  for (std::size_t e = 0; e < edges.size(); ++e) edges[e] = {flat[2 * e], flat[2 * e + 1]};
  std::vector<std::int64_t>().swap(flat);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

MeshBlock readMeshBlock(const std::string& path, const Teuchos::Comm<int>& comm,
                        const GroupFilter& keep, std::int64_t chunk) {
  const int rank = comm.getRank(), ranks = comm.getSize();
  Share share;
  std::exception_ptr failure;
  MeshBlock mesh;
  auto& block = mesh.network;
  if (rank == 0) {
    Dealer dealer(comm, share, chunk);
    try {
      block.whole.nodeGroups = parseMeshFile(path, dealer, keep);
    } catch (...) {
      failure = std::current_exception();
    }
    dealer.finish(failure != nullptr);
    block.whole.numNodes = dealer.count();
  } else {
    block.whole.numNodes = receive(comm, share, failure);
  }
  raiseFirstFailure(comm, failure);
  broadcastInfo(block.whole, comm);

  const std::int64_t n = block.whole.numNodes;
  block.firstNode = blockStart(n, ranks, rank);
  const std::int64_t here = blockStart(n, ranks, rank + 1) - block.firstNode;
  everyRankOrThrow(comm, [&] {
    if (static_cast<std::int64_t>(share.positions.size()) != 3 * here)
      throw std::logic_error("readMeshBlock: a rank was given points not of its block");
  });
  block.positions = std::move(share.positions);
  block.masses.assign(static_cast<std::size_t>(here), std::numeric_limits<double>::quiet_NaN());

  // The edges, with their lengths, numbered in order and dealt to the blocks of the links.
  {
    const auto edges = edgesOfMyPoints(share.cells, n, comm);
    std::vector<std::int64_t> ends(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) ends[e] = edges[e].second;
    const NodeLookup<double> x(comm, block, ends, block.positions, 3);
    std::vector<std::array<double, 3>> links(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto [i, j] = edges[e];
      links[e] = {static_cast<double>(i), static_cast<double>(j), distance(x(i), x(j))};
    }
    links = dealToLinkBlocks(std::move(links), block, comm);
    block.linkNodes.reserve(2 * links.size());
    block.restLength.reserve(links.size());
    for (const auto& [i, j, length] : links) {
      block.linkNodes.insert(block.linkNodes.end(),
                             {static_cast<std::int64_t>(i), static_cast<std::int64_t>(j)});
      block.restLength.push_back(length);
    }
  }

  // The cells of the highest dimension any rank holds.
  int mine = 0;
  for (int d = 3; d >= 1 && mine == 0; --d)
    if (share.cells.has(d)) mine = d;
  int dimension = 0, tetrahedra = 0;
  const int tetrahedraHere = share.cells.tetrahedraOnly() ? 1 : 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, mine, Teuchos::outArg(dimension));
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, tetrahedraHere, Teuchos::outArg(tetrahedra));
  auto& cells = mesh.cells;
  cells.dimension = dimension == 3 && tetrahedra == 0 ? -3 : dimension;
  if (dimension > 0 && share.cells.has(dimension))
    share.cells.take(dimension, cells.points, cells.offsets, cells.indices);
  return mesh;
}

std::vector<double> lumpedMeasure(const CellBlock& cells, const NetworkBlock& block,
                                  const std::string& path, const Teuchos::Comm<int>& comm,
                                  std::int64_t round) {
  checkLumpable(cells.dimension, path);
  const int ranks = comm.getSize();
  const std::int64_t n = block.whole.numNodes;
  const NodeLookup<double> x(comm, block, cells.points, block.positions, 3);
  const auto numCells = static_cast<std::size_t>(cells.offsets.size() - 1);
  long long mine = numCells > 0 ? static_cast<long long>(cells.indices.back()) + 1 : 0, all = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, mine, Teuchos::outArg(all));
  // A round of cells at a time, by their indices, so that a point's parts, sent to its holder
  // with their cells' indices, come in the order of the cells round after round and need be
  // held only for a round's cells.
  std::vector<double> share(block.positions.size() / 3, 0.0);
  std::vector<std::array<double, 3>> parts;
  std::vector<long long> counts;
  constexpr auto kNone = std::numeric_limits<long long>::max();
  std::size_t c = 0;
  for (long long from = 0; from < all; from += round) {
    // Each simplex's share of each of its points, with its cell's index; the first cell of no
    // measure.
    parts.clear();
    long long empty = kNone, first = kNone;
    for (; c < numCells && cells.indices[c] < from + round; ++c) {
      const auto begin = static_cast<std::size_t>(cells.offsets[c]);
      const auto count = static_cast<std::size_t>(cells.offsets[c + 1]) - begin;
      const auto cell = static_cast<double>(cells.indices[c]);
      const double measure = lumpCell(cells.dimension, cells.points.data() + begin, count, x,
                                      [&](double part, const std::int64_t* points, int size) {
                                        for (int k = 0; k < size; ++k)
                                          parts.push_back({static_cast<double>(points[k]), cell,
                                                           part / static_cast<double>(size)});
                                      });
      if (!(measure > 0) && empty == kNone) empty = cells.indices[c];
    }
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, empty, Teuchos::outArg(first));
    if (first != kNone) throw zeroMeasure(path, first, cells.dimension);
    // To the holders of the points, in order within each holder's part.
    const auto holder = [&](std::size_t r) {
      return blockHolder(static_cast<std::int64_t>(parts[r][0]), n, ranks);
    };
    auto sorted = allToAll(comm, bucket(parts, 1, ranks, holder, counts), counts);
    // A cell lies on one rank, which sent its parts in order: sorted stably by point and cell,
    // each point's parts are added as readMeshFile's loop adds them.
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
      return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
    });
    for (const auto& [point, cell, part] : sorted)
      share[static_cast<std::size_t>(static_cast<std::int64_t>(point) - block.firstNode)] += part;
  }
  long long lonely = kNone, lowest = kNone;
  for (std::size_t a = 0; a < share.size() && lonely == kNone; ++a)
    if (share[a] == 0) lonely = block.firstNode + static_cast<std::int64_t>(a);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, lonely, Teuchos::outArg(lowest));
  if (lowest != kNone) throw inNoCell(path, lowest);
  return share;
}

}  // namespace hooke::io
