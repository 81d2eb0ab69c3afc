#pragma once
// ParaView output: one VTK XML UnstructuredGrid (.vtu) per frame, in which every link is a line
// cell, and a .pvd collection that lists the frames with their simulated times.
//
// Arrays are inline base64 of raw little-endian values ("binary" format): full double precision
// in less than half the size of 17-digit ASCII, and no appended-data offsets to compute. They are
// encoded straight from the caller's vectors, so a frame is never copied.

#include <cstdint>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace hooke::output {

/// A named per-node or per-link array: `components` values per entry, entry-major.
struct VtkField {
  std::string name;
  int components;
  const std::vector<double>* values;
};

/// Views of one frame's data; nothing is owned, the vectors must outlive writeVtu.
struct VtkFrame {
  /// x y z of node k at 3k, 3k+1, 3k+2.
  const std::vector<double>* positions;
  /// Link l joins nodes links[2l] and links[2l+1] (0-based).
  const std::vector<std::int64_t>* links;
  std::vector<VtkField> pointData;
  std::vector<VtkField> cellData;
  /// The simulated time, written as the field data TimeValue (ParaView shows it for a .vtu
  /// opened alone); NaN: none.
  double time = std::numeric_limits<double>::quiet_NaN();
};

class Base64Writer;

/// One .vtu frame written array by array, each array's values given in as many pieces as the
/// caller likes, in the order the file keeps: the node fields, the link fields, the points, the
/// links. writeVtu writes a frame held whole through it; RunOutput a frame gathered to rank 0 a
/// chunk at a time (core/root_stream.hpp).
class VtuWriter {
 public:
  /// Writes the header and opens the piece of `points` nodes and `cells` links; `time` as in
  /// VtkFrame.
  VtuWriter(std::ostream& out, std::uint64_t points, std::uint64_t cells, double time);
  ~VtuWriter();
  VtuWriter(const VtuWriter&) = delete;
  VtuWriter& operator=(const VtuWriter&) = delete;

  /// A Float64 field of `components` values a node (point data) or a link (cell data); every
  /// node field comes before the first link field.
  void beginNodeField(const std::string& name, int components);
  void beginLinkField(const std::string& name, int components);
  /// x y z of every node, after the fields.
  void beginPoints();
  /// The two nodes of every link, after the points: put(const std::int64_t*, ...).
  void beginLinks();
  /// The next values of the array begun last.
  void put(const double* values, std::size_t count);
  /// The next link ends; throws std::invalid_argument for a node that does not exist.
  void put(const std::int64_t* nodes, std::size_t count);
  /// Closes the array begun last; throws std::logic_error unless it got all its values.
  void endArray();
  /// Closes the file (the links' offsets and types are written here); after beginLinks.
  void finish();

 private:
  enum class Section { kNone, kPointData, kCellData, kPoints, kCells, kDone };
  void enter(Section section);
  void beginArray(const std::string& attributes, std::uint64_t values, int bytesPerValue);

  std::ostream& out_;
  std::uint64_t points_, cells_;
  Section section_ = Section::kNone;
  std::unique_ptr<Base64Writer> encoder_;  ///< of the open array; null between arrays
  std::uint64_t expected_ = 0, given_ = 0;
};

/// Writes `frame` to `path` atomically. Throws std::invalid_argument, leaving no file, if an
/// array is missing or has the wrong size or a link refers to a node that does not exist;
/// throws runtime_error if the file cannot be written.
void writeVtu(const std::string& path, const VtkFrame& frame);

/// The .pvd collection of a run's frames. ParaView opens it as one time series and picks up
/// frames added while it is open, which is why the whole file is rewritten atomically each time.
class PvdSeries {
 public:
  explicit PvdSeries(std::string pvdPath);

  /// `vtuFileName` is relative to the folder of the .pvd. Throws std::invalid_argument if `time`
  /// is not finite.
  void add(double time, const std::string& vtuFileName);

  /// Writes every frame added so far, in the order added.
  void write() const;

  /// Takes over the frames of the .pvd already on disk (if any) that are earlier than `time`
  /// and still exist: a restarted run continues the series its first part wrote.
  void resume(double time);

 private:
  std::string pvdPath_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace hooke::output
