#pragma once
// Where every 3x3 block of the Newton matrix lives in the local CRS values array.
//
// The graph is built once (see jacobian_graph.hpp), and its layout is simple: the three rows of
// an owned node k have the same columns -- three for each neighbour, sorted by column index --
// so row 3k+a starts at rowStart(k) + a * rowLength(k), and the block of neighbour n starts at
// the same in-row offset in all three rows. One in-row offset per (row node, column node) pair
// therefore locates all nine entries of a block.
//
// Why precompute: a measured prototype spent 96 % of its matrix fill in sumIntoValues' search
// for the column in 57-entry rows. With the offsets, a link's contribution is nine plain adds.

#include "hooke/core/types.hpp"

namespace hooke {

/// Who writes a node's rows within one kernel, said at every add so that the choice is seen
/// where it is made. Single: the kernel gives each owned row to one thread (a loop over owned
/// nodes, a gather over the incidence), so plain adds are safe under threads. Shared: threads
/// may meet on a row (a loop over targets, where two may name one node), so adds are atomic
/// when threads run.
enum class Writers { Single, Shared };

struct BlockLayout {
  /// Per owned node k: index in the values array of the first entry of row 3k.
  Kokkos::View<size_t*, DeviceType> rowStart;
  /// Per owned node: entries in each of its three rows (3 * number of column nodes).
  OrdinalView rowLength;
  /// Per owned node: in-row offset of its own (diagonal) block.
  OrdinalView diagonal;
  /// Per incidence entry i of owned node k (DistributedNetwork::Incidence): in-row offset, in
  /// k's rows, of the block of the link's other end. In incidence order, so that gathers read
  /// it in sequence.
  OrdinalView endBlock;

  /// Adds s * B to the block at in-row offset `offset` of node k's rows (B row-major).
  template <Writers kWriters>
  KOKKOS_INLINE_FUNCTION void addBlock(const ValuesView& values, LocalOrdinal k,
                                       LocalOrdinal offset, double s, const double B[9]) const {
    const size_t start = rowStart(k) + offset;
    const size_t stride = rowLength(k);
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b)
        add<kWriters>(values(start + a * stride + b), s * B[3 * a + b]);
  }

  /// Overwrites the block at in-row offset `offset` of node k's rows with s * B. Only a kernel
  /// that gives each row to one thread can overwrite.
  KOKKOS_INLINE_FUNCTION void setBlock(const ValuesView& values, LocalOrdinal k,
                                       LocalOrdinal offset, double s, const double B[9]) const {
    const size_t start = rowStart(k) + offset;
    const size_t stride = rowLength(k);
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b) values(start + a * stride + b) = s * B[3 * a + b];
  }

  /// Adds s to the three diagonal entries of node k's own block.
  template <Writers kWriters>
  KOKKOS_INLINE_FUNCTION void addDiagonal(const ValuesView& values, LocalOrdinal k,
                                          double s) const {
    const size_t start = rowStart(k) + diagonal(k);
    const size_t stride = rowLength(k);
    for (int a = 0; a < kDim; ++a) add<kWriters>(values(start + a * stride + a), s);
  }

 private:
  template <Writers kWriters>
  KOKKOS_INLINE_FUNCTION static void add(double& entry, double v) {
    if constexpr (kWriters == Writers::Shared)
      scatterAdd(entry, v);
    else
      entry += v;
  }
};

}  // namespace hooke
