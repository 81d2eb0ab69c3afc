#include "hooke/io/network_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string_view>
#include <utility>

#include "hooke/core/error.hpp"

namespace hooke::io {

namespace {

// Counts come from untrusted files: reserving one blindly would let a single bad line exhaust
// memory before the short file proves it wrong. This much is reserved when the stream cannot tell
// how much data it has left.
constexpr std::int64_t kMaxBlindReserve = std::int64_t{1} << 20;

struct Noun {
  const char* singular;
  const char* plural;
};

constexpr Noun kVertex{"vertex", "vertices"};
constexpr Noun kSpring{"spring", "springs"};
constexpr Noun kMass{"mass", "masses"};
constexpr Noun kVelocity{"velocity", "velocities"};

std::string countOf(std::int64_t n, const Noun& noun) {
  return std::to_string(n) + " " + (n == 1 ? noun.singular : noun.plural);
}

// '\r' included so that files written on Windows read the same.
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Walks a file's data lines, skipping blank and comment-only ones, and splits each into tokens
// without copying them. Every error it raises names the file, the current line and the text.
class LineTokenizer {
 public:
  LineTokenizer(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /// Moves to the next line holding data; false at the end of the input.
  bool next() {
    while (std::getline(in_, line_)) {
      ++lineNumber_;
      split();
      if (!tokens_.empty()) {
        return true;
      }
    }
    if (in_.bad()) {
      fail("read error", {});
    }
    return false;
  }

  /// How many records may be reserved for a count just read: no more than the lines the rest of
  /// the stream could hold, so a true count costs no reallocation and a false one little memory.
  std::size_t reservation(std::int64_t count) {
    std::int64_t bound = kMaxBlindReserve;
    const std::streampos here = in_.tellg();
    if (here != std::streampos(-1)) {
      in_.seekg(0, std::ios::end);
      const std::streamoff left = in_.tellg() - here;
      in_.seekg(here);
      // Every line holds at least one character and a newline.
      bound = static_cast<std::int64_t>(left / 2 + 1);
    }
    return static_cast<std::size_t>(std::min(count, bound));
  }

  std::size_t size() const { return tokens_.size(); }
  std::string_view token(std::size_t i) const { return tokens_[i]; }

  /// The current line from its first token to the end of its last: what the user wrote.
  std::string_view data() const {
    const char* begin = tokens_.front().data();
    const char* end = tokens_.back().data() + tokens_.back().size();
    return std::string_view(begin, static_cast<std::size_t>(end - begin));
  }

  void requireValues(std::size_t minCount, std::size_t maxCount, const char* rule) const {
    if (size() < minCount || size() > maxCount) {
      fail(std::string(rule) + ", not " + std::to_string(size()), data());
    }
  }

  double real(std::size_t i, const char* what) const {
    const std::string_view text = tokens_[i];
    char* end = nullptr;
    const double value = std::strtod(text.data(), &end);
    if (end != text.data() + text.size()) {
      fail(std::string(what) + " is not a number", text);
    }
    if (!std::isfinite(value)) {
      fail(std::string(what) + " is not finite", text);
    }
    return value;
  }

  std::int64_t integer(std::size_t i, const char* what) const {
    const std::string_view text = tokens_[i];
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.data(), &end, 10);
    if (end != text.data() + text.size()) {
      fail(std::string(what) + " is not an integer", text);
    }
    if (errno == ERANGE) {
      fail(std::string(what) + " is out of range", text);
    }
    return static_cast<std::int64_t>(value);
  }

  [[noreturn]] void fail(const std::string& message, std::string_view text) const {
    throw InputError::at(name_, lineNumber_, message, std::string(text));
  }

 private:
  void split() {
    tokens_.clear();
    // Cutting the comment off, rather than just stopping before it, leaves every token followed
    // by a blank or the terminating NUL, which is where strtod and strtoll stop.
    const std::size_t comment = line_.find('#');
    if (comment != std::string::npos) {
      line_.erase(comment);
    }
    const char* p = line_.data();
    const char* const end = p + line_.size();
    for (;;) {
      while (p != end && isBlank(*p)) {
        ++p;
      }
      if (p == end) {
        break;
      }
      const char* const start = p;
      while (p != end && !isBlank(*p)) {
        ++p;
      }
      tokens_.emplace_back(start, static_cast<std::size_t>(p - start));
    }
  }

  std::istream& in_;
  std::string name_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  long lineNumber_ = 0;
};

/// Reads the first data line, which must hold the number of records alone.
std::int64_t readCount(LineTokenizer& lines, const Noun& noun) {
  if (!lines.next()) {
    lines.fail(
        std::string("the file holds no data; its first line must be the number of ") + noun.plural,
        {});
  }
  const std::string what = std::string("the number of ") + noun.plural;
  lines.requireValues(1, 1, ("the first line must hold only " + what + ", as one value").c_str());
  const std::int64_t count = lines.integer(0, what.c_str());
  if (count < 0) {
    lines.fail(what + " is negative", lines.token(0));
  }
  return count;
}

/// The count line just read must announce one record per node of the scene.
void requireOnePerNode(const LineTokenizer& lines, std::int64_t count, std::int64_t numNodes,
                       const Noun& noun) {
  if (count != numNodes) {
    lines.fail("the file lists " + countOf(count, noun) + " but the scene has " +
                   std::to_string(numNodes) + " nodes",
               lines.token(0));
  }
}

/// Hands each of the `count` data lines after the count line to `record`, with its 0-based index,
/// and rejects data beyond them: a count that disagrees with the data is a corrupt file.
template <class Record>
void readRecords(LineTokenizer& lines, std::int64_t count, const Noun& noun, Record&& record) {
  for (std::int64_t k = 0; k < count; ++k) {
    if (!lines.next()) {
      lines.fail("expected " + countOf(count, noun) + ", file ends after " + std::to_string(k), {});
    }
    record(k);
  }
  if (lines.next()) {
    lines.fail("extra data after the " + countOf(count, noun) + " the first line announces",
               lines.data());
  }
}

std::ifstream openForReading(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError::at(path, 0, "cannot open the file for reading");
  }
  return in;
}

}  // namespace

std::vector<double> readVertices(std::istream& in, const std::string& name) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kVertex);
  std::vector<double> positions;
  positions.reserve(3 * lines.reservation(count));
  readRecords(lines, count, kVertex, [&](std::int64_t) {
    lines.requireValues(2, 3, "a vertex line must hold 2 or 3 values (x y [z])");
    positions.push_back(lines.real(0, "x coordinate"));
    positions.push_back(lines.real(1, "y coordinate"));
    positions.push_back(lines.size() == 3 ? lines.real(2, "z coordinate") : 0.0);
  });
  return positions;
}

std::vector<double> readVertexFile(const std::string& path) {
  std::ifstream in = openForReading(path);
  return readVertices(in, path);
}

SpringData readSprings(std::istream& in, const std::string& name, std::int64_t numNodes) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kSpring);
  SpringData springs;
  const std::size_t reservation = lines.reservation(count);
  springs.nodes.reserve(2 * reservation);
  springs.stiffness.reserve(reservation);
  springs.restLength.reserve(reservation);

  const auto nodeIndex = [&](std::size_t i) {
    const std::int64_t node = lines.integer(i, "node index");
    if (node < 0 || node >= numNodes) {
      lines.fail("node index " + std::to_string(node) + " is out of range [0, " +
                     std::to_string(numNodes) + ")",
                 lines.token(i));
    }
    return node;
  };
  readRecords(lines, count, kSpring, [&](std::int64_t spring) {
    lines.requireValues(4, std::numeric_limits<std::size_t>::max(),
                        "a spring line must hold at least 4 values (i j stiffness rest_length)");
    const std::int64_t i = nodeIndex(0);
    const std::int64_t j = nodeIndex(1);
    if (i == j) {
      lines.fail(
          "spring " + std::to_string(spring) + " joins node " + std::to_string(i) + " to itself",
          lines.data());
    }
    const double stiffness = lines.real(2, "stiffness");
    if (stiffness < 0.0) {
      lines.fail("stiffness is negative", lines.token(2));
    }
    const double restLength = lines.real(3, "rest length");
    if (restLength < 0.0) {
      lines.fail("rest length is negative", lines.token(3));
    }
    springs.nodes.push_back(i);
    springs.nodes.push_back(j);
    springs.stiffness.push_back(stiffness);
    springs.restLength.push_back(restLength);
  });
  return springs;
}

SpringData readSpringFile(const std::string& path, std::int64_t numNodes) {
  std::ifstream in = openForReading(path);
  return readSprings(in, path, numNodes);
}

std::vector<double> readMasses(std::istream& in, const std::string& name, std::int64_t numNodes) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kMass);
  requireOnePerNode(lines, count, numNodes, kMass);
  std::vector<double> masses;
  masses.reserve(lines.reservation(count));
  readRecords(lines, count, kMass, [&](std::int64_t) {
    lines.requireValues(1, 1, "a mass line must hold exactly 1 value");
    const double mass = lines.real(0, "mass");
    if (mass <= 0.0) {
      lines.fail("mass is not positive", lines.token(0));
    }
    masses.push_back(mass);
  });
  return masses;
}

std::vector<double> readMassFile(const std::string& path, std::int64_t numNodes) {
  std::ifstream in = openForReading(path);
  return readMasses(in, path, numNodes);
}

std::vector<double> readVelocities(std::istream& in, const std::string& name,
                                   std::int64_t numNodes) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kVelocity);
  requireOnePerNode(lines, count, numNodes, kVelocity);
  std::vector<double> velocities;
  velocities.reserve(3 * lines.reservation(count));
  readRecords(lines, count, kVelocity, [&](std::int64_t) {
    lines.requireValues(3, 3, "a velocity line must hold exactly 3 values (vx vy vz)");
    velocities.push_back(lines.real(0, "x velocity"));
    velocities.push_back(lines.real(1, "y velocity"));
    velocities.push_back(lines.real(2, "z velocity"));
  });
  return velocities;
}

std::vector<double> readVelocityFile(const std::string& path, std::int64_t numNodes) {
  std::ifstream in = openForReading(path);
  return readVelocities(in, path, numNodes);
}

}  // namespace hooke::io
