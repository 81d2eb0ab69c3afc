#include "hooke/io/mesh_files.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/input_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <utility>

namespace hooke::io {

namespace {

/// The whitespace-separated words of a text file with the line each is on: VTK's legacy format
/// lets a record run over several lines.
class Words {
 public:
  explicit Words(const std::string& path) : path_(path) {
    auto in = openTextFile(path);
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }
  /// The next line's text, whole (for VTK's header lines); false at the end.
  bool nextLine(std::string& text) {
    if (line_ >= lines_.size()) return false;
    text = lines_[line_++];
    words_.clear();
    return true;
  }
  /// The next word, or "" at the end of the file.
  std::string next() {
    while (words_.empty()) {
      if (line_ >= lines_.size()) return "";
      std::istringstream in(lines_[line_]);
      for (std::string word; in >> word;) words_.push_back(word);
      std::reverse(words_.begin(), words_.end());
      wordLine_ = static_cast<long>(++line_);
    }
    std::string word = std::move(words_.back());
    words_.pop_back();
    return word;
  }
  double real() {
    const std::string word = next();
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0') throw error("expected a number", word);
    if (!std::isfinite(value)) throw error("a coordinate is not finite", word);
    return value;
  }
  std::int64_t integer(const char* what) {
    const std::string word = next();
    char* end = nullptr;
    const long long value = std::strtoll(word.c_str(), &end, 10);
    if (word.empty() || *end != '\0' || value < 0)
      throw error(std::string("expected ") + what + " (an integer >= 0)", word);
    return value;
  }
  InputError error(const std::string& message, const std::string& text = std::string()) const {
    return InputError::at(path_, wordLine_ ? wordLine_ : static_cast<long>(line_), message, text);
  }

 private:
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0;
  std::vector<std::string> words_;
  long wordLine_ = 0;
};

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

/// What a mesh is made of while it is read: its cells by dimension, to keep the highest.
struct Cells {
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  std::array<std::vector<std::int64_t>, 4> points, offsets = {{{0}, {0}, {0}, {0}}};
  std::array<bool, 4> tetrahedraOnly = {{true, true, true, true}};

  void add(int dimension, const std::vector<std::int64_t>& cell,
           const std::vector<std::pair<int, int>>& cellEdges, bool tetrahedron) {
    for (const auto& [a, b] : cellEdges)
      if (cell[a] != cell[b])
        edges.emplace_back(std::min(cell[a], cell[b]), std::max(cell[a], cell[b]));
    auto& p = points[dimension];
    p.insert(p.end(), cell.begin(), cell.end());
    offsets[dimension].push_back(static_cast<std::int64_t>(p.size()));
    if (dimension == 3 && !tetrahedron) tetrahedraOnly[3] = false;
  }
};

std::vector<std::pair<int, int>> cycle(std::size_t n) {
  std::vector<std::pair<int, int>> edges;
  for (std::size_t i = 0; i < n; ++i)
    edges.emplace_back(static_cast<int>(i), static_cast<int>((i + 1) % n));
  return edges;
}

std::vector<std::pair<int, int>> chain(std::size_t n) {
  std::vector<std::pair<int, int>> edges;
  for (std::size_t i = 0; i + 1 < n; ++i)
    edges.emplace_back(static_cast<int>(i), static_cast<int>(i + 1));
  return edges;
}

/// One VTK cell of `type` with its points (VTK's numbering of the cell's points); throws for a
/// type Hooke does not read.
void addVtkCell(Cells& cells, int type, const std::vector<std::int64_t>& cell, const Words& words) {
  const auto need = [&](std::size_t n, const char* name) {
    if (cell.size() != n)
      throw words.error(std::string("a ") + name + " has " + std::to_string(n) + " points, not " +
                        std::to_string(cell.size()));
  };
  switch (type) {
    case 1:  // vertex
    case 2:  // poly-vertex
      return;
    case 3:
      need(2, "line");
      return cells.add(1, cell, chain(2), false);
    case 4:
      return cells.add(1, cell, chain(cell.size()), false);
    case 5:
      need(3, "triangle");
      return cells.add(2, cell, cycle(3), false);
    case 7:
      return cells.add(2, cell, cycle(cell.size()), false);
    case 9:
      need(4, "quad");
      return cells.add(2, cell, cycle(4), false);
    case 10:
      need(4, "tetrahedron");
      return cells.add(3, cell, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, true);
    case 12:
      need(8, "hexahedron");
      return cells.add(3, cell,
                       {{0, 1},
                        {1, 2},
                        {2, 3},
                        {3, 0},
                        {4, 5},
                        {5, 6},
                        {6, 7},
                        {7, 4},
                        {0, 4},
                        {1, 5},
                        {2, 6},
                        {3, 7}},
                       false);
    case 13:
      need(6, "wedge");
      return cells.add(
          3, cell, {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}}, false);
    case 14:
      need(5, "pyramid");
      return cells.add(3, cell, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}},
                       false);
    default:
      throw words.error("VTK cell type " + std::to_string(type) +
                        " is not one Hooke reads (lines 3, 4; polygons 5, 7, 9; solids 10, 12, "
                        "13, 14)");
  }
}

/// Reads `count` cells of a connectivity block ("n i j k ..." each), checking every index.
std::vector<std::vector<std::int64_t>> readVtkConnectivity(Words& words, std::int64_t count,
                                                           std::int64_t numPoints) {
  std::vector<std::vector<std::int64_t>> cells(static_cast<std::size_t>(count));
  for (auto& cell : cells) {
    const auto n = words.integer("the number of points of a cell");
    for (std::int64_t k = 0; k < n; ++k) {
      const auto index = words.integer("a point index");
      if (index >= numPoints)
        throw words.error("point index " + std::to_string(index) + " is out of range [0, " +
                              std::to_string(numPoints) + ")",
                          std::to_string(index));
      cell.push_back(index);
    }
  }
  return cells;
}

void readVtk(const std::string& path, Mesh& mesh, Cells& cells) {
  Words words(path);
  std::string line;
  if (!words.nextLine(line) || line.rfind("# vtk DataFile", 0) != 0)
    throw InputError::at(path, 1, "not a legacy VTK file: it must start '# vtk DataFile'", line);
  words.nextLine(line);  // the title
  if (!words.nextLine(line) || upper(line).find("ASCII") == std::string::npos)
    throw InputError::at(path, 3, "Hooke reads ASCII legacy VTK files, not BINARY ones", line);
  std::string dataset;
  std::int64_t numPoints = -1;
  std::vector<std::vector<std::int64_t>> unstructured;
  for (std::string word = words.next(); !word.empty(); word = words.next()) {
    const std::string key = upper(word);
    if (key == "DATASET") {
      dataset = upper(words.next());
      if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
        throw words.error("Hooke reads VTK's UNSTRUCTURED_GRID and POLYDATA datasets", dataset);
    } else if (key == "POINTS") {
      numPoints = words.integer("the number of points");
      words.next();  // the type: float or double, read as double either way
      mesh.positions.resize(static_cast<std::size_t>(3 * numPoints));
      for (double& x : mesh.positions) x = words.real();
    } else if (key == "CELLS" || key == "POLYGONS" || key == "LINES" || key == "VERTICES") {
      if (numPoints < 0) throw words.error(key + " before POINTS");
      const auto count = words.integer("the number of cells");
      words.integer("the size of the cell list");
      auto block = readVtkConnectivity(words, count, numPoints);
      if (key == "CELLS") {
        unstructured = std::move(block);
      } else {
        for (const auto& cell : block)
          addVtkCell(cells, key == "POLYGONS" ? 7 : key == "LINES" ? 4 : 2, cell, words);
      }
    } else if (key == "CELL_TYPES") {
      const auto count = words.integer("the number of cell types");
      if (count != static_cast<std::int64_t>(unstructured.size()))
        throw words.error("CELL_TYPES lists " + std::to_string(count) + " types for " +
                          std::to_string(unstructured.size()) + " CELLS");
      for (const auto& cell : unstructured)
        addVtkCell(cells, static_cast<int>(words.integer("a cell type")), cell, words);
    } else if (key == "POINT_DATA" || key == "CELL_DATA" || key == "FIELD") {
      break;  // data arrays come after the geometry; Hooke reads none of them
    } else if (key == "TRIANGLE_STRIPS" || key == "METADATA") {
      throw words.error("VTK " + key +
                        " are not read; write the mesh's cells as CELLS or "
                        "POLYGONS");
    } else {
      throw words.error("unexpected word in a legacy VTK file", word);
    }
  }
  if (numPoints < 0) throw InputError::at(path, 0, "no POINTS in the VTK file");
}

/// An OBJ index ("7", "7/2", "7//3", "-1") as a 0-based point index.
std::int64_t objIndex(const std::string& word, std::int64_t numPoints, const std::string& path,
                      long line) {
  const std::string number = word.substr(0, word.find('/'));
  char* end = nullptr;
  const long long value = std::strtoll(number.c_str(), &end, 10);
  if (number.empty() || *end != '\0' || value == 0)
    throw InputError::at(path, line, "expected a vertex index (1-based, or negative from the end)",
                         word);
  const long long index = value > 0 ? value - 1 : numPoints + value;
  if (index < 0 || index >= numPoints)
    throw InputError::at(path, line,
                         "vertex index " + number + " is out of range: " +
                             std::to_string(numPoints) + " vertices so far (OBJ counts from 1)",
                         word);
  return index;
}

void readObj(const std::string& path, Mesh& mesh, Cells& cells) {
  auto in = openTextFile(path);
  std::string text;
  for (long line = 1; std::getline(in, text); ++line) {
    std::istringstream words(text.substr(0, text.find('#')));
    std::string kind;
    if (!(words >> kind)) continue;
    const auto numPoints = static_cast<std::int64_t>(mesh.positions.size() / 3);
    if (kind == "v") {
      for (int a = 0; a < 3; ++a) {
        std::string word;
        words >> word;
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        if (word.empty() || *end != '\0')
          throw InputError::at(path, line, "a vertex needs three numbers", word);
        if (!std::isfinite(value)) throw InputError::at(path, line, "not finite", word);
        mesh.positions.push_back(value);
      }
    } else if (kind == "f" || kind == "l") {
      std::vector<std::int64_t> cell;
      for (std::string word; words >> word;) cell.push_back(objIndex(word, numPoints, path, line));
      const bool face = kind == "f";
      if (cell.size() < (face ? 3u : 2u))
        throw InputError::at(
            path, line,
            face ? "a face needs 3 vertices or more" : "a line needs 2 vertices or more");
      cells.add(face ? 2 : 1, cell, face ? cycle(cell.size()) : chain(cell.size()), false);
    }
    // Texture coordinates, normals, groups, materials and smoothing carry no mechanics.
  }
}

double distance(const std::vector<double>& x, std::int64_t i, std::int64_t j) {
  double sum = 0;
  for (int a = 0; a < 3; ++a) sum += (x[3 * i + a] - x[3 * j + a]) * (x[3 * i + a] - x[3 * j + a]);
  return std::sqrt(sum);
}

/// (b − a) × (c − a) of points a, b, c of `x`.
std::array<double, 3> cross(const std::vector<double>& x, std::int64_t a, std::int64_t b,
                            std::int64_t c) {
  std::array<double, 3> u{}, v{};
  for (int k = 0; k < 3; ++k) {
    u[k] = x[3 * b + k] - x[3 * a + k];
    v[k] = x[3 * c + k] - x[3 * a + k];
  }
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

}  // namespace

Mesh readMeshFile(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  Mesh mesh;
  Cells cells;
  if (extension == ".vtk")
    readVtk(path, mesh, cells);
  else if (extension == ".obj")
    readObj(path, mesh, cells);
  else
    throw InputError::at(path, 0,
                         "a mesh file is a legacy VTK file (.vtk) or a Wavefront OBJ file (.obj)",
                         extension);
  if (mesh.positions.empty()) throw InputError::at(path, 0, "the mesh has no points");
  std::sort(cells.edges.begin(), cells.edges.end());
  cells.edges.erase(std::unique(cells.edges.begin(), cells.edges.end()), cells.edges.end());
  for (const auto& [i, j] : cells.edges) {
    mesh.edges.push_back(i);
    mesh.edges.push_back(j);
  }
  for (int d = 3; d >= 1; --d)
    if (cells.offsets[d].size() > 1) {
      mesh.cellDimension = d;
      mesh.cellPoints = std::move(cells.points[d]);
      mesh.cellOffsets = std::move(cells.offsets[d]);
      if (d == 3 && !cells.tetrahedraOnly[3]) mesh.cellDimension = -3;
      break;
    }
  return mesh;
}

std::vector<double> lumpedMeasure(const Mesh& mesh, const std::vector<double>& positions,
                                  const std::string& path) {
  if (mesh.cellDimension == -3)
    throw InputError::at(path, 0,
                         "lumped masses of solid cells other than tetrahedra are not computed; "
                         "give the mesh's nodes a Node Mass or a Mass File instead");
  if (mesh.cellDimension == 0)
    throw InputError::at(path, 0, "the mesh has no cells to lump masses from");
  std::vector<double> share(positions.size() / 3, 0.0);
  const auto& p = mesh.cellPoints;
  for (std::size_t c = 0; c + 1 < mesh.cellOffsets.size(); ++c) {
    const auto begin = static_cast<std::size_t>(mesh.cellOffsets[c]);
    const auto n = static_cast<std::size_t>(mesh.cellOffsets[c + 1]) - begin;
    double measure = 0;
    if (mesh.cellDimension == 1) {
      for (std::size_t k = 0; k + 1 < n; ++k)
        measure += distance(positions, p[begin + k], p[begin + k + 1]);
    } else if (mesh.cellDimension == 2) {
      // A polygon's area as its fan's vector area: exact for a planar polygon.
      std::array<double, 3> area{};
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const auto t = cross(positions, p[begin], p[begin + k], p[begin + k + 1]);
        for (int a = 0; a < 3; ++a) area[a] += t[a];
      }
      measure = 0.5 * std::sqrt(area[0] * area[0] + area[1] * area[1] + area[2] * area[2]);
    } else {
      const auto t = cross(positions, p[begin], p[begin + 1], p[begin + 2]);
      double volume = 0;
      for (int a = 0; a < 3; ++a)
        volume += t[a] * (positions[3 * p[begin + 3] + a] - positions[3 * p[begin] + a]);
      measure = std::abs(volume) / 6;
    }
    if (!(measure > 0))
      throw InputError::at(path, 0,
                           "cell " + std::to_string(c) + " has zero " +
                               (mesh.cellDimension == 1   ? "length"
                                : mesh.cellDimension == 2 ? "area"
                                                          : "volume") +
                               ": its points' lumped masses would be wrong");
    for (std::size_t k = 0; k < n; ++k) share[p[begin + k]] += measure / static_cast<double>(n);
  }
  for (std::size_t i = 0; i < share.size(); ++i)
    if (share[i] == 0)
      throw InputError::at(path, 0,
                           "point " + std::to_string(i) +
                               " belongs to no cell, so it has no lumped mass; give the mesh's "
                               "nodes a Node Mass instead");
  return share;
}

}  // namespace hooke::io
