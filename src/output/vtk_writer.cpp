#include "hooke/output/vtk_writer.hpp"

#include "hooke/output/atomic_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <regex>
#include <stdexcept>

namespace hooke::output {

namespace {

static_assert(std::numeric_limits<double>::is_iec559 && sizeof(double) == 8,
              "VTK's Float64 is an IEEE-754 double");

// VTK line cell.
constexpr std::uint64_t kVtkLine = 3;

}  // namespace

// Encodes a stream of bytes in chunks of whole 3-byte groups, so padding can only come at the
// end and memory stays constant however large the array.
class Base64Writer {
 public:
  explicit Base64Writer(std::ostream& out) : out_(out) {}
  Base64Writer(const Base64Writer&) = delete;
  Base64Writer& operator=(const Base64Writer&) = delete;

  // Emitting the bytes by shifts writes little-endian whatever the host's byte order.
  void putLittleEndian(std::uint64_t bits, int bytes) {
    for (int b = 0; b < bytes; ++b) {
      raw_[size_++] = static_cast<unsigned char>(bits >> (8 * b));
      if (size_ == raw_.size()) {
        encode();
      }
    }
  }

  void finish() { encode(); }

 private:
  void encode();

  std::ostream& out_;
  std::array<unsigned char, 3 * 4096> raw_{};
  std::size_t size_ = 0;
  std::array<char, 4 * 4096> text_{};
};

void Base64Writer::encode() {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t n = 0;
  std::size_t i = 0;
  for (; i + 3 <= size_; i += 3) {
    const std::uint32_t group =
        std::uint32_t{raw_[i]} << 16 | std::uint32_t{raw_[i + 1]} << 8 | std::uint32_t{raw_[i + 2]};
    text_[n++] = kAlphabet[group >> 18];
    text_[n++] = kAlphabet[group >> 12 & 63];
    text_[n++] = kAlphabet[group >> 6 & 63];
    text_[n++] = kAlphabet[group & 63];
  }
  if (i < size_) {
    const bool twoLeft = i + 1 < size_;
    const std::uint32_t group =
        std::uint32_t{raw_[i]} << 16 | (twoLeft ? std::uint32_t{raw_[i + 1]} << 8 : 0);
    text_[n++] = kAlphabet[group >> 18];
    text_[n++] = kAlphabet[group >> 12 & 63];
    text_[n++] = twoLeft ? kAlphabet[group >> 6 & 63] : '=';
    text_[n++] = '=';
  }
  out_.write(text_.data(), static_cast<std::streamsize>(n));
  size_ = 0;
}

namespace {

std::uint64_t bitsOf(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// 17 significant digits read back as the same double, so ParaView's times are the simulation's.
std::string formatDouble(double v) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  return std::string(buffer, result.ptr);
}

std::string xmlEscaped(const std::string& s) {
  std::string escaped;
  escaped.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

// One inline binary DataArray: the UInt64 byte count, then `count` values of `bytesPerValue`
// bytes given by `valueBits(i)`, all in one base64 stream, which is how VTK reads it back.
template <class ValueBits>
void writeDataArray(std::ostream& out, const std::string& attributes, std::uint64_t count,
                    int bytesPerValue, ValueBits valueBits) {
  out << "        <DataArray " << attributes << " format=\"binary\">\n          ";
  Base64Writer encoder(out);
  encoder.putLittleEndian(count * static_cast<std::uint64_t>(bytesPerValue), 8);
  for (std::uint64_t i = 0; i < count; ++i) {
    encoder.putLittleEndian(valueBits(i), bytesPerValue);
  }
  encoder.finish();
  out << "\n        </DataArray>\n";
}

void checkFields(const std::vector<VtkField>& fields, std::size_t count, const char* kind) {
  for (const VtkField& field : fields) {
    const std::string name = std::string("writeVtu: ") + kind + " field '" + field.name + "'";
    if (field.values == nullptr) {
      throw std::invalid_argument(name + " has no values");
    }
    if (field.components < 1) {
      throw std::invalid_argument(name + " has " + std::to_string(field.components) +
                                  " components");
    }
    const std::size_t expected = count * static_cast<std::size_t>(field.components);
    if (field.values->size() != expected) {
      throw std::invalid_argument(name + " has " + std::to_string(field.values->size()) +
                                  " values, expected " + std::to_string(expected) + " (" +
                                  std::to_string(field.components) + " per " + kind + ")");
    }
  }
}

void checkFrame(const VtkFrame& frame) {
  if (frame.positions == nullptr || frame.links == nullptr) {
    throw std::invalid_argument("writeVtu: the frame has no positions or no links");
  }
  if (frame.positions->size() % 3 != 0) {
    throw std::invalid_argument("writeVtu: " + std::to_string(frame.positions->size()) +
                                " position values are not x y z triples");
  }
  if (frame.links->size() % 2 != 0) {
    throw std::invalid_argument("writeVtu: " + std::to_string(frame.links->size()) +
                                " link node indices are not pairs");
  }
  checkFields(frame.pointData, frame.positions->size() / 3, "node");
  checkFields(frame.cellData, frame.links->size() / 2, "link");
}

}  // namespace

VtuWriter::VtuWriter(std::ostream& out, std::uint64_t points, std::uint64_t cells, double time)
    : out_(out), points_(points), cells_(cells) {
  out_ << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n"
          "  <UnstructuredGrid>\n";
  if (std::isfinite(time))
    out_ << "    <FieldData>\n"
            "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
            "format=\"ascii\">"
         << formatDouble(time)
         << "</DataArray>\n"
            "    </FieldData>\n";
  out_ << "    <Piece NumberOfPoints=\"" << points_ << "\" NumberOfCells=\"" << cells_ << "\">\n";
}

VtuWriter::~VtuWriter() = default;

void VtuWriter::enter(Section section) {
  static const char* const kNames[] = {"", "PointData", "CellData", "Points", "Cells"};
  if (encoder_ || section < section_)
    throw std::logic_error("VtuWriter: an array out of the file's order");
  if (section == section_) return;
  if (section_ != Section::kNone) out_ << "      </" << kNames[static_cast<int>(section_)] << ">\n";
  // The sections before the one entered are written empty, as VTK's own writer does.
  for (int s = static_cast<int>(section_) + 1; s < static_cast<int>(section); ++s)
    if (s <= static_cast<int>(Section::kCellData))
      out_ << "      <" << kNames[s] << ">\n      </" << kNames[s] << ">\n";
  section_ = section;
  if (section_ != Section::kDone) out_ << "      <" << kNames[static_cast<int>(section_)] << ">\n";
}

void VtuWriter::beginArray(const std::string& attributes, std::uint64_t values, int bytesPerValue) {
  out_ << "        <DataArray " << attributes << " format=\"binary\">\n          ";
  encoder_ = std::make_unique<Base64Writer>(out_);
  encoder_->putLittleEndian(values * static_cast<std::uint64_t>(bytesPerValue), 8);
  expected_ = values;
  given_ = 0;
}

void VtuWriter::beginNodeField(const std::string& name, int components) {
  enter(Section::kPointData);
  beginArray("type=\"Float64\" Name=\"" + xmlEscaped(name) + "\" NumberOfComponents=\"" +
                 std::to_string(components) + "\"",
             points_ * static_cast<std::uint64_t>(components), 8);
}

void VtuWriter::beginLinkField(const std::string& name, int components) {
  enter(Section::kCellData);
  beginArray("type=\"Float64\" Name=\"" + xmlEscaped(name) + "\" NumberOfComponents=\"" +
                 std::to_string(components) + "\"",
             cells_ * static_cast<std::uint64_t>(components), 8);
}

void VtuWriter::beginPoints() {
  enter(Section::kPoints);
  beginArray("type=\"Float64\" NumberOfComponents=\"3\"", 3 * points_, 8);
}

void VtuWriter::beginLinks() {
  enter(Section::kCells);
  beginArray("type=\"Int64\" Name=\"connectivity\"", 2 * cells_, 8);
}

void VtuWriter::put(const double* values, std::size_t count) {
  if (!encoder_ || section_ == Section::kCells || given_ + count > expected_)
    throw std::logic_error("VtuWriter: values beyond the array's size");
  for (std::size_t i = 0; i < count; ++i) encoder_->putLittleEndian(bitsOf(values[i]), 8);
  given_ += count;
}

void VtuWriter::put(const std::int64_t* nodes, std::size_t count) {
  if (!encoder_ || section_ != Section::kCells || given_ + count > expected_)
    throw std::logic_error("VtuWriter: link ends beyond the links' count");
  for (std::size_t i = 0; i < count; ++i) {
    // An out-of-range index would make ParaView read past its point array.
    if (nodes[i] < 0 || static_cast<std::uint64_t>(nodes[i]) >= points_)
      throw std::invalid_argument("writeVtu: link " + std::to_string((given_ + i) / 2) +
                                  " refers to node " + std::to_string(nodes[i]) +
                                  " of a frame with " + std::to_string(points_) + " nodes");
    encoder_->putLittleEndian(static_cast<std::uint64_t>(nodes[i]), 8);
  }
  given_ += count;
}

void VtuWriter::endArray() {
  if (!encoder_ || given_ != expected_)
    throw std::logic_error("VtuWriter: an array closed with " + std::to_string(given_) + " of " +
                           std::to_string(expected_) + " values");
  encoder_->finish();
  encoder_.reset();
  out_ << "\n        </DataArray>\n";
}

void VtuWriter::finish() {
  if (section_ != Section::kCells || encoder_)
    throw std::logic_error("VtuWriter: finished before its links");
  // Offsets and types are implied by every cell being a two-node line, so they are generated
  // on the fly rather than stored.
  writeDataArray(out_, "type=\"Int64\" Name=\"offsets\"", cells_, 8,
                 [](std::uint64_t i) { return 2 * (i + 1); });
  writeDataArray(out_, "type=\"UInt8\" Name=\"types\"", cells_, 1,
                 [](std::uint64_t) { return kVtkLine; });
  enter(Section::kDone);
  out_ << "    </Piece>\n"
          "  </UnstructuredGrid>\n"
          "</VTKFile>\n";
}

void writeVtu(const std::string& path, const VtkFrame& frame) {
  checkFrame(frame);
  const std::vector<double>& positions = *frame.positions;
  const std::vector<std::int64_t>& links = *frame.links;
  writeFileAtomically(path, [&](std::ostream& out) {
    VtuWriter vtu(out, positions.size() / 3, links.size() / 2, frame.time);
    for (const VtkField& field : frame.pointData) {
      vtu.beginNodeField(field.name, field.components);
      vtu.put(field.values->data(), field.values->size());
      vtu.endArray();
    }
    for (const VtkField& field : frame.cellData) {
      vtu.beginLinkField(field.name, field.components);
      vtu.put(field.values->data(), field.values->size());
      vtu.endArray();
    }
    vtu.beginPoints();
    vtu.put(positions.data(), positions.size());
    vtu.endArray();
    vtu.beginLinks();
    vtu.put(links.data(), links.size());
    vtu.endArray();
    vtu.finish();
  });
}

PvdSeries::PvdSeries(std::string pvdPath) : pvdPath_(std::move(pvdPath)) {}

void PvdSeries::add(double time, const std::string& vtuFileName) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument("PvdSeries: time " + formatDouble(time) + " of '" + vtuFileName +
                                "' is not finite");
  }
  frames_.emplace_back(time, vtuFileName);
}

namespace {

std::string xmlUnescaped(std::string s) {
  for (const auto& [entity, c] :
       {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
    for (std::size_t at = 0; (at = s.find(entity, at)) != std::string::npos; ++at)
      s.replace(at, std::strlen(entity), c);
  return s;
}

}  // namespace

void PvdSeries::resume(double time) {
  std::ifstream in(pvdPath_);
  static const std::regex dataSet(R"re(<DataSet timestep="([^"]*)"[^>]*file="([^"]*)")re");
  const auto folder = std::filesystem::path(pvdPath_).parent_path();
  frames_.clear();
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, dataSet)) continue;
    char* end = nullptr;
    const double t = std::strtod(m[1].str().c_str(), &end);
    const std::string file = xmlUnescaped(m[2].str());
    if (std::isfinite(t) && t < time && std::filesystem::exists(folder / file))
      frames_.emplace_back(t, file);
  }
}

void PvdSeries::write() const {
  writeFileAtomically(pvdPath_, [this](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (const auto& [time, file] : frames_) {
      out << "    <DataSet timestep=\"" << formatDouble(time) << "\" group=\"\" part=\"0\" file=\""
          << xmlEscaped(file) << "\"/>\n";
    }
    out << "  </Collection>\n"
           "</VTKFile>\n";
  });
}

}  // namespace hooke::output
