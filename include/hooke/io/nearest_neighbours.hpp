#pragma once
// The links of a Random Network (io/generators.hpp): each point joined to its k nearest others,
// found without any rank holding every point. The ranks cut the cube into slabs along x; each
// point goes to its slab's rank and, as a halo, to the ranks of the slabs within a width of it.
// A point's neighbours are certain once the k-th is nearer than any point the halo leaves out
// could be; the halo doubles until every point's are. The answer is the one a single rank
// would find, whatever the ranks: the k nearest by squared distance, ties to the lower index.

#include <Teuchos_Comm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace hooke::io {

struct NeighbourPairs {
  /// i, j and |x_i - x_j|^2 (summed x, y, z) of each pair (i, j), i < j, sorted by i then j, each
  /// once; node indices are exact in a double up to 2^53, so one array of triples sorts and
  /// travels between the ranks in one piece.
  std::vector<std::array<double, 3>> pairs;
  int haloRounds = 0;  ///< how often the halo was sent out (at least once)
};

/// Collective: the pairs (i, j), i < j, where j is among the k nearest points to i or i among
/// the k nearest to j, of `numPoints` points in the cube [0, side]^3; rank p holds the x y z of
/// points blockStart(numPoints, P, p) on in `x` (network/network_block.hpp), and is given the
/// pairs whose i is in its block. k < numPoints.
NeighbourPairs nearestNeighbourPairs(const std::vector<double>& x, std::int64_t numPoints,
                                     std::int64_t k, double side, const Teuchos::Comm<int>& comm);

}  // namespace hooke::io
