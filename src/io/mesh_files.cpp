#include "hooke/io/mesh_files.hpp"

#include "hooke/io/input_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace hooke::io {

namespace {

/// Where a reader of words stands: the byte after the last word it read, and the newlines
/// before it. A second reader opened there reads on from the same word, so that a section read
/// once to check it can be read again alongside another (VTK gives a cell's points and its type
/// in sections of their own).
struct Mark {
  std::streamoff offset = 0;
  std::size_t newlines = 0;
};

/// The whitespace-separated words of a text file with the line each is on: VTK's legacy format
/// lets a record run over several lines. Read a character at a time from the stream's buffer,
/// so that neither the text nor a line of it is held (a file may be one line), and a second
/// reader starts where a Mark says at no cost.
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
  /// A second reader of `path`, from where `mark` (another reader's) stood.
  Words(const std::string& path, const Mark& mark) : Words(path) {
    in_.seekg(mark.offset);
    newlines_ = mark.newlines;
    midLine_ = true;
  }
  /// The next line's text, whole (for VTK's header lines; the rest of a line whose words have
  /// been read is passed over); false at the end.
  bool nextLine(std::string& text) {
    if (midLine_) {
      std::string rest;
      if (!std::getline(in_, rest)) return false;
      ++newlines_;
    }
    midLine_ = false;
    if (!std::getline(in_, text)) return false;
    ++newlines_;
    return true;
  }
  /// The next word, or "" at the end of the file.
  std::string next() {
    auto* buffer = in_.rdbuf();
    using Traits = std::char_traits<char>;
    int c = buffer->sgetc();
    for (; c != Traits::eof() && isSpace(c); c = buffer->snextc())
      if (c == '\n') {
        ++newlines_;
        midLine_ = false;
      }
    std::string word;
    for (; c != Traits::eof() && !isSpace(c); c = buffer->snextc())
      word.push_back(Traits::to_char_type(c));
    if (word.empty()) return word;
    wordLine_ = static_cast<long>(newlines_ + 1);
    midLine_ = true;
    return word;
  }
  Mark mark() { return {in_.tellg(), newlines_}; }
  double real() {
    const std::string word = next();
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0') throw error("expected a number", word);
    if (!std::isfinite(value)) throw error("a coordinate is not finite", word);
    return value;
  }
  std::array<double, 3> point() { return {real(), real(), real()}; }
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
    return InputError::at(path_, wordLine_ ? wordLine_ : static_cast<long>(newlines_), message,
                          text);
  }

 private:
  /// The C locale's spaces, which `>>` skips.
  static bool isSpace(int c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  }

  std::string path_;
  std::ifstream in_;
  std::size_t newlines_ = 0, bytes_ = 0;
  bool midLine_ = false;  ///< a word of the current line has been read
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

/// A group's points as its cells name them, made unique whenever the list has doubled: a
/// physical volume names each point of a tetrahedral mesh about twenty times.
class GroupPoints {
 public:
  void add(const std::vector<std::int64_t>& cell) {
    points_.insert(points_.end(), cell.begin(), cell.end());
    if (points_.size() >= compactAt_) {
      unique();
      compactAt_ = std::max(compactAt_, 2 * points_.size());
    }
  }
  std::vector<std::int64_t> take() {
    unique();
    return std::move(points_);
  }

 private:
  void unique() {
    std::sort(points_.begin(), points_.end());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
  }
  std::vector<std::int64_t> points_;
  std::size_t compactAt_ = std::size_t{1} << 16;
};

/// Whether a VTK cell of `type` with `points` has edges (vertices have none), and its shape;
/// throws for a type Hooke does not read or a cell with the wrong number of points.
bool vtkShape(int type, std::size_t points, const Words& words, CellShape& shape) {
  const auto need = [&](std::size_t n, const char* name) {
    if (points != n)
      throw words.error(std::string("a ") + name + " has " + std::to_string(n) + " points, not " +
                        std::to_string(points));
  };
  switch (type) {
    case 1:  // vertex
    case 2:  // poly-vertex
      return false;
    case 3:
      need(2, "line");
      shape = CellShape::Polyline;
      return true;
    case 4:
      shape = CellShape::Polyline;
      return true;
    case 5:
      need(3, "triangle");
      shape = CellShape::Polygon;
      return true;
    case 7:
      shape = CellShape::Polygon;
      return true;
    case 9:
      need(4, "quad");
      shape = CellShape::Polygon;
      return true;
    case 10:
      need(4, "tetrahedron");
      shape = CellShape::Tetrahedron;
      return true;
    case 12:
      need(8, "hexahedron");
      shape = CellShape::Hexahedron;
      return true;
    case 13:
      need(6, "wedge");
      shape = CellShape::Wedge;
      return true;
    case 14:
      need(5, "pyramid");
      shape = CellShape::Pyramid;
      return true;
    default:
      throw words.error("VTK cell type " + std::to_string(type) +
                        " is not one Hooke reads (lines 3, 4; polygons 5, 7, 9; solids 10, 12, "
                        "13, 14)");
  }
}

/// One VTK cell of `type` with its points (VTK's numbering of the cell's points) to `sink`.
void addVtkCell(MeshSink& sink, int type, const std::vector<std::int64_t>& cell,
                const Words& words) {
  CellShape shape{};
  if (vtkShape(type, cell.size(), words, shape)) sink.cell(shape, cell);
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

/// A block of VTK cells (after "CELLS count size", or POLYGONS, LINES, VERTICES), checked as it
/// is first read, then read again a cell at a time from where it lies in the file, as often as
/// needed: its points need not be held while its types, which follow it, are read.
class VtkCellSection {
 public:
  /// Reads `words` past the block, checking every number: `count` cells, each "n i j k ..."
  /// (`size` numbers in all), or in VTK 5.1's layout (`newLayout`) `count` offsets, then `size`
  /// point indices.
  VtkCellSection(Words& words, std::int64_t count, std::int64_t size, std::int64_t numPoints,
                 bool newLayout)
      : newLayout_(newLayout), numPoints_(numPoints) {
    if (newLayout) {
      words.plausible(count + size, 1, "offsets and indices");
      if (upper(words.next()) != "OFFSETS") throw words.error("expected OFFSETS (VTK 5.1's cells)");
      words.next();  // the integer type
      offsets_ = words.mark();
      std::int64_t last = 0;
      for (std::int64_t k = 0; k < count; ++k) {
        const auto offset = words.integer("an offset");
        if ((k == 0 && offset != 0) || (k > 0 && offset < last))
          throw words.error("offsets must start at 0 and not decrease", std::to_string(offset));
        last = offset;
      }
      if (count == 0 || last != size)
        throw words.error("the last offset must be the connectivity's size, " +
                          std::to_string(size));
      if (upper(words.next()) != "CONNECTIVITY")
        throw words.error("expected CONNECTIVITY after the OFFSETS");
      words.next();  // the integer type
      points_ = words.mark();
      for (std::int64_t k = 0; k < size; ++k) cellPoint(words, numPoints);
      count_ = count - 1;
    } else {
      words.plausible(count, 2, "cells");
      points_ = words.mark();
      std::int64_t read = 0;
      for (std::int64_t c = 0; c < count; ++c) {
        const auto n = words.integer("the number of points of a cell");
        for (std::int64_t k = 0; k < n; ++k) cellPoint(words, numPoints);
        read += 1 + n;
      }
      if (read != size)
        throw words.error("the cells hold " + std::to_string(read) +
                          " numbers, the list's size says " + std::to_string(size));
      count_ = count;
    }
  }

  std::int64_t count() const { return count_; }

  /// `each(cell)` for each cell in turn, its points read again from the file at `path`.
  template <class Each>
  void forEach(const std::string& path, Each&& each) const {
    Words points(path, points_);
    std::optional<Words> offsets;
    std::int64_t offset = 0;
    if (newLayout_) {
      offsets.emplace(path, offsets_);
      offset = offsets->integer("an offset");
    }
    std::vector<std::int64_t> cell;
    for (std::int64_t c = 0; c < count_; ++c) {
      std::int64_t n = 0;
      if (newLayout_) {
        const auto next = offsets->integer("an offset");
        n = next - offset;
        offset = next;
      } else {
        n = points.integer("the number of points of a cell");
      }
      cell.resize(static_cast<std::size_t>(n));
      for (auto& p : cell) p = cellPoint(points, numPoints_);
      each(cell);
    }
  }

 private:
  bool newLayout_;
  std::int64_t numPoints_, count_ = 0;
  Mark offsets_, points_;
};

void readVtk(const std::string& path, MeshSink& sink) {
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
  std::optional<VtkCellSection> unstructured;  // CELLS, waiting for their CELL_TYPES
  long cellsLine = 0;
  for (std::string word = words.next(); !word.empty(); word = words.next()) {
    const std::string key = upper(word);
    if (key == "DATASET") {
      dataset = upper(words.next());
      if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
        throw words.error("Hooke reads VTK's UNSTRUCTURED_GRID and POLYDATA datasets", dataset);
    } else if (key == "POINTS") {
      if (numPoints >= 0) throw words.error("the file gives POINTS twice; a mesh has one set");
      numPoints = words.integer("the number of points");
      words.plausible(numPoints, 3, "points");
      words.next();  // the type: float or double, read as double either way
      sink.beginPoints(numPoints);
      for (std::int64_t p = 0; p < numPoints; ++p) sink.point(words.point());
    } else if (key == "CELLS" || key == "POLYGONS" || key == "LINES" || key == "VERTICES") {
      if (numPoints < 0) throw words.error(key + " before POINTS");
      const auto count = words.integer("the number of cells");
      const auto size = words.integer("the size of the cell list");
      VtkCellSection section(words, count, size, numPoints, newLayout);
      if (key == "CELLS") {
        unstructured.emplace(std::move(section));
        cellsLine = words.line();
      } else {
        const int type = key == "POLYGONS" ? 7 : key == "LINES" ? 4 : 2;
        section.forEach(path, [&](const auto& cell) { addVtkCell(sink, type, cell, words); });
      }
    } else if (key == "CELL_TYPES") {
      const auto count = words.integer("the number of cell types");
      const std::int64_t cells = unstructured ? unstructured->count() : 0;
      if (count != cells)
        throw words.error("CELL_TYPES lists " + std::to_string(count) + " types for " +
                          std::to_string(cells) + " CELLS");
      if (unstructured)
        unstructured->forEach(path, [&](const auto& cell) {
          addVtkCell(sink, static_cast<int>(words.integer("a cell type")), cell, words);
        });
      unstructured.reset();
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
  if (unstructured && unstructured->count() > 0)
    throw InputError::at(path, cellsLine, "CELLS without CELL_TYPES: the cells' types are missing");
}

/// Gmsh's node tags as the points they name, in the order the nodes come. Gmsh numbers a mesh's
/// nodes 1, 2, ..., N as a rule, which needs no map; a map is built the first time a tag does
/// not follow the one before.
class NodeTags {
 public:
  /// Whether `n` tags from `first` on would follow those so far.
  bool follows(std::int64_t first) const {
    // Tags are >= 0, so first - count_ cannot overflow where first_ + count_ might.
    return !mapped_ && (count_ == 0 || first - count_ == first_);
  }
  /// Tags first, ..., first + n - 1, which follow those so far.
  void addRun(std::int64_t first, std::int64_t n) {
    if (count_ == 0) first_ = first;
    count_ += n;
  }
  void add(std::int64_t tag, const Words& words) {
    if (follows(tag)) return addRun(tag, 1);
    if (!mapped_) {
      for (std::int64_t k = 0; k < count_; ++k) map_.emplace(first_ + k, k);
      mapped_ = true;
    }
    if (!map_.emplace(tag, count_).second)
      throw words.error("node " + std::to_string(tag) + " is given twice", std::to_string(tag));
    ++count_;
  }
  std::int64_t point(std::int64_t tag, const Words& words) const {
    if (!mapped_ && tag >= first_ && tag - first_ < count_) return tag - first_;
    const auto found = map_.find(tag);
    if (found == map_.end())
      throw words.error("node " + std::to_string(tag) + " is not among the mesh's $Nodes",
                        std::to_string(tag));
    return found->second;
  }
  std::int64_t count() const { return count_; }

 private:
  std::int64_t first_ = 0, count_ = 0;
  bool mapped_ = false;
  std::unordered_map<std::int64_t, std::int64_t> map_;
};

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
MeshGroups readGmsh(const std::string& path, MeshSink& sink, const GroupFilter& keep) {
  Words words(path);
  std::map<std::int64_t, std::string> names;  // physical tag -> name
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>> physical;  // 4.1
  std::map<std::int64_t, GroupPoints> members;  // physical tag -> points
  // A group's name as far as the file has said: $PhysicalNames comes before the elements.
  const auto nameOf = [&](std::int64_t tag) {
    const auto name = names.find(tag);
    return name == names.end() ? std::to_string(tag) : name->second;
  };
  NodeTags tags;
  bool nodes = false;
  const auto beginNodes = [&](std::int64_t count) {
    if (nodes) throw words.error("the file has a second $Nodes section; a mesh has one");
    nodes = true;
    words.plausible(count, 4, "nodes");
    sink.beginPoints(count);
  };
  std::vector<std::int64_t> cell;
  const auto addElement = [&](std::int64_t gmshType, const std::vector<std::int64_t>& groups) {
    const int type = vtkTypeOfGmsh(gmshType, words);
    cell.resize(pointsOf(type));
    for (auto& p : cell) p = tags.point(words.integer("a node tag"), words);
    addVtkCell(sink, type, cell, words);
    for (const auto group : groups) {
      auto& points = members[group];
      if (keep(nameOf(group))) points.add(cell);
    }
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
        if (name.empty() || name.front() != '"')
          throw words.error("a physical name is quoted (\"name\")", name);
        while (name.size() < 2 || name.back() != '"') {
          const std::string more = words.next();
          if (more.empty()) throw words.error("a physical name's closing quote is missing", name);
          name += " " + more;
        }
        names[tag] = name.substr(1, name.size() - 2);
      }
    } else if (section == "$Entities") {
      std::int64_t counts[4];
      for (auto& count : counts) count = words.integer("the number of entities");
      for (int dimension = 0; dimension < 4; ++dimension)
        for (std::int64_t e = 0; e < counts[dimension]; ++e) {
          const auto tag = words.integer("an entity tag");
          for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) words.real();  // its box
          auto& physicalTags = physical[{dimension, tag}];
          for (auto n = words.integer("the number of physical tags"); n > 0; --n)
            physicalTags.push_back(
                std::abs(words.integer("a physical tag", true)));  // sign: orientation
          if (dimension > 0)
            for (auto n = words.integer("the number of bounding entities"); n > 0; --n)
              words.next();
        }
    } else if (section == "$Nodes" && version == "2.2") {
      auto n = words.integer("the number of nodes");
      beginNodes(n);
      for (; n > 0; --n) {
        tags.add(words.integer("a node tag"), words);
        sink.point(words.point());
      }
    } else if (section == "$Nodes") {
      const auto blocks = words.integer("the number of node blocks");
      const auto count = words.integer("the node counts");
      for (int k = 0; k < 2; ++k) words.integer("the node counts");
      beginNodes(count);
      for (std::int64_t b = 0; b < blocks; ++b) {
        words.next();  // the entity's dimension
        words.next();  // its tag
        const bool parametric = words.integer("0 or 1 (parametric)") != 0;
        const auto n = words.integer("the number of nodes in the block");
        words.plausible(n, 4, "nodes");
        if (parametric) throw words.error("parametric nodes are not read; export without them");
        if (n > count - tags.count())
          throw words.error("the $Nodes section says it has " + std::to_string(count) +
                            " nodes; its blocks have more");
        // The block's tags, then their coordinates: read twice where the tags do not follow
        // each other, once to find that out, then beside the coordinates.
        const Mark mark = words.mark();
        std::int64_t first = 0;
        bool run = true;
        for (std::int64_t k = 0; k < n; ++k) {
          const auto tag = words.integer("a node tag");
          if (k == 0) first = tag;
          run = run && tag - k == first;
        }
        if (run && tags.follows(first)) {
          tags.addRun(first, n);
          for (std::int64_t k = 0; k < n; ++k) sink.point(words.point());
        } else {
          Words again(path, mark);
          for (std::int64_t k = 0; k < n; ++k) {
            tags.add(again.integer("a node tag"), again);
            sink.point(words.point());
          }
        }
      }
      if (tags.count() != count)
        throw words.error("the $Nodes section says it has " + std::to_string(count) +
                          " nodes; its blocks have " + std::to_string(tags.count()));
    } else if (section == "$Elements" && version == "2.2") {
      auto elements = words.integer("the number of elements");
      words.plausible(elements, 4, "elements");
      std::vector<std::int64_t> group;
      for (; elements > 0; --elements) {
        words.integer("an element tag");
        const auto type = words.integer("an element type");
        // The first tag is the element's physical group (0: none).
        group.clear();
        for (auto count = words.integer("the number of tags"), k = count; k > 0; --k) {
          const auto tag = words.integer("a tag");
          if (k == count && tag > 0) group.push_back(tag);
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
  if (!nodes) sink.beginPoints(0);
  MeshGroups groups;
  for (auto& [tag, points] : members) {
    auto& group = groups[nameOf(tag)] = points.take();
    if (group.empty() && keep(nameOf(tag)))
      throw InputError::at(path, 0,
                           "the group '" + nameOf(tag) +
                               "' is named in $PhysicalNames after its elements; Hooke reads a "
                               "group's name before its elements (as Gmsh writes them)");
  }
  return groups;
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

/// Each line of an OBJ file, comments cut off, to `each(line, words, kind)`.
template <class Each>
void forEachObjLine(const std::string& path, Each&& each) {
  auto in = openTextFile(path);
  std::string text;
  for (long line = 1; std::getline(in, text); ++line) {
    std::istringstream words(text.substr(0, text.find('#')));
    std::string kind;
    if (words >> kind) each(line, words, kind);
  }
}

/// OBJ gives its vertex count nowhere: a first pass counts them.
MeshGroups readObj(const std::string& path, MeshSink& sink, const GroupFilter& keep) {
  std::int64_t vertices = 0;
  forEachObjLine(
      path, [&](long, std::istringstream&, const std::string& kind) { vertices += kind == "v"; });
  sink.beginPoints(vertices);
  std::map<std::string, GroupPoints> members;
  std::vector<std::string> groups;  // the faces' and lines' groups (g), from here on
  std::int64_t numPoints = 0;       // so far
  std::vector<std::int64_t> cell;
  forEachObjLine(path, [&](long line, std::istringstream& words, const std::string& kind) {
    if (kind == "v") {
      std::array<double, 3> x{};
      for (double& value : x) {
        std::string word;
        words >> word;
        char* end = nullptr;
        value = std::strtod(word.c_str(), &end);
        if (word.empty() || *end != '\0')
          throw InputError::at(path, line, "a vertex needs three numbers", word);
        if (!std::isfinite(value)) throw InputError::at(path, line, "not finite", word);
      }
      sink.point(x);
      ++numPoints;
    } else if (kind == "f" || kind == "l") {
      cell.clear();
      for (std::string word; words >> word;) cell.push_back(objIndex(word, numPoints, path, line));
      const bool face = kind == "f";
      if (cell.size() < (face ? 3u : 2u))
        throw InputError::at(
            path, line,
            face ? "a face needs 3 vertices or more" : "a line needs 2 vertices or more");
      sink.cell(face ? CellShape::Polygon : CellShape::Polyline, cell);
      for (const auto& group : groups) {
        auto& points = members[group];
        if (keep(group)) points.add(cell);
      }
    } else if (kind == "g") {
      groups.clear();
      for (std::string name; words >> name;) groups.push_back(name);
    }
    // Texture coordinates, normals, materials and smoothing carry no mechanics.
  });
  MeshGroups taken;
  for (auto& [name, points] : members) taken[name] = points.take();
  return taken;
}

/// The edges of each shape but polylines and polygons, as pairs of the cell's points.
constexpr std::pair<int, int> kTetrahedron[] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
constexpr std::pair<int, int> kHexahedron[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                               {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr std::pair<int, int> kWedge[] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                          {5, 3}, {0, 3}, {1, 4}, {2, 5}};
constexpr std::pair<int, int> kPyramid[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                            {0, 4}, {1, 4}, {2, 4}, {3, 4}};

/// The mesh whole, as the parser finds it.
class WholeMesh final : public MeshSink {
 public:
  explicit WholeMesh(Mesh& mesh) : mesh_(mesh) {}
  void beginPoints(std::int64_t count) override {
    mesh_.positions.reserve(3 * static_cast<std::size_t>(count));
  }
  void point(const std::array<double, 3>& x) override {
    mesh_.positions.insert(mesh_.positions.end(), x.begin(), x.end());
  }
  void cell(CellShape shape, const std::vector<std::int64_t>& points) override {
    cells.add(shape, points.data(), points.size(), counts_[dimensionOf(shape)]++);
  }
  MeshCells cells;

 private:
  Mesh& mesh_;
  std::array<std::int64_t, 4> counts_{};
};

}  // namespace

int dimensionOf(CellShape shape) {
  switch (shape) {
    case CellShape::Polyline:
      return 1;
    case CellShape::Polygon:
      return 2;
    default:
      return 3;
  }
}

void MeshCells::add(CellShape shape, const std::int64_t* points, std::size_t count,
                    std::int64_t index) {
  const auto edge = [&](std::size_t a, std::size_t b) {
    if (points[a] != points[b])
      edges_.emplace_back(std::min(points[a], points[b]), std::max(points[a], points[b]));
  };
  const auto table = [&](const auto& pairs) {
    for (const auto& [a, b] : pairs) edge(a, b);
  };
  switch (shape) {
    case CellShape::Polyline:
      for (std::size_t k = 0; k + 1 < count; ++k) edge(k, k + 1);
      break;
    case CellShape::Polygon:
      for (std::size_t k = 0; k < count; ++k) edge(k, (k + 1) % count);
      break;
    case CellShape::Tetrahedron:
      table(kTetrahedron);
      break;
    case CellShape::Hexahedron:
      table(kHexahedron);
      break;
    case CellShape::Wedge:
      table(kWedge);
      break;
    case CellShape::Pyramid:
      table(kPyramid);
      break;
  }
  // Neighbouring cells share edges (a tetrahedral mesh's about five times each).
  if (edges_.size() >= compactAt_) {
    uniqueEdges();
    compactAt_ = std::max(compactAt_, 2 * edges_.size());
  }
  const int dimension = dimensionOf(shape);
  auto& p = points_[dimension];
  p.insert(p.end(), points, points + count);
  offsets_[dimension].push_back(static_cast<std::int64_t>(p.size()));
  indices_[dimension].push_back(index);
  if (dimension == 3 && shape != CellShape::Tetrahedron) tetrahedraOnly_ = false;
}

std::vector<std::pair<std::int64_t, std::int64_t>>& MeshCells::uniqueEdges() {
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  return edges_;
}

void MeshCells::take(int dimension, std::vector<std::int64_t>& points,
                     std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& indices) {
  points = std::move(points_[dimension]);
  offsets = std::move(offsets_[dimension]);
  indices = std::move(indices_[dimension]);
}

MeshGroups parseMeshFile(const std::string& path, MeshSink& sink, const GroupFilter& keep) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // The points a sink is told of, to refuse a mesh without any.
  class Counting final : public MeshSink {
   public:
    explicit Counting(MeshSink& sink) : sink_(sink) {}
    void beginPoints(std::int64_t count) override {
      count_ = count;
      sink_.beginPoints(count);
    }
    void point(const std::array<double, 3>& x) override { sink_.point(x); }
    void cell(CellShape shape, const std::vector<std::int64_t>& points) override {
      sink_.cell(shape, points);
    }
    std::int64_t count_ = 0;

   private:
    MeshSink& sink_;
  } counting(sink);
  MeshGroups groups;
  if (extension == ".vtk")
    readVtk(path, counting);
  else if (extension == ".obj")
    groups = readObj(path, counting, keep);
  else if (extension == ".msh")
    groups = readGmsh(path, counting, keep);
  else
    throw InputError::at(path, 0,
                         "a mesh file is a legacy VTK file (.vtk), a Gmsh file (.msh) or a "
                         "Wavefront OBJ file (.obj)",
                         extension);
  if (counting.count_ == 0) throw InputError::at(path, 0, "the mesh has no points");
  return groups;
}

Mesh readMeshFile(const std::string& path, const GroupFilter& keep) {
  Mesh mesh;
  WholeMesh whole(mesh);
  mesh.groups = parseMeshFile(path, whole, keep);
  for (const auto& [i, j] : whole.cells.uniqueEdges()) {
    mesh.edges.push_back(i);
    mesh.edges.push_back(j);
    mesh.edgeLengths.push_back(distance(&mesh.positions[3 * i], &mesh.positions[3 * j]));
  }
  for (int d = 3; d >= 1; --d)
    if (whole.cells.has(d)) {
      std::vector<std::int64_t> indices;
      whole.cells.take(d, mesh.cellPoints, mesh.cellOffsets, indices);
      mesh.cellDimension = d == 3 && !whole.cells.tetrahedraOnly() ? -3 : d;
      break;
    }
  return mesh;
}

void checkLumpable(int cellDimension, const std::string& path) {
  if (cellDimension == -3)
    throw InputError::at(path, 0,
                         "lumped masses of solid cells other than tetrahedra are not computed; "
                         "give the mesh's nodes a Node Mass or a Mass File instead");
  if (cellDimension == 0)
    throw InputError::at(path, 0, "the mesh has no cells to lump masses from");
}

InputError zeroMeasure(const std::string& path, std::int64_t cell, int dimension) {
  return InputError::at(path, 0,
                        "cell " + std::to_string(cell) + " (counting from 0) has zero " +
                            (dimension == 1   ? "length"
                             : dimension == 2 ? "area"
                                              : "volume") +
                            ": its points' lumped masses would be wrong");
}

InputError inNoCell(const std::string& path, std::int64_t point) {
  return InputError::at(
      path, 0,
      "point " + std::to_string(point) +
          " (counting from 0) belongs to no cell, so it has no lumped mass; give the mesh's "
          "nodes a Node Mass instead");
}

std::vector<double> lumpedMeasure(const Mesh& mesh, const std::vector<double>& positions,
                                  const std::string& path) {
  checkLumpable(mesh.cellDimension, path);
  std::vector<double> share(positions.size() / 3, 0.0);
  const auto x = [&](std::int64_t i) { return &positions[3 * i]; };
  for (std::size_t c = 0; c + 1 < mesh.cellOffsets.size(); ++c) {
    const auto begin = static_cast<std::size_t>(mesh.cellOffsets[c]);
    const auto n = static_cast<std::size_t>(mesh.cellOffsets[c + 1]) - begin;
    const double measure = lumpCell(mesh.cellDimension, mesh.cellPoints.data() + begin, n, x,
                                    [&](double part, const std::int64_t* points, int count) {
                                      for (int k = 0; k < count; ++k)
                                        share[points[k]] += part / static_cast<double>(count);
                                    });
    if (!(measure > 0)) throw zeroMeasure(path, static_cast<std::int64_t>(c), mesh.cellDimension);
  }
  for (std::size_t i = 0; i < share.size(); ++i)
    if (share[i] == 0) throw inNoCell(path, static_cast<std::int64_t>(i));
  return share;
}

}  // namespace hooke::io
