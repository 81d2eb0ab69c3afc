#pragma once
// A mesh file read into blocks (network/network_block.hpp), so that no rank holds the mesh
// whole: rank 0 parses it (io/mesh_files.hpp) and deals each record out as it reads it, every
// point to the holder of its block and the cells, a chunk at a time, to each rank in turn. The
// ranks then find the edges together: each goes to the holder of its lower point, where the
// edges are made unique, numbered in order and dealt to the link blocks. A point's lumped mass
// is summed in the order of the cells, as readMeshFile's is, so that the blocks are those of
// the mesh read whole, bit for bit. What rank 0 still holds whole: the groups a scene pins
// (every rank's, as NetworkInfo's), and Gmsh's map of node tags where the tags do not follow
// each other.

#include "hooke/io/mesh_files.hpp"
#include "hooke/network/network_block.hpp"

#include <Teuchos_Comm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hooke::io {

/// A rank's share of a mesh's cells of its highest dimension, for lumped masses.
struct CellBlock {
  /// The points of each cell, where each begins in `points` (one more offset than cells), and
  /// each cell's index among the mesh's cells of that dimension (increasing).
  std::vector<std::int64_t> points, offsets = {0}, indices;
  int dimension = 0;  ///< Mesh::cellDimension, the whole mesh's
};

struct MeshBlock {
  /// This rank's block of the mesh's points (positions; firstNode, whole.numNodes) and of its
  /// edges (linkNodes; restLength, each edge's length; firstLink, whole.numLinks), the groups in
  /// whole.nodeGroups. Masses are NaN (not given yet); velocities and stiffness are empty.
  NetworkBlock network;
  CellBlock cells;
};

/// Cell records rank 0 sends a rank at a time: about 2 MB.
inline constexpr std::int64_t kMeshChunk = std::int64_t{1} << 18;

/// Collective: this rank's block of readMeshFile(path, keep), bit for bit. `chunk`: the numbers of
/// cell records (a shape, an index, a count and the points of each cell) sent a rank at a time.
/// Rank 0's InputError (readMeshFile's) is raised on every rank.
MeshBlock readMeshBlock(const std::string& path, const Teuchos::Comm<int>& comm,
                        const GroupFilter& keep = allGroups, std::int64_t chunk = kMeshChunk);

/// Cells whose lumped parts the ranks exchange at a time: 6 MB of a tetrahedral mesh's parts,
/// which may all go to one rank (the holder of the points of neighbouring cells).
inline constexpr std::int64_t kLumpRound = std::int64_t{1} << 16;

/// Collective: lumpedMeasure of the mesh, for `block`'s points, at its positions (after
/// scaling), summed point by point in the order of the cells, `round` cells (by index) at a
/// time; its errors on every rank.
std::vector<double> lumpedMeasure(const CellBlock& cells, const NetworkBlock& block,
                                  const std::string& path, const Teuchos::Comm<int>& comm,
                                  std::int64_t round = kLumpRound);

}  // namespace hooke::io
