#pragma once
// Where every 3x3 block of the Newton matrix lives in a values array: the local CRS values of a
// Tpetra::CrsMatrix (point rows), or the block store of a BlockJacobian (lower blocks).
//
// The graph is built once (see jacobian_graph.hpp), and its layout is simple: owned node k has
// a sorted list of column nodes (overlap indices: those left of the diagonal, itself, those
// right of it, then the ghosts), and its three rows hold one 3x3 block for each.
//
// Point rows: the three rows of k have the same columns, three for each column node, so row
// 3k+a starts at 9 firstBlock(k) + a * rowStride(k), and the block of column node c starts at
// the same in-row offset 3 c in all three rows.
// Lower blocks: only the blocks CG with block SGS by Eisenstat's trick reads are stored, 9
// values each, row-major: every node's diagonal block first, node after node, then per node its
// blocks left of the diagonal and those of its ghost columns. Those right of the diagonal are
// the left ones' transposes (every effect's tangent is symmetric where this storage is used)
// and are not written. The diagonal blocks apart, since the sweeps and CG's preconditioner D
// stream them by themselves: interleaved with the rest, D's product took 7 % of a 50^3 run.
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
  /// Per owned node: the index of its own (diagonal) block among its blocks.
  OrdinalView diagonal;
  /// Per incidence entry i of owned node k (DistributedNetwork::Incidence): the index, among
  /// k's blocks, of the block of the link's other end. In incidence order, so that gathers read
  /// it in sequence.
  OrdinalView endBlock;
  /// Per owned node k, and one past the last: its first block's place among all nodes'
  /// blocks; the overlap node of its block c is columnNode(firstBlock(k) + c).
  Kokkos::View<size_t*, DeviceType> firstBlock;
  OrdinalView columnNode;

  /// Which of the two the values array is.
  bool lowerBlocks = false;
  /// Lower blocks, per owned node: where entry (0, 0) of its first off-diagonal block is, and
  /// its first block after the diagonal that is stored (its first ghost column's). Point rows
  /// need neither: node k's rows start at 9 firstBlock(k), and every block is stored.
  Kokkos::View<size_t*, DeviceType> base;
  OrdinalView kept;

  /// How many column nodes (blocks) node k's rows have, stored or not.
  KOKKOS_INLINE_FUNCTION LocalOrdinal count(LocalOrdinal k) const {
    return static_cast<LocalOrdinal>(firstBlock(k + 1) - firstBlock(k));
  }
  /// Whether block c of node k has a place in the values array.
  KOKKOS_INLINE_FUNCTION bool stored(LocalOrdinal k, LocalOrdinal c) const {
    return !lowerBlocks || c <= diagonal(k) || c >= kept(k);
  }
  /// Where entry (0, 0) of stored block c of node k is.
  KOKKOS_INLINE_FUNCTION size_t entry(LocalOrdinal k, LocalOrdinal c) const {
    constexpr size_t kBlock = kDim * kDim;
    if (!lowerBlocks) return kBlock * firstBlock(k) + kDim * static_cast<size_t>(c);
    if (c == diagonal(k)) return kBlock * static_cast<size_t>(k);
    const LocalOrdinal place = c < diagonal(k) ? c : c - kept(k) + diagonal(k);
    return base(k) + kBlock * static_cast<size_t>(place);
  }
  /// The distance in the values array from a block's row a to its row a + 1 at node k.
  KOKKOS_INLINE_FUNCTION size_t rowStride(LocalOrdinal k) const {
    return lowerBlocks ? kDim : kDim * static_cast<size_t>(count(k));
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
    return values(entry(k, c) + a * rowStride(k) + b);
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
