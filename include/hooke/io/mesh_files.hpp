#pragma once
// Meshes as networks: a triangle or tetrahedral mesh (or any cells) read from a legacy VTK file
// (ASCII, UNSTRUCTURED_GRID or POLYDATA, as VTK, ParaView and meshio write it), a Gmsh file
// (ASCII, formats 2.2 and 4.1) or a Wavefront OBJ file, its points the nodes and its cells'
// edges the links, each edge once.
//
// Each cell's edges: a line's and a polyline's segments, a polygon's (triangle, quad) sides,
// a tetrahedron's six edges, a hexahedron's, wedge's and pyramid's edges (VTK's node order).
// No diagonals are added: a quad or hexahedral mesh joined by its edges alone shears freely.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hooke::io {

struct Mesh {
  std::vector<double> positions;    ///< 3 per point
  std::vector<std::int64_t> edges;  ///< 2 per edge, i < j, sorted by (i, j), each once
  std::vector<double> edgeLengths;  ///< each edge's length, in the mesh's coordinates
  /// The cells of the highest dimension present, for lumped masses: their points, and where
  /// each cell begins in `cellPoints` (one more offset than cells).
  std::vector<std::int64_t> cellPoints, cellOffsets;
  int cellDimension = 0;  ///< 1 lines, 2 polygons, 3 solids (0: points only)
  /// The points of each named part of the mesh, sorted: Gmsh's physical groups (by name, or by
  /// tag where unnamed) and OBJ's groups (g); for Pinned Nodes/Mesh Groups.
  std::map<std::string, std::vector<std::int64_t>> groups;
};

/// Reads `path` (.vtk, .msh or .obj, by its extension). Throws InputError naming the file, the line
/// and the value for anything malformed, an index out of range, a non-finite coordinate or a
/// cell type it does not know.
Mesh readMeshFile(const std::string& path);

/// Each point's share of its cells' measure (length, area or volume of the cells of the
/// highest dimension), at `positions` (the mesh's after scaling): each simplex (a polyline's
/// segment, a triangle of a polygon's fan, a tetrahedron) shared equally by its points, the row
/// sums of the consistent mass matrix of linear simplices. Throws
/// InputError naming `path` for a solid cell other than a tetrahedron, a degenerate
/// (zero-measure) cell or a point in no cell.
std::vector<double> lumpedMeasure(const Mesh& mesh, const std::vector<double>& positions,
                                  const std::string& path);

}  // namespace hooke::io
