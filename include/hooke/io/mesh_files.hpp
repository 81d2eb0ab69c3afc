#pragma once
// Meshes as networks: a triangle or tetrahedral mesh (or any cells) read from a legacy VTK file
// (ASCII, UNSTRUCTURED_GRID or POLYDATA, as VTK, ParaView and meshio write it), a Gmsh file
// (ASCII, formats 2.2 and 4.1) or a Wavefront OBJ file, its points the nodes and its cells'
// edges the links, each edge once.
//
// Each cell's edges: a line's and a polyline's segments, a polygon's (triangle, quad) sides,
// a tetrahedron's six edges, a hexahedron's, wedge's and pyramid's edges (VTK's node order).
// No diagonals are added: a quad or hexahedral mesh joined by its edges alone shears freely.
//
// One parser (parseMeshFile) reads each format a record at a time into a MeshSink, which either
// builds the Mesh whole (readMeshFile) or deals the records out to the ranks as rank 0 reads
// them (io/mesh_blocks.hpp), so that both readers refuse the same files with the same words and
// give the same numbers, bit for bit.

#include "hooke/core/error.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hooke::io {

/// The points of each named part of a mesh, sorted, each once: Gmsh's physical groups (by name,
/// or by tag where unnamed) and OBJ's groups (g); for Pinned Nodes/Mesh Groups.
using MeshGroups = std::map<std::string, std::vector<std::int64_t>>;

/// Which groups' points to keep (by name): a Gmsh mesh's physical volume names every point, and
/// only the groups a scene pins are needed. The others are listed with no points.
using GroupFilter = std::function<bool(const std::string& name)>;
inline bool allGroups(const std::string&) { return true; }

struct Mesh {
  std::vector<double> positions;    ///< 3 per point
  std::vector<std::int64_t> edges;  ///< 2 per edge, i < j, sorted by (i, j), each once
  std::vector<double> edgeLengths;  ///< each edge's length, in the mesh's coordinates
  /// The cells of the highest dimension present, for lumped masses: their points, and where
  /// each cell begins in `cellPoints` (one more offset than cells).
  std::vector<std::int64_t> cellPoints, cellOffsets;
  /// 1 lines, 2 polygons, 3 tetrahedra, -3 solids not all tetrahedra (0: points only).
  int cellDimension = 0;
  MeshGroups groups;
};

/// Reads `path` (.vtk, .msh or .obj, by its extension). Throws InputError naming the file, the line
/// and the value for anything malformed, an index out of range, a non-finite coordinate or a
/// cell type it does not know.
Mesh readMeshFile(const std::string& path, const GroupFilter& keep = allGroups);

/// Each point's share of its cells' measure (length, area or volume of the cells of the
/// highest dimension), at `positions` (the mesh's after scaling): each simplex (a polyline's
/// segment, a triangle of a polygon's fan, a tetrahedron) shared equally by its points, the row
/// sums of the consistent mass matrix of linear simplices. Throws
/// InputError naming `path` for a solid cell other than a tetrahedron, a degenerate
/// (zero-measure) cell or a point in no cell.
std::vector<double> lumpedMeasure(const Mesh& mesh, const std::vector<double>& positions,
                                  const std::string& path);

// ---------------------------------------------------------------------------------------------
// The pieces both readers share.

/// What a cell is, which gives its dimension and its edges.
enum class CellShape : std::int8_t { Polyline, Polygon, Tetrahedron, Hexahedron, Wedge, Pyramid };

/// 1, 2 or 3.
int dimensionOf(CellShape shape);

/// What a mesh file holds, in the file's order, as the parser finds it; its indices checked.
class MeshSink {
 public:
  virtual ~MeshSink() = default;
  /// Once, before the first point: how many points the mesh has.
  virtual void beginPoints(std::int64_t count) = 0;
  /// The next point's x y z.
  virtual void point(const std::array<double, 3>& x) = 0;
  /// A cell: its shape and its points, each an index below the point count.
  virtual void cell(CellShape shape, const std::vector<std::int64_t>& points) = 0;
};

/// Reads `path` (as readMeshFile) into `sink` and returns its groups. Holds none of the points
/// or cells itself, only what the groups `keep` needs (and a map of Gmsh's node tags to points
/// where the tags do not follow each other). Throws InputError as readMeshFile does.
MeshGroups parseMeshFile(const std::string& path, MeshSink& sink,
                         const GroupFilter& keep = allGroups);

/// A mesh's cells as they arrive: the edges of all of them, each once (the list made unique
/// whenever it has doubled, so that it holds about the mesh's edges, not its cells' edges), and
/// by dimension the points of each cell with its index among the cells of its dimension.
class MeshCells {
 public:
  void add(CellShape shape, const std::int64_t* points, std::size_t count, std::int64_t index);

  /// The edges (i, j), i < j, sorted, each once.
  std::vector<std::pair<std::int64_t, std::int64_t>>& uniqueEdges();
  /// Whether this holds cells of `dimension`.
  bool has(int dimension) const { return offsets_[dimension].size() > 1; }
  /// Whether each solid held is a tetrahedron.
  bool tetrahedraOnly() const { return tetrahedraOnly_; }
  /// The cells of `dimension`, taken: their points, their offsets (one more than cells) and
  /// their indices among the cells of that dimension.
  void take(int dimension, std::vector<std::int64_t>& points, std::vector<std::int64_t>& offsets,
            std::vector<std::int64_t>& indices);

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> edges_;
  std::size_t compactAt_ = std::size_t{1} << 20;
  std::array<std::vector<std::int64_t>, 4> points_, offsets_ = {{{0}, {0}, {0}, {0}}}, indices_;
  bool tetrahedraOnly_ = true;
};

/// Throws InputError naming `path` unless cells of `cellDimension` (Mesh's) can lump masses.
void checkLumpable(int cellDimension, const std::string& path);
/// The errors of lumpedMeasure: cell `cell` of `dimension` has no measure; point `point` is in
/// no cell.
InputError zeroMeasure(const std::string& path, std::int64_t cell, int dimension);
InputError inNoCell(const std::string& path, std::int64_t point);

/// |a − b| of two points' x y z: an edge's length, which both readers compute alike.
inline double distance(const double* a, const double* b) {
  double sum = 0;
  for (int c = 0; c < 3; ++c) sum += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(sum);
}

/// The simplices of one cell of `dimension` (1 a polyline, 2 a polygon, 3 a tetrahedron) with
/// points p[0], ..., p[count - 1], at coordinates x(i) (x y z of point i): `lump(measure, points,
/// n)` for each simplex, in order, with its measure and its n points. Returns the cell's measure.
template <class Position, class Lump>
double lumpCell(int dimension, const std::int64_t* p, std::size_t count, const Position& x,
                Lump&& lump) {
  double measure = 0;
  const auto simplex = [&](double part, std::array<std::int64_t, 4> points, int n) {
    measure += part;
    lump(part, points.data(), n);
  };
  // (b − a) × (c − a).
  const auto cross = [&](std::int64_t a, std::int64_t b, std::int64_t c) {
    const double *xa = x(a), *xb = x(b), *xc = x(c);
    std::array<double, 3> u{}, v{};
    for (int k = 0; k < 3; ++k) {
      u[k] = xb[k] - xa[k];
      v[k] = xc[k] - xa[k];
    }
    return std::array<double, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                 u[0] * v[1] - u[1] * v[0]};
  };
  if (dimension == 1) {
    for (std::size_t k = 0; k + 1 < count; ++k) {
      simplex(distance(x(p[k]), x(p[k + 1])), {p[k], p[k + 1]}, 2);
    }
  } else if (dimension == 2) {
    for (std::size_t k = 1; k + 1 < count; ++k) {
      const auto t = cross(p[0], p[k], p[k + 1]);
      simplex(0.5 * std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), {p[0], p[k], p[k + 1]}, 3);
    }
  } else {
    const auto t = cross(p[0], p[1], p[2]);
    const double *x0 = x(p[0]), *x3 = x(p[3]);
    double volume = 0;
    for (int a = 0; a < 3; ++a) volume += t[a] * (x3[a] - x0[a]);
    simplex(std::abs(volume) / 6, {p[0], p[1], p[2], p[3]}, 4);
  }
  return measure;
}

}  // namespace hooke::io
