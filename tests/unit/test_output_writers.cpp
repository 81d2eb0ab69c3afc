// The output layer: JSON text, atomic file replacement and the ParaView files, whose base64
// arrays are decoded here independently of the writer's encoder.

#include "hooke/output/atomic_file.hpp"
#include "hooke/output/json_writer.hpp"
#include "hooke/output/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hooke::output;

namespace {

// A fresh folder per test, so that "no temporary files remain" can be checked by listing it.
class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("hooke_output_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writePlainFile(const std::string& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

std::string json(const std::function<void(JsonWriter&)>& build) {
  std::ostringstream out;
  JsonWriter writer(out);
  build(writer);
  return out.str();
}

// ---------------------------------------------------------------------------------------------
// JsonWriter

TEST(JsonWriter, NestedStructureIsPrettyPrintedWithCompactScalarArrays) {
  const std::string text = json([](JsonWriter& w) {
    w.beginObject()
        .field("name", "run")
        .field("steps", 3)
        .field("converged", true)
        .array("times", std::vector<double>{0.0, 0.5, 1.0})
        .key("nodes")
        .beginArray()
        .beginObject()
        .field("id", std::size_t{0})
        .array("x", std::vector<double>{1.5, -2.0})
        .endObject()
        .beginObject()
        .endObject()
        .endArray()
        .key("empty")
        .beginArray()
        .endArray()
        .key("nothing")
        .null()
        .field("links", std::int64_t{7})
        .field("big", 9007199254740993LL)
        .array("labels", std::vector<std::string>{"a", "b"})
        .endObject();
  });
  EXPECT_EQ(text,
            "{\n"
            "  \"name\": \"run\",\n"
            "  \"steps\": 3,\n"
            "  \"converged\": true,\n"
            "  \"times\": [0, 0.5, 1],\n"
            "  \"nodes\": [\n"
            "    {\n"
            "      \"id\": 0,\n"
            "      \"x\": [1.5, -2]\n"
            "    },\n"
            "    {}\n"
            "  ],\n"
            "  \"empty\": [],\n"
            "  \"nothing\": null,\n"
            "  \"links\": 7,\n"
            "  \"big\": 9007199254740993,\n"
            "  \"labels\": [\"a\", \"b\"]\n"
            "}\n");
}

TEST(JsonWriter, DoublesReadBackExactly) {
  const std::vector<double> values = {0.1, 1.0 / 3.0, -1e300, 5e-324, 123456789.125};
  const std::string text = json([&](JsonWriter& w) {
    w.beginArray();
    for (const double v : values) {
      w.value(v);
    }
    w.endArray();
  });
  EXPECT_EQ(text.substr(0, 21), "[0.10000000000000001,");
  std::istringstream in(text.substr(1));
  for (const double v : values) {
    std::string token;
    in >> token;
    EXPECT_EQ(std::strtod(token.c_str(), nullptr), v) << token;
  }
}

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(json([](JsonWriter& w) { w.value(std::string("a\"b\\c\n\t\x01\x1f/\xc3\xa9")); }),
            "\"a\\\"b\\\\c\\u000a\\u0009\\u0001\\u001f/\xc3\xa9\"\n");
  EXPECT_EQ(json([](JsonWriter& w) { w.beginObject().field("k\"\n", 1).endObject(); }),
            "{\n  \"k\\\"\\u000a\": 1\n}\n");
  EXPECT_EQ(json([](JsonWriter& w) { w.value(std::string("nul\0byte", 8)); }),
            "\"nul\\u0000byte\"\n");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(json([&](JsonWriter& w) {
              w.beginObject()
                  .array("v", std::vector<double>{std::nan(""), inf, -inf, 2.0})
                  .field("x", -inf)
                  .endObject();
            }),
            "{\n  \"v\": [null, null, null, 2],\n  \"x\": null\n}\n");
}

TEST(JsonWriter, MisuseThrowsWithoutWriting) {
  const auto expectMisuse = [](const std::function<void(JsonWriter&)>& prefix,
                               const std::function<void(JsonWriter&)>& misuse) {
    std::ostringstream out;
    JsonWriter writer(out);
    prefix(writer);
    const std::string before = out.str();
    EXPECT_THROW(misuse(writer), std::logic_error);
    EXPECT_EQ(out.str(), before);
  };
  const auto none = [](JsonWriter&) {};
  const auto inObject = [](JsonWriter& w) { w.beginObject(); };
  const auto inArray = [](JsonWriter& w) { w.beginArray(); };
  const auto afterKey = [](JsonWriter& w) { w.beginObject().key("a"); };

  expectMisuse(inObject, [](JsonWriter& w) { w.value(1); });
  expectMisuse(inObject, [](JsonWriter& w) { w.beginArray(); });
  expectMisuse(inObject, [](JsonWriter& w) { w.null(); });
  expectMisuse(inObject, [](JsonWriter& w) { w.endArray(); });
  expectMisuse(afterKey, [](JsonWriter& w) { w.key("b"); });
  expectMisuse(afterKey, [](JsonWriter& w) { w.endObject(); });
  expectMisuse(inArray, [](JsonWriter& w) { w.key("a"); });
  expectMisuse(inArray, [](JsonWriter& w) { w.endObject(); });
  expectMisuse(none, [](JsonWriter& w) { w.key("a"); });
  expectMisuse(none, [](JsonWriter& w) { w.endObject(); });
  expectMisuse(none, [](JsonWriter& w) { w.endArray(); });
  expectMisuse([](JsonWriter& w) { w.beginObject().endObject(); },
               [](JsonWriter& w) { w.value(1); });
  expectMisuse(inArray, [](JsonWriter& w) { w.value(static_cast<const char*>(nullptr)); });
}

// ---------------------------------------------------------------------------------------------
// writeFileAtomically and ensureDirectory

TEST_F(OutputTest, AtomicWriteLeavesOnlyTheFinalFile) {
  writeFileAtomically(path("out.txt"), [](std::ostream& out) { out << "hello\n" << 42; });
  EXPECT_EQ(readFile(path("out.txt")), "hello\n42");
  EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});

  writeFileAtomically(path("out.txt"), [](std::ostream& out) { out << "replaced"; });
  EXPECT_EQ(readFile(path("out.txt")), "replaced");
  EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});
}

TEST_F(OutputTest, ThrowingWriterLeavesNoTargetAndNoTemporary) {
  const auto throwing = [](std::ostream& out) {
    out << std::string(100000, 'x');
    throw std::domain_error("writer failed");
  };
  EXPECT_THROW(writeFileAtomically(path("new.txt"), throwing), std::domain_error);
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputTest, ThrowingWriterLeavesExistingTargetUnchanged) {
  writePlainFile(path("old.txt"), "previous content");
  EXPECT_THROW(writeFileAtomically(path("old.txt"),
                                   [](std::ostream& out) {
                                     out << "partial";
                                     throw std::domain_error("writer failed");
                                   }),
               std::domain_error);
  EXPECT_EQ(readFile(path("old.txt")), "previous content");
  EXPECT_EQ(listing(), std::vector<std::string>{"old.txt"});
}

TEST_F(OutputTest, FailedStreamThrowsRuntimeErrorNamingThePath) {
  writePlainFile(path("old.txt"), "previous content");
  try {
    writeFileAtomically(path("old.txt"), [](std::ostream& out) { out.setstate(std::ios::badbit); });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path("old.txt")), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(path("old.txt")), "previous content");
  EXPECT_EQ(listing(), std::vector<std::string>{"old.txt"});
}

TEST_F(OutputTest, MissingFolderThrowsWithPathAndReason) {
  const std::string target = path("missing/out.txt");
  try {
    writeFileAtomically(target, [](std::ostream& out) { out << "x"; });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(target), std::string::npos) << message;
    EXPECT_NE(message.find(std::strerror(ENOENT)), std::string::npos) << message;
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputTest, EnsureDirectoryCreatesNestedFoldersAndLeavesNoProbe) {
  const std::string nested = path("a/b/c");
  ensureDirectory(nested);
  EXPECT_TRUE(fs::is_directory(nested));
  ensureDirectory(nested);
  EXPECT_TRUE(fs::is_empty(nested));
}

TEST_F(OutputTest, EnsureDirectoryUnderARegularFileThrowsNamingThePath) {
  // Root ignores permission bits, but nobody can create a folder inside a regular file.
  writePlainFile(path("file"), "not a folder");
  for (const std::string& bad : {path("file/sub"), path("file")}) {
    try {
      ensureDirectory(bad);
      ADD_FAILURE() << "no exception for " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// VTK

std::vector<unsigned char> decodeBase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  std::uint32_t bits = 0;
  int count = 0;
  std::size_t padding = 0;
  for (const char c : text) {
    if (c == '=') {
      ++padding;
      continue;
    }
    const std::size_t index = alphabet.find(c);
    if (index == std::string::npos || padding > 0) {
      ADD_FAILURE() << "unexpected base64 character '" << c << "'";
      return {};
    }
    bits = bits << 6 | static_cast<std::uint32_t>(index);
    count += 6;
    if (count >= 8) {
      count -= 8;
      bytes.push_back(static_cast<unsigned char>(bits >> count));
    }
  }
  EXPECT_EQ(text.size() % 4, 0u);
  EXPECT_LE(padding, 2u);
  return bytes;
}

std::uint64_t littleEndian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int b = bytes - 1; b >= 0; --b) {
    v = v << 8 | p[b];
  }
  return v;
}

struct DataArray {
  std::string tag;      // "<DataArray ...>"
  std::string payload;  // the bytes after the UInt64 header
};

// The DataArrays in file order; checks each header's byte count against its payload.
std::vector<DataArray> dataArrays(const std::string& xml) {
  std::vector<DataArray> arrays;
  std::size_t pos = 0;
  while ((pos = xml.find("<DataArray", pos)) != std::string::npos) {
    const std::size_t tagEnd = xml.find('>', pos) + 1;
    const std::size_t close = xml.find("</DataArray>", tagEnd);
    std::string text = xml.substr(tagEnd, close - tagEnd);
    text.erase(0, text.find_first_not_of(" \n"));
    text.erase(text.find_last_not_of(" \n") + 1);
    const std::vector<unsigned char> bytes = decodeBase64(text);
    EXPECT_GE(bytes.size(), 8u);
    EXPECT_EQ(littleEndian(bytes.data(), 8), bytes.size() - 8);
    arrays.push_back({xml.substr(pos, tagEnd - pos), std::string(bytes.begin() + 8, bytes.end())});
    pos = close;
  }
  return arrays;
}

std::vector<double> asFloat64(const std::string& payload) {
  std::vector<double> values(payload.size() / 8);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint64_t bits =
        littleEndian(reinterpret_cast<const unsigned char*>(payload.data()) + 8 * i, 8);
    std::memcpy(&values[i], &bits, 8);
  }
  return values;
}

std::vector<std::int64_t> asInt64(const std::string& payload) {
  std::vector<std::int64_t> values(payload.size() / 8);
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<std::int64_t>(
        littleEndian(reinterpret_cast<const unsigned char*>(payload.data()) + 8 * i, 8));
  }
  return values;
}

TEST_F(OutputTest, VtuArraysDecodeToTheFrameExactly) {
  const std::vector<double> positions = {0, 0, 0, 1, 0.1, 0, 2, -0.5, 1e-300};
  const std::vector<std::int64_t> links = {0, 1, 1, 2};
  const std::vector<double> velocity = {1.0 / 3.0, 0, -0, 4, 5, 6, -7e200, 8, 9};
  const std::vector<double> mass = {1, 2, 3};
  const std::vector<double> tension = {0.25, -1e10};
  const VtkFrame frame{&positions,
                       &links,
                       {{"velocity", 3, &velocity}, {"mass", 1, &mass}},
                       {{"tension", 1, &tension}}};
  writeVtu(path("frame.vtu"), frame);
  EXPECT_EQ(listing(), std::vector<std::string>{"frame.vtu"});

  const std::string xml = readFile(path("frame.vtu"));
  EXPECT_NE(xml.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(xml.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(xml.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"3\" NumberOfCells=\"2\">"), std::string::npos);

  const std::vector<DataArray> arrays = dataArrays(xml);
  ASSERT_EQ(arrays.size(), 7u);
  const auto expectTag = [&](std::size_t i, const std::string& attributes) {
    EXPECT_EQ(arrays[i].tag, "<DataArray " + attributes + " format=\"binary\">");
  };
  expectTag(0, "type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"");
  expectTag(1, "type=\"Float64\" Name=\"mass\" NumberOfComponents=\"1\"");
  expectTag(2, "type=\"Float64\" Name=\"tension\" NumberOfComponents=\"1\"");
  expectTag(3, "type=\"Float64\" NumberOfComponents=\"3\"");
  expectTag(4, "type=\"Int64\" Name=\"connectivity\"");
  expectTag(5, "type=\"Int64\" Name=\"offsets\"");
  expectTag(6, "type=\"UInt8\" Name=\"types\"");
  EXPECT_LT(xml.find("<PointData>"), xml.find(arrays[0].tag));
  EXPECT_LT(xml.find("<CellData>"), xml.find(arrays[2].tag));
  EXPECT_LT(xml.find("<Points>"), xml.find(arrays[3].tag));
  EXPECT_LT(xml.find("<Cells>"), xml.find(arrays[4].tag));

  const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), 8 * a.size()) == 0;
  };
  EXPECT_TRUE(same(asFloat64(arrays[0].payload), velocity));  // bitwise: keeps -0 and 1/3
  EXPECT_TRUE(same(asFloat64(arrays[1].payload), mass));
  EXPECT_TRUE(same(asFloat64(arrays[2].payload), tension));
  EXPECT_TRUE(same(asFloat64(arrays[3].payload), positions));
  EXPECT_EQ(asInt64(arrays[4].payload), links);
  EXPECT_EQ(asInt64(arrays[5].payload), (std::vector<std::int64_t>{2, 4}));
  EXPECT_EQ(arrays[6].payload, std::string("\x03\x03"));
}

TEST_F(OutputTest, VtuEncodesArraysLargerThanOneChunk) {
  // 5000 links make a 80 kB connectivity array, several of the encoder's chunks.
  const std::int64_t numNodes = 5001;
  std::vector<double> positions;
  for (std::int64_t k = 0; k < numNodes; ++k) {
    positions.insert(positions.end(), {k * 0.1, std::sin(k * 1.0), 1.0 / (k + 1)});
  }
  std::vector<std::int64_t> links;
  for (std::int64_t l = 0; l + 1 < numNodes; ++l) {
    links.insert(links.end(), {l, (l * 7919 + 1) % numNodes});
  }
  writeVtu(path("big.vtu"), VtkFrame{&positions, &links, {}, {}});

  const std::vector<DataArray> arrays = dataArrays(readFile(path("big.vtu")));
  ASSERT_EQ(arrays.size(), 4u);
  EXPECT_EQ(asFloat64(arrays[0].payload), positions);
  EXPECT_EQ(asInt64(arrays[1].payload), links);
  const std::vector<std::int64_t> offsets = asInt64(arrays[2].payload);
  ASSERT_EQ(offsets.size(), links.size() / 2);
  for (std::size_t l = 0; l < offsets.size(); ++l) {
    EXPECT_EQ(offsets[l], static_cast<std::int64_t>(2 * (l + 1)));
  }
  EXPECT_EQ(arrays[3].payload, std::string(links.size() / 2, '\x03'));
}

TEST_F(OutputTest, VtuRejectsAnInconsistentFrameBeforeWriting) {
  const std::vector<double> positions = {0, 0, 0, 1, 0, 0};
  const std::vector<std::int64_t> badLink = {0, 2};
  const std::vector<std::int64_t> link = {0, 1};
  const std::vector<double> shortField = {1};
  EXPECT_THROW(writeVtu(path("a.vtu"), VtkFrame{&positions, &badLink, {}, {}}),
               std::invalid_argument);
  EXPECT_THROW(writeVtu(path("b.vtu"), VtkFrame{&positions, &link, {{"mass", 1, &shortField}}, {}}),
               std::invalid_argument);
  EXPECT_THROW(writeVtu(path("c.vtu"), VtkFrame{&positions, &link, {}, {{"t", 2, &shortField}}}),
               std::invalid_argument);
  EXPECT_THROW(writeVtu(path("d.vtu"), VtkFrame{nullptr, &link, {}, {}}), std::invalid_argument);
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputTest, PvdListsTimesAndFilesInOrder) {
  PvdSeries series(path("run.pvd"));
  series.add(0.0, "frames/run_0.vtu");
  series.write();
  series.add(0.1, "frames/run_1.vtu");
  series.add(2.5e-7, "frames/a&b.vtu");
  series.write();
  EXPECT_EQ(readFile(path("run.pvd")),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n"
            "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"frames/run_0.vtu\"/>\n"
            "    <DataSet timestep=\"0.10000000000000001\" group=\"\" part=\"0\" "
            "file=\"frames/run_1.vtu\"/>\n"
            "    <DataSet timestep=\"2.4999999999999999e-07\" group=\"\" part=\"0\" "
            "file=\"frames/a&amp;b.vtu\"/>\n"
            "  </Collection>\n"
            "</VTKFile>\n");
  EXPECT_EQ(listing(), std::vector<std::string>{"run.pvd"});
  EXPECT_THROW(series.add(std::nan(""), "x.vtu"), std::invalid_argument);
}

}  // namespace
