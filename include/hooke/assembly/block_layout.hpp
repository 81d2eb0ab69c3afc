#pragma once
// Where every 3x3 block of the Newton matrix lives in a values array: the local CRS values of a
// Tpetra::CrsMatrix (point rows), or the block store of a BlockJacobian (lower blocks).
//
// The graph is built once (see jacobian_graph.hpp), and its layout is simple: owned node k has
// a sorted list of column nodes (overlap indices: those left of the diagonal, itself, those
// right of it, then the ghosts), and its three rows hold one 3x3 block for each.
//
// Point rows: the three rows of k have the same columns, three for each column node, so row
// 3k+a starts at base(k) + a * rowStride(k), and the block of column node c starts at the same
// in-row offset 3 c in all three rows.
// Lower blocks: only the blocks CG with block SGS by Eisenstat's trick reads are stored, 9
// values each, row-major, node after node: those left of the diagonal, the diagonal, those of
// ghost columns. Those right of the diagonal are the left ones' transposes (every effect's
// tangent is symmetric where this storage is used) and are not written.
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
  /// Per owned node k: index in the values array of entry (0, 0) of its first block.
  Kokkos::View<size_t*, DeviceType> base;
  /// Per owned node: the distance in the values array from a block's row a to its row a + 1.
  OrdinalView rowStride;
  /// Per owned node: how many column nodes (blocks) its rows have, stored or not.
  OrdinalView blocks;
  /// Per owned node: the index of its own (diagonal) block among them.
  OrdinalView diagonal;
  /// Per owned node: the first block after the diagonal that is stored (with lower blocks, the
  /// first ghost column's; with point rows, diagonal + 1: every block is).
  OrdinalView kept;
  /// Per incidence entry i of owned node k (DistributedNetwork::Incidence): the index, among
  /// k's blocks, of the block of the link's other end. In incidence order, so that gathers read
  /// it in sequence.
  OrdinalView endBlock;
  /// Per owned node k, the overlap node of its block c is columnNode(firstBlock(k) + c).
  Kokkos::View<size_t*, DeviceType> firstBlock;
  OrdinalView columnNode;
  /// The distance in the values array from one stored block of a node to the next (3 in point
  /// rows, 9 in lower blocks).
  LocalOrdinal blockStep = kDim;

  /// Whether block c of node k has a place in the values array.
  KOKKOS_INLINE_FUNCTION bool stored(LocalOrdinal k, LocalOrdinal c) const {
    return c <= diagonal(k) || c >= kept(k);
  }
  /// Where entry (0, 0) of stored block c of node k is.
  KOKKOS_INLINE_FUNCTION size_t entry(LocalOrdinal k, LocalOrdinal c) const {
    const LocalOrdinal place = c <= diagonal(k) ? c : c - (kept(k) - diagonal(k) - 1);
    return base(k) + static_cast<size_t>(blockStep) * place;
  }

  /// Adds s * B to block c of node k's rows (B row-major); nothing where it is not stored.
  template <Writers kWriters>
  KOKKOS_INLINE_FUNCTION void addBlock(const ValuesView& values, LocalOrdinal k, LocalOrdinal c,
                                       double s, const double B[9]) const {
    if (!stored(k, c)) return;
    const size_t start = entry(k, c);
    const size_t stride = rowStride(k);
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b)
        add<kWriters>(values(start + a * stride + b), s * B[3 * a + b]);
  }

  /// Overwrites block c of node k's rows with s * B. Only a kernel that gives each row to one
  /// thread can overwrite.
  KOKKOS_INLINE_FUNCTION void setBlock(const ValuesView& values, LocalOrdinal k, LocalOrdinal c,
                                       double s, const double B[9]) const {
    if (!stored(k, c)) return;
    const size_t start = entry(k, c);
    const size_t stride = rowStride(k);
    for (int a = 0; a < kDim; ++a)
      for (int b = 0; b < kDim; ++b) values(start + a * stride + b) = s * B[3 * a + b];
  }

  /// Entry (a, b) of stored block c of node k.
  KOKKOS_INLINE_FUNCTION double& at(const ValuesView& values, LocalOrdinal k, LocalOrdinal c, int a,
                                    int b) const {
    return values(entry(k, c) + a * static_cast<size_t>(rowStride(k)) + b);
  }

  /// Adds s to the three diagonal entries of node k's own block.
  template <Writers kWriters>
  KOKKOS_INLINE_FUNCTION void addDiagonal(const ValuesView& values, LocalOrdinal k,
                                          double s) const {
    for (int a = 0; a < kDim; ++a) add<kWriters>(at(values, k, diagonal(k), a, a), s);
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
