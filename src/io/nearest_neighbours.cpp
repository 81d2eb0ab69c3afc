#include "hooke/io/nearest_neighbours.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "hooke/core/collective.hpp"
#include "hooke/network/network_block.hpp"

namespace hooke::io {

namespace {

using Cell = std::array<std::int64_t, 3>;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

double squaredDistance(const double* a, const double* b) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = a[axis] - b[axis];
    sum += d * d;
  }
  return sum;
}

/// A squared distance and a point's index: the order of neighbours, ties to the lower index.
using Candidate = std::pair<double, std::int64_t>;

/// Visits the k nearest of the points `x` (x y z each) to each of `queries` (indices of x's
/// points, each once; visited in the order of their cells), ties to the lower index: visit(q,
/// nearest, count, kth) with count = k of them, or all the others if fewer, and kth the k-th (an
/// infinite distance if fewer). The points are binned into a uniform grid of cells over their
/// bounding box that hold about k/2 points each, and each search grows ring by ring around the
/// query's cell until no unsearched cell can hold a nearer point, which keeps the cost near O(N k)
/// instead of O(N^2).
template <class Visit>
void nearestAmong(const std::vector<double>& x, const std::vector<std::int64_t>& queries,
                  std::int64_t k, Visit&& visit) {
  const auto numPoints = static_cast<std::int64_t>(x.size() / 3);
  if (queries.empty()) return;
  std::array<double, 3> lo, size;
  Cell g;
  double volume = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = kInfinity;
    double hi = -kInfinity;
    for (std::int64_t p = 0; p < numPoints; ++p) {
      lo[axis] = std::min(lo[axis], x[3 * p + axis]);
      hi = std::max(hi, x[3 * p + axis]);
    }
    size[axis] = hi - lo[axis];
    volume *= size[axis];
  }
  const double pointsPerCell = std::max(1.0, 0.5 * static_cast<double>(k));
  const double edge = std::cbrt(volume * pointsPerCell / static_cast<double>(numPoints));
  for (int axis = 0; axis < 3; ++axis) {
    const double cells = edge > 0.0 ? size[axis] / edge : 1.0;
    g[axis] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(cells, 1e6)));
    if (size[axis] <= 0.0) size[axis] = 1.0;
    size[axis] /= static_cast<double>(g[axis]);
  }
  const auto cellIndex = [&](std::int64_t point) {
    Cell cell;
    for (int axis = 0; axis < 3; ++axis) {
      cell[axis] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>((x[3 * point + axis] - lo[axis]) / size[axis]), 0, g[axis] - 1);
    }
    return cell;
  };
  const auto cellId = [&g](const Cell& cell) {
    return cell[0] + g[0] * (cell[1] + g[1] * cell[2]);
  };

  // Counting sort of the points by cell: cell c holds members[cellStart[c] .. cellStart[c+1]).
  std::vector<std::int64_t> cellStart(g[0] * g[1] * g[2] + 1, 0);
  for (std::int64_t p = 0; p < numPoints; ++p) ++cellStart[cellId(cellIndex(p)) + 1];
  std::partial_sum(cellStart.begin(), cellStart.end(), cellStart.begin());
  std::vector<std::int64_t> members(numPoints);
  std::vector<std::int64_t> fill(cellStart.begin(), cellStart.end() - 1);
  for (std::int64_t p = 0; p < numPoints; ++p) members[fill[cellId(cellIndex(p))]++] = p;
  // The points in cell order, so that a cell's lie side by side in memory.
  std::vector<double> sorted(3 * numPoints);
  for (std::int64_t m = 0; m < numPoints; ++m) std::copy_n(&x[3 * members[m]], 3, &sorted[3 * m]);

  // The queries cell by cell, so that consecutive searches read the same cells.
  std::vector<std::int64_t> queryOf(numPoints, -1);
  for (std::size_t q = 0; q < queries.size(); ++q)
    queryOf[queries[q]] = static_cast<std::int64_t>(q);
  std::vector<Candidate> nearest;  // the k nearest found so far, a heap with the k-th first
  for (std::int64_t n = 0; n < numPoints; ++n) {
    const std::int64_t p = members[n], q = queryOf[p];
    if (q < 0) continue;
    const Cell c = cellIndex(p);
    nearest.clear();
    for (std::int64_t r = 0;; ++r) {
      Cell from, to;
      // Every unsearched point lies beyond a face of the searched block that has cells behind it.
      double reach = kInfinity;
      for (int axis = 0; axis < 3; ++axis) {
        from[axis] = std::max<std::int64_t>(0, c[axis] - r);
        to[axis] = std::min<std::int64_t>(g[axis] - 1, c[axis] + r);
        const double coordinate = x[3 * p + axis];
        if (from[axis] > 0)
          reach = std::min(reach,
                           coordinate - (lo[axis] + static_cast<double>(from[axis]) * size[axis]));
        if (to[axis] < g[axis] - 1)
          reach = std::min(reach,
                           lo[axis] + static_cast<double>(to[axis] + 1) * size[axis] - coordinate);
      }
      Cell cell;
      for (cell[2] = from[2]; cell[2] <= to[2]; ++cell[2]) {
        for (cell[1] = from[1]; cell[1] <= to[1]; ++cell[1]) {
          for (cell[0] = from[0]; cell[0] <= to[0]; ++cell[0]) {
            const std::int64_t ring = std::max(
                {std::abs(cell[0] - c[0]), std::abs(cell[1] - c[1]), std::abs(cell[2] - c[2])});
            if (ring != r) continue;  // searched in an earlier ring
            const std::int64_t id = cellId(cell);
            for (std::int64_t m = cellStart[id]; m < cellStart[id + 1]; ++m) {
              if (members[m] == p) continue;
              const Candidate candidate{squaredDistance(&x[3 * p], &sorted[3 * m]), members[m]};
              if (static_cast<std::int64_t>(nearest.size()) < k) {
                nearest.push_back(candidate);
                std::push_heap(nearest.begin(), nearest.end());
              } else if (candidate < nearest.front()) {
                std::pop_heap(nearest.begin(), nearest.end());
                nearest.back() = candidate;
                std::push_heap(nearest.begin(), nearest.end());
              }
            }
          }
        }
      }
      if (reach == kInfinity) break;  // the whole grid searched
      // Strictly nearer: an unsearched point just as far, of a lower index, would come first.
      if (static_cast<std::int64_t>(nearest.size()) == k && nearest.front().first < reach * reach)
        break;
    }
    const auto count = static_cast<std::int64_t>(nearest.size());
    visit(static_cast<std::size_t>(q), nearest.data(), count,
          count == k ? nearest.front() : Candidate{kInfinity, 0});
  }
}

/// The points a slab's rank searches: its own and its halo's, in order of their indices, so
/// that ties go to the lower index as on one rank.
struct Known {
  std::vector<std::int64_t> index;
  std::vector<double> x;
};

}  // namespace

NeighbourPairs nearestNeighbourPairs(const std::vector<double>& x, std::int64_t numPoints,
                                     std::int64_t k, double side, const Teuchos::Comm<int>& comm) {
  const int ranks = comm.getSize(), rank = comm.getRank();
  const std::int64_t first = blockStart(numPoints, ranks, rank);
  const auto own = static_cast<std::int64_t>(x.size() / 3);
  const auto slabOf = [&](double coordinate) {
    return static_cast<int>(std::clamp<std::int64_t>(
        static_cast<std::int64_t>(coordinate / side * ranks), 0, ranks - 1));
  };
  // Slab s's halo reaches from below[s] up to above[s]; infinite where it covers the cube's end.
  std::vector<double> below(ranks), above(ranks);
  const auto setHalo = [&](double width) {
    for (int s = 0; s < ranks; ++s) {
      below[s] = side * s / ranks - width;
      above[s] = side * (s + 1) / ranks + width;
      if (s == 0 || below[s] <= 0.0) below[s] = -kInfinity;
      if (s == ranks - 1 || above[s] > side) above[s] = kInfinity;
    }
  };
  const auto inHalo = [&](double coordinate, int s) {
    return slabOf(coordinate) == s || (coordinate >= below[s] && coordinate < above[s]);
  };
  // Twice the distance within which a ball of uniform density holds k points on average: the
  // k-th nearest lies farther only for points near the cube's faces, or by rare chance.
  double width =
      2.0 * side *
      std::cbrt(3.0 * static_cast<double>(k) / (4.0 * kPi * static_cast<double>(numPoints)));

  NeighbourPairs found;
  auto& pairs = found.pairs;
  std::vector<std::int64_t> pending;  // this slab's points whose neighbours are not yet certain
  for (;; width *= 2.0) {
    setHalo(width);
    ++found.haloRounds;
    std::vector<long long> counts(ranks, 0);
    std::vector<std::pair<int, std::int64_t>> sends;  // (slab, point of this block)
    for (std::int64_t p = 0; p < own; ++p) {
      const double coordinate = x[3 * p];
      const int from = std::max(0, slabOf(coordinate - width) - 1);
      const int to = std::min(ranks - 1, slabOf(coordinate + width) + 1);
      for (int s = from; s <= to; ++s)
        if (inHalo(coordinate, s)) sends.emplace_back(s, p);
    }
    std::sort(sends.begin(), sends.end());
    std::vector<std::int64_t> indices;
    std::vector<double> coordinates;
    std::vector<long long> coordinateCounts(ranks, 0);
    for (const auto& [s, p] : sends) {
      ++counts[s];
      coordinateCounts[s] += 3;
      indices.push_back(first + p);
      coordinates.insert(coordinates.end(), &x[3 * p], &x[3 * p] + 3);
    }
    std::vector<std::pair<int, std::int64_t>>().swap(sends);
    indices = allToAll(comm, std::move(indices), counts);
    coordinates = allToAll(comm, std::move(coordinates), coordinateCounts);

    Known known;
    std::vector<std::int64_t> order(indices.size());
    std::iota(order.begin(), order.end(), std::int64_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::int64_t a, std::int64_t b) { return indices[a] < indices[b]; });
    known.index.reserve(order.size());
    known.x.reserve(3 * order.size());
    for (const std::int64_t a : order) {
      known.index.push_back(indices[a]);
      known.x.insert(known.x.end(), &coordinates[3 * a], &coordinates[3 * a] + 3);
    }
    std::vector<std::int64_t>().swap(indices);
    std::vector<double>().swap(coordinates);

    std::vector<std::int64_t> queries;
    if (found.haloRounds == 1) {
      for (std::size_t a = 0; a < known.index.size(); ++a)
        if (slabOf(known.x[3 * a]) == rank) queries.push_back(static_cast<std::int64_t>(a));
    } else {
      for (const std::int64_t point : pending)
        queries.push_back(std::lower_bound(known.index.begin(), known.index.end(), point) -
                          known.index.begin());
    }
    pending.clear();
    // About 3/4 of the pairs found from a query are found from it alone (3/4 of the list at
    // most for larger k): reserved, the list never holds more than itself while it grows.
    if (found.haloRounds == 1) pairs.reserve(3 * queries.size() * static_cast<std::size_t>(k) / 4);
    // The k-th neighbour of each query visited with a certain answer (a distance of -1 for the
    // others): a pair whose ends both found each other is kept by the first end visited.
    std::vector<Candidate> kthOf(known.index.size(), Candidate{-1.0, 0});
    nearestAmong(known.x, queries, k,
                 [&](std::size_t q, const Candidate* nearest, std::int64_t count, Candidate kth) {
                   const std::int64_t a = queries[q];
                   const double coordinate = known.x[3 * a];
                   // A point the halo leaves out lies at least this far along x, so that its
                   // squared distance, rounded as squaredDistance rounds it, is at least
                   // margin^2 rounded.
                   const double margin =
                       std::min(below[rank] == -kInfinity ? kInfinity : coordinate - below[rank],
                                above[rank] == kInfinity ? kInfinity : above[rank] - coordinate);
                   if (margin != kInfinity && !(margin > 0.0 && kth.first < margin * margin)) {
                     pending.push_back(known.index[a]);
                     return;
                   }
                   kthOf[a] = kth;
                   for (std::int64_t n = 0; n < count; ++n) {
                     const auto [squared, b] = nearest[n];
                     if (kthOf[b].first >= 0.0 && Candidate{squared, a} <= kthOf[b]) continue;
                     const auto [i, j] = std::minmax(a, b);
                     pairs.push_back({static_cast<double>(known.index[i]),
                                      static_cast<double>(known.index[j]),
                                      squaredDistance(&known.x[3 * i], &known.x[3 * j])});
                   }
                 });
    long long left = static_cast<long long>(pending.size()), leftAnywhere = 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, left, Teuchos::outArg(leftAnywhere));
    if (leftAnywhere == 0) break;
  }

  // Each pair to the holder of its lower point, sorted there, once: a pair whose ends lie in two
  // slabs comes from both.
  const auto sortOnce = [&pairs] {
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  };
  sortOnce();
  std::vector<long long> counts(ranks, 0);
  for (const auto& pair : pairs)
    ++counts[blockHolder(static_cast<std::int64_t>(pair[0]), numPoints, ranks)];
  pairs = allToAll(comm, std::move(pairs), counts);
  // The senders' sorted runs interleave; on one rank the pairs came back as they were.
  if (ranks > 1) sortOnce();
  return found;
}

}  // namespace hooke::io
