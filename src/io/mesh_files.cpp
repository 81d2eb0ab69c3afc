#include "hooke/io/mesh_files.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/input_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace hooke::io {

namespace {

/// The whitespace-separated words of a text file with the line each is on: VTK's legacy format
/// lets a record run over several lines. Read a line at a time, so that the text is never held
/// whole.
class Words {
 public:
  explicit Words(const std::string& path) : path_(path), in_(openTextFile(path)) {
    // The bytes the lines hold, each with its newline (a last line without one counted so too).
    const std::streamoff start = in_.tellg();
    in_.seekg(0, std::ios::end);
    const std::streamoff end = in_.tellg();
    bytes_ = static_cast<std::size_t>(end - start);
    if (end > start) {
      in_.seekg(end - 1);
      if (in_.get() != '\n') ++bytes_;
    }
    in_.seekg(start);
  }
  /// The next line's text, whole (for VTK's header lines); false at the end.
  bool nextLine(std::string& text) {
    if (!std::getline(in_, text)) return false;
    ++line_;
    words_.clear();
    return true;
  }
  /// The next word, or "" at the end of the file.
  std::string next() {
    while (words_.empty()) {
      if (!std::getline(in_, text_)) return "";
      std::istringstream in(text_);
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
  std::int64_t integer(const char* what, bool negative = false) {
    const std::string word = next();
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(word.c_str(), &end, 10);
    if (word.empty() || *end != '\0' || errno == ERANGE || (value < 0 && !negative))
      throw error(
          std::string("expected ") + what + (negative ? " (an integer)" : " (an integer >= 0)"),
          word);
    return value;
  }
  /// The line of the last word read.
  long line() const { return wordLine_; }
  /// Refuses a count of `count` items of at least `wordsPerItem` words each that the file
  /// cannot hold (each word takes two bytes or more), before anything is allocated for them.
  void plausible(std::int64_t count, int wordsPerItem, const char* what) const {
    if (static_cast<double>(count) * wordsPerItem * 2 > static_cast<double>(bytes_) + 2)
      throw error("the file says " + std::to_string(count) + " " + what + ", more than its " +
                  std::to_string(bytes_) + " bytes can hold");
  }
  InputError error(const std::string& message, const std::string& text = std::string()) const {
    return InputError::at(path_, wordLine_ ? wordLine_ : static_cast<long>(line_), message, text);
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::string text_;  ///< the line being read
  std::size_t line_ = 0, bytes_ = 0;
  std::vector<std::string> words_;
  long wordLine_ = 0;
};

std::string trimmedLine(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos ? std::string() : line.substr(first);
}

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
  std::size_t compactAt = std::size_t{1} << 20;

  /// The edges sorted by (i, j), each once.
  void uniqueEdges() {
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  }

  void add(int dimension, const std::vector<std::int64_t>& cell,
           const std::vector<std::pair<int, int>>& cellEdges, bool tetrahedron) {
    for (const auto& [a, b] : cellEdges)
      if (cell[a] != cell[b])
        edges.emplace_back(std::min(cell[a], cell[b]), std::max(cell[a], cell[b]));
    // Neighbouring cells share edges (a tetrahedral mesh's about five times each): the list is
    // made unique whenever it has doubled, so that it holds about the mesh's edges, not its
    // cells' edges.
    if (edges.size() >= compactAt) {
      uniqueEdges();
      compactAt = std::max(compactAt, 2 * edges.size());
    }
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

/// A point index of a cell, checked.
std::int64_t cellPoint(Words& words, std::int64_t numPoints) {
  const auto index = words.integer("a point index");
  if (index >= numPoints)
    throw words.error("point index " + std::to_string(index) + " is out of range [0, " +
                          std::to_string(numPoints) + ")",
                      std::to_string(index));
  return index;
}

/// VTK 5.1's cells: "OFFSETS type", `offsets` offsets, "CONNECTIVITY type", `size` indices.
std::vector<std::vector<std::int64_t>> readVtkOffsets(Words& words, std::int64_t offsets,
                                                      std::int64_t size, std::int64_t numPoints) {
  words.plausible(offsets + size, 1, "offsets and indices");
  if (upper(words.next()) != "OFFSETS") throw words.error("expected OFFSETS (VTK 5.1's cells)");
  words.next();  // the integer type
  std::vector<std::int64_t> offset(static_cast<std::size_t>(offsets));
  for (std::size_t k = 0; k < offset.size(); ++k) {
    offset[k] = words.integer("an offset");
    if ((k == 0 && offset[k] != 0) || (k > 0 && offset[k] < offset[k - 1]))
      throw words.error("offsets must start at 0 and not decrease", std::to_string(offset[k]));
  }
  if (offset.empty() || offset.back() != size)
    throw words.error("the last offset must be the connectivity's size, " + std::to_string(size));
  if (upper(words.next()) != "CONNECTIVITY")
    throw words.error("expected CONNECTIVITY after the OFFSETS");
  words.next();  // the integer type
  std::vector<std::vector<std::int64_t>> cells(offset.size() - 1);
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (auto k = offset[c]; k < offset[c + 1]; ++k)
      cells[c].push_back(cellPoint(words, numPoints));
  return cells;
}

/// Reads `count` cells of a connectivity block ("n i j k ..." each), checking every index.
std::vector<std::vector<std::int64_t>> readVtkConnectivity(Words& words, std::int64_t count,
                                                           std::int64_t size,
                                                           std::int64_t numPoints) {
  words.plausible(count, 2, "cells");
  std::vector<std::vector<std::int64_t>> cells(static_cast<std::size_t>(count));
  std::int64_t read = 0;
  for (auto& cell : cells) {
    const auto n = words.integer("the number of points of a cell");
    for (std::int64_t k = 0; k < n; ++k) cell.push_back(cellPoint(words, numPoints));
    read += 1 + static_cast<std::int64_t>(cell.size());
  }
  if (read != size)
    throw words.error("the cells hold " + std::to_string(read) + " numbers, the list's size says " +
                      std::to_string(size));
  return cells;
}

void readVtk(const std::string& path, Mesh& mesh, Cells& cells) {
  Words words(path);
  std::string line;
  if (!words.nextLine(line) || line.rfind("# vtk DataFile", 0) != 0)
    throw InputError::at(path, 1, "not a legacy VTK file: it must start '# vtk DataFile'", line);
  // Version 5.1 (VTK 9's writers) lists cells as OFFSETS and CONNECTIVITY arrays.
  const bool newLayout = line.find("Version 5") != std::string::npos;
  words.nextLine(line);  // the title
  if (!words.nextLine(line) || upper(line).find("ASCII") == std::string::npos)
    throw InputError::at(path, 3, "Hooke reads ASCII legacy VTK files, not BINARY ones", line);
  std::string dataset;
  std::int64_t numPoints = -1;
  std::vector<std::vector<std::int64_t>> unstructured;
  long cellsLine = 0;
  for (std::string word = words.next(); !word.empty(); word = words.next()) {
    const std::string key = upper(word);
    if (key == "DATASET") {
      dataset = upper(words.next());
      if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
        throw words.error("Hooke reads VTK's UNSTRUCTURED_GRID and POLYDATA datasets", dataset);
    } else if (key == "POINTS") {
      numPoints = words.integer("the number of points");
      words.plausible(numPoints, 3, "points");
      words.next();  // the type: float or double, read as double either way
      mesh.positions.resize(static_cast<std::size_t>(3 * numPoints));
      for (double& x : mesh.positions) x = words.real();
    } else if (key == "CELLS" || key == "POLYGONS" || key == "LINES" || key == "VERTICES") {
      if (numPoints < 0) throw words.error(key + " before POINTS");
      const auto count = words.integer("the number of cells");
      const auto size = words.integer("the size of the cell list");
      auto block = newLayout ? readVtkOffsets(words, count, size, numPoints)
                             : readVtkConnectivity(words, count, size, numPoints);
      if (key == "CELLS") {
        unstructured = std::move(block);
        cellsLine = words.line();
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
      unstructured.clear();
    } else if (key == "POINT_DATA" || key == "CELL_DATA") {
      break;  // data arrays come after the geometry; Hooke reads none of them
    } else if (key == "FIELD") {
      // Data of the dataset: "FIELD name arrays", each "name components tuples type" and values.
      words.next();
      for (auto arrays = words.integer("the number of arrays"); arrays > 0; --arrays) {
        words.next();
        const auto values = words.integer("components") * words.integer("tuples");
        words.plausible(values, 1, "values");
        words.next();
        for (std::int64_t v = 0; v < values; ++v) words.next();
      }
    } else if (key == "METADATA") {
      // Up to the blank line that ends it.
      while (words.nextLine(line) && !trimmedLine(line).empty()) {
      }
    } else if (key == "TRIANGLE_STRIPS") {
      throw words.error(
          "VTK triangle strips are not read; write the mesh's cells as CELLS or "
          "POLYGONS");
    } else {
      throw words.error("unexpected word in a legacy VTK file", word);
    }
  }
  if (numPoints < 0) throw InputError::at(path, 0, "no POINTS in the VTK file");
  if (!unstructured.empty())
    throw InputError::at(path, cellsLine, "CELLS without CELL_TYPES: the cells' types are missing");
}

/// Gmsh's first-order element types as VTK's cell types (the same order of their points).
int vtkTypeOfGmsh(std::int64_t type, const Words& words) {
  switch (type) {
    case 15:
      return 1;  // point
    case 1:
      return 3;  // line
    case 2:
      return 5;  // triangle
    case 3:
      return 9;  // quadrangle
    case 4:
      return 10;  // tetrahedron
    case 5:
      return 12;  // hexahedron
    case 6:
      return 13;  // prism
    case 7:
      return 14;  // pyramid
    default:
      throw words.error("Gmsh element type " + std::to_string(type) +
                        " is not one Hooke reads (first order: 1 lines, 2 triangles, 3 "
                        "quadrangles, 4 tetrahedra, 5 hexahedra, 6 prisms, 7 pyramids, 15 "
                        "points); export a first-order mesh");
  }
}

/// Points of an element of VTK type `type` (one of vtkTypeOfGmsh's).
std::size_t pointsOf(int type) {
  switch (type) {
    case 1:
      return 1;
    case 3:
      return 2;
    case 5:
      return 3;
    case 9:
    case 10:
      return 4;
    case 14:
      return 5;
    case 13:
      return 6;
    default:
      return 8;
  }
}

/// Gmsh's ASCII format, 2.2 or 4.1: the nodes (by tag, numbered in the order they come) and
/// the elements; other sections (physical names, entities, data) are skipped.
void readGmsh(const std::string& path, Mesh& mesh, Cells& cells) {
  Words words(path);
  std::map<std::int64_t, std::string> names;  // physical tag -> name
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>> physical;  // 4.1
  std::map<std::int64_t, std::vector<std::int64_t>> members;  // physical tag -> points
  std::unordered_map<std::int64_t, std::int64_t> index;       // node tag -> point
  const auto point = [&](std::int64_t tag) {
    const auto found = index.find(tag);
    if (found == index.end())
      throw words.error("node " + std::to_string(tag) + " is not among the mesh's $Nodes",
                        std::to_string(tag));
    return found->second;
  };
  const auto addNode = [&](std::int64_t tag) {
    if (!index.emplace(tag, static_cast<std::int64_t>(index.size())).second)
      throw words.error("node " + std::to_string(tag) + " is given twice", std::to_string(tag));
    for (int a = 0; a < 3; ++a) mesh.positions.push_back(words.real());
  };
  const auto addElement = [&](std::int64_t gmshType, const std::vector<std::int64_t>& groups) {
    const int type = vtkTypeOfGmsh(gmshType, words);
    std::vector<std::int64_t> cell(pointsOf(type));
    for (auto& p : cell) p = point(words.integer("a node tag"));
    addVtkCell(cells, type, cell, words);
    for (const auto group : groups)
      members[group].insert(members[group].end(), cell.begin(), cell.end());
  };
  std::string version;
  for (std::string section = words.next(); !section.empty(); section = words.next()) {
    if (section == "$MeshFormat") {
      version = words.next();
      if (version != "2.2" && version.rfind("4.", 0) != 0)
        throw words.error("Hooke reads Gmsh's formats 2.2 and 4.1", version);
      if (words.next() != "0")
        throw words.error(
            "Hooke reads Gmsh's ASCII files, not binary ones (gmsh -format msh41 "
            "-bin 0, or Mesh.Binary = 0)");
      words.next();  // the size of a double
    } else if (section == "$PhysicalNames") {
      for (auto n = words.integer("the number of physical names"); n > 0; --n) {
        words.integer("a dimension");
        const auto tag = words.integer("a physical tag");
        std::string name = words.next();
        // A quoted name may hold spaces.
        while (name.size() < 2 || name.back() != '"') name += " " + words.next();
        names[tag] = name.substr(1, name.size() - 2);
      }
    } else if (section == "$Entities") {
      std::int64_t counts[4];
      for (auto& count : counts) count = words.integer("the number of entities");
      for (int dimension = 0; dimension < 4; ++dimension)
        for (std::int64_t e = 0; e < counts[dimension]; ++e) {
          const auto tag = words.integer("an entity tag");
          for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) words.real();  // its box
          auto& tags = physical[{dimension, tag}];
          for (auto n = words.integer("the number of physical tags"); n > 0; --n)
            tags.push_back(std::abs(words.integer("a physical tag", true)));  // sign: orientation
          if (dimension > 0)
            for (auto n = words.integer("the number of bounding entities"); n > 0; --n)
              words.next();
        }
    } else if (section == "$Nodes" && version == "2.2") {
      auto n = words.integer("the number of nodes");
      words.plausible(n, 4, "nodes");
      for (; n > 0; --n) addNode(words.integer("a node tag"));
    } else if (section == "$Nodes") {
      const auto blocks = words.integer("the number of node blocks");
      for (int k = 0; k < 3; ++k) words.integer("the node counts");
      for (std::int64_t b = 0; b < blocks; ++b) {
        words.next();  // the entity's dimension
        words.next();  // its tag
        const bool parametric = words.integer("0 or 1 (parametric)") != 0;
        const auto n = words.integer("the number of nodes in the block");
        words.plausible(n, 4, "nodes");
        if (parametric) throw words.error("parametric nodes are not read; export without them");
        std::vector<std::int64_t> tags(static_cast<std::size_t>(n));
        for (auto& tag : tags) tag = words.integer("a node tag");
        for (const auto tag : tags) addNode(tag);
      }
    } else if (section == "$Elements" && version == "2.2") {
      auto elements = words.integer("the number of elements");
      words.plausible(elements, 4, "elements");
      for (; elements > 0; --elements) {
        words.integer("an element tag");
        const auto type = words.integer("an element type");
        // The first tag is the element's physical group (0: none).
        std::vector<std::int64_t> group;
        for (auto tags = words.integer("the number of tags"), k = tags; k > 0; --k) {
          const auto tag = words.integer("a tag");
          if (k == tags && tag > 0) group.push_back(tag);
        }
        addElement(type, group);
      }
    } else if (section == "$Elements") {
      const auto blocks = words.integer("the number of element blocks");
      for (int k = 0; k < 3; ++k) words.integer("the element counts");
      for (std::int64_t b = 0; b < blocks; ++b) {
        const auto dimension = words.integer("the entity's dimension");
        const auto entity = words.integer("the entity's tag");
        const auto type = words.integer("an element type");
        const auto found = physical.find({dimension, entity});
        const std::vector<std::int64_t> none;
        for (auto n = words.integer("the number of elements in the block"); n > 0; --n) {
          words.integer("an element tag");
          addElement(type, found == physical.end() ? none : found->second);
        }
      }
    } else if (section.size() > 1 && section[0] == '$' && section.rfind("$End", 0) != 0) {
      // A section Hooke does not read: up to its end.
      const std::string end = "$End" + section.substr(1);
      std::string word;
      do {
        word = words.next();
      } while (!word.empty() && word != end);
      continue;
    } else if (section.rfind("$End", 0) != 0) {
      throw words.error("unexpected word in a Gmsh file", section);
    }
  }
  if (version.empty()) throw InputError::at(path, 1, "not a Gmsh file: no $MeshFormat");
  for (auto& [tag, points] : members) {
    const auto name = names.find(tag);
    mesh.groups[name == names.end() ? std::to_string(tag) : name->second] = std::move(points);
  }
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
  std::vector<std::string> groups;  // the faces' and lines' groups (g), from here on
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
      for (const auto& group : groups)
        mesh.groups[group].insert(mesh.groups[group].end(), cell.begin(), cell.end());
    } else if (kind == "g") {
      groups.clear();
      for (std::string name; words >> name;) groups.push_back(name);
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
  else if (extension == ".msh")
    readGmsh(path, mesh, cells);
  else
    throw InputError::at(path, 0,
                         "a mesh file is a legacy VTK file (.vtk), a Gmsh file (.msh) or a "
                         "Wavefront OBJ file (.obj)",
                         extension);
  if (mesh.positions.empty()) throw InputError::at(path, 0, "the mesh has no points");
  for (auto& [name, points] : mesh.groups) {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
  }
  cells.uniqueEdges();
  for (const auto& [i, j] : cells.edges) {
    mesh.edges.push_back(i);
    mesh.edges.push_back(j);
    mesh.edgeLengths.push_back(distance(mesh.positions, i, j));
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
    // Each simplex's measure shared equally by its points: a polyline by its segments, a
    // polygon by its fan of triangles, a tetrahedron whole.
    double measure = 0;
    const auto lump = [&](double part, std::initializer_list<std::int64_t> points) {
      measure += part;
      for (const auto point : points) share[point] += part / static_cast<double>(points.size());
    };
    if (mesh.cellDimension == 1) {
      for (std::size_t k = 0; k + 1 < n; ++k)
        lump(distance(positions, p[begin + k], p[begin + k + 1]), {p[begin + k], p[begin + k + 1]});
    } else if (mesh.cellDimension == 2) {
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const auto t = cross(positions, p[begin], p[begin + k], p[begin + k + 1]);
        lump(0.5 * std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]),
             {p[begin], p[begin + k], p[begin + k + 1]});
      }
    } else {
      const auto t = cross(positions, p[begin], p[begin + 1], p[begin + 2]);
      double volume = 0;
      for (int a = 0; a < 3; ++a)
        volume += t[a] * (positions[3 * p[begin + 3] + a] - positions[3 * p[begin] + a]);
      lump(std::abs(volume) / 6, {p[begin], p[begin + 1], p[begin + 2], p[begin + 3]});
    }
    if (!(measure > 0))
      throw InputError::at(path, 0,
                           "cell " + std::to_string(c) + " (counting from 0) has zero " +
                               (mesh.cellDimension == 1   ? "length"
                                : mesh.cellDimension == 2 ? "area"
                                                          : "volume") +
                               ": its points' lumped masses would be wrong");
  }
  for (std::size_t i = 0; i < share.size(); ++i)
    if (share[i] == 0)
      throw InputError::at(
          path, 0,
          "point " + std::to_string(i) +
              " (counting from 0) belongs to no cell, so it has no lumped mass; give the mesh's "
              "nodes a Node Mass instead");
  return share;
}

}  // namespace hooke::io
