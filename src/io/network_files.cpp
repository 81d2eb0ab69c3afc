#include "hooke/io/network_files.hpp"

#include "hooke/io/input_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <string_view>
#include <unordered_map>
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
constexpr Noun kAnchor{"anchor", "anchors"};
constexpr Noun kPointLoad{"point load", "point loads"};
constexpr Noun kTarget{"target", "targets"};
constexpr Noun kBeam{"beam", "beams"};
constexpr Noun kMassivePoint{"massive point", "massive points"};
// What the scene holds, for the files that must list one record per item.
constexpr Noun kNode{"node", "nodes"};
constexpr Noun kLink{"link", "links"};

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
  /// The 1-based physical line the tokens come from.
  long lineNumber() const { return lineNumber_; }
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

  /// Records a warning about the current line. Of each kind the first few are kept, where a
  /// file with thousands would bury everything else; finish() counts the rest.
  void warn(const std::string& kind, const std::string& message) {
    if (++warned_[kind] <= kWarningsShown) note(lineNumber_, message);
  }

  /// Records a warning about `line` that is not counted by kind.
  void note(long line, const std::string& message) {
    if (sink_) held_.emplace_back(line, name_ + ":" + std::to_string(line) + ": " + message);
  }

  /// Warnings of `kind` found by others (a streamed read's repeated springs): the first few by
  /// line, and how many there were in all.
  void add(const std::string& kind, const std::vector<std::pair<long, std::string>>& first,
           std::int64_t total) {
    warned_[kind] += total;
    for (std::size_t w = 0; w < first.size() && w < std::size_t{kWarningsShown}; ++w)
      note(first[w].first, first[w].second);
  }

  /// Sends the warnings kept, in line order (those of one line in the order they came), then
  /// the counts of those held back.
  void finish() {
    if (!sink_) return;
    std::stable_sort(held_.begin(), held_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [line, message] : held_) sink_->push_back(std::move(message));
    held_.clear();
    for (const auto& [kind, count] : warned_)
      if (count > kWarningsShown)
        sink_->push_back(name_ + ": ... and " + std::to_string(count - kWarningsShown) +
                         " more line" + (count - kWarningsShown == 1 ? "" : "s") + " with " + kind);
  }

  void setSink(Warnings* sink) { sink_ = sink; }

 private:
  void split() {
    tokens_.clear();
    // Cutting the comment off, rather than just stopping before it, leaves every token followed
    // by a blank or the terminating NUL, which is where strtod and strtoll stop. IBAMR's three
    // comment characters (IBStandardInitializer's discard_comments).
    const std::size_t comment = line_.find_first_of("#!%");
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
  Warnings* sink_ = nullptr;
  std::map<std::string, std::int64_t> warned_;
  std::vector<std::pair<long, std::string>> held_;  ///< line, warning
};

/// Reads the first data line, which starts with the number of records; the rest of the line is
/// ignored, as IBAMR does (its files write "48 vertices" or "48 # vertices").
std::int64_t readCount(LineTokenizer& lines, const Noun& noun) {
  if (!lines.next()) {
    lines.fail(
        std::string("the file holds no data; its first line must be the number of ") + noun.plural,
        {});
  }
  const std::string what = std::string("the number of ") + noun.plural;
  const std::int64_t count = lines.integer(0, what.c_str());
  if (count < 0) {
    lines.fail(what + " is negative", lines.token(0));
  }
  return count;
}

/// The count line just read must announce one record per item (node, link) of the scene.
void requireOnePer(const LineTokenizer& lines, std::int64_t count, std::int64_t numItems,
                   const Noun& noun, const Noun& item, const char* hint = "") {
  if (count != numItems) {
    lines.fail("the file lists " + countOf(count, noun) + " but the scene has " +
                   countOf(numItems, item) + hint,
               lines.token(0));
  }
}

/// Token i of the current line as the index of one of the scene's numNodes nodes.
std::int64_t nodeIndex(const LineTokenizer& lines, std::size_t i, std::int64_t numNodes) {
  const std::int64_t node = lines.integer(i, "node index");
  if (node < 0 || node >= numNodes) {
    // One past the last node is what a file numbered from 1 looks like.
    lines.fail("node index " + std::to_string(node) + " is out of range [0, " +
                   std::to_string(numNodes) + ")" +
                   (node == numNodes ? "; indices count from 0, as in IBAMR: is the file "
                                       "numbered from 1?"
                                     : ""),
               lines.token(i));
  }
  return node;
}

/// What follows the records the count line announces.
enum class Trailing {
  /// IBAMR's files: ignored with a warning, as IBAMR reads exactly the announced records (real
  /// files rely on it: a spring file announcing 799 springs and holding 800).
  Ignored,
  /// Hooke's own one-value-per-item files: a count that disagrees with the data is corruption.
  Rejected,
};

/// Moves to the next of the `count` records, record `k` (0-based).
void nextRecord(LineTokenizer& lines, std::int64_t k, std::int64_t count, const Noun& noun) {
  if (!lines.next())
    lines.fail("expected " + countOf(count, noun) + ", file ends after " + std::to_string(k), {});
}

/// After the `count` records: deals with any data beyond them as `trailing` says.
void readTrailing(LineTokenizer& lines, std::int64_t count, const Noun& noun, Trailing trailing) {
  if (!lines.next()) return;
  if (trailing == Trailing::Rejected)
    lines.fail("extra data after the " + countOf(count, noun) + " the first line announces",
               lines.data());
  const long first = lines.lineNumber();
  long more = 1;
  while (lines.next()) ++more;
  lines.note(first, std::to_string(more) + " data line" + (more == 1 ? "" : "s") + " after the " +
                        countOf(count, noun) +
                        " the first line announces, ignored (as IBAMR does)");
}

/// Hands each of the `count` data lines after the count line to `record`, with its 0-based index,
/// then deals with any data beyond them as `trailing` says.
template <class Record>
void readRecords(LineTokenizer& lines, std::int64_t count, const Noun& noun, Trailing trailing,
                 Record&& record) {
  for (std::int64_t k = 0; k < count; ++k) {
    nextRecord(lines, k, count, noun);
    record(k);
  }
  readTrailing(lines, count, noun, trailing);
}

/// A line with more values than the record needs: IBAMR ignores the rest, so Hooke does too,
/// and says so once a file.
void noteExtraValues(LineTokenizer& lines, std::size_t used, const char* record) {
  if (lines.size() > used)
    lines.warn("values beyond " + std::string(record) + ", ignored (as IBAMR does)",
               std::to_string(lines.size()) + " values; only the first " + std::to_string(used) +
                   " (" + record + ") are read, as IBAMR does");
}

std::ifstream openForReading(const std::string& path) { return openTextFile(path); }

/// The current line as a vertex: x y z to `x`.
void parseVertex(LineTokenizer& lines, double* x) {
  lines.requireValues(2, std::numeric_limits<std::size_t>::max(),
                      "a vertex line must hold 2 or 3 values (x y [z])");
  noteExtraValues(lines, 3, "x y z");
  x[0] = lines.real(0, "x coordinate");
  x[1] = lines.real(1, "y coordinate");
  x[2] = lines.size() >= 3 ? lines.real(2, "z coordinate") : 0.0;
}

struct SpringLine {
  std::int64_t i, j;
  double stiffness, restLength;
};

/// The current line as spring `spring`. A spring from a node to itself is warned of here; it
/// comes back with i == j, to be left out.
SpringLine parseSpring(LineTokenizer& lines, std::int64_t spring, std::int64_t numNodes) {
  lines.requireValues(4, std::numeric_limits<std::size_t>::max(),
                      "a spring line must hold at least 4 values (i j stiffness rest_length)");
  SpringLine s;
  s.i = nodeIndex(lines, 0, numNodes);
  s.j = nodeIndex(lines, 1, numNodes);
  s.stiffness = lines.real(2, "stiffness");
  if (s.stiffness < 0.0) {
    lines.fail("stiffness is negative", lines.token(2));
  }
  s.restLength = lines.real(3, "rest length");
  if (s.restLength < 0.0) {
    lines.fail("rest length is negative", lines.token(3));
  }
  // Column 5 is IBAMR's force-function index; 0 is its default, the linear law.
  if (lines.size() > 4 && lines.token(4) != "0")
    lines.warn("a force-function index that is not 0",
               "force-function index '" + std::string(lines.token(4)) +
                   "' is not 0; Hooke applies the linear spring law to every spring");
  // IBAMR accepts a spring from a node to itself and it exerts no force (IBStandardForceGen).
  if (s.i == s.j)
    lines.warn("a spring from a node to itself",
               "spring " + std::to_string(spring) + " joins node " + std::to_string(s.i) +
                   " to itself; it exerts no force and is left out, as in IBAMR");
  return s;
}

/// The count line of Hooke's mass file: one mass a node.
void requireOneMassPer(const LineTokenizer& lines, std::int64_t count, std::int64_t numNodes) {
  requireOnePer(lines, count, numNodes, kMass, kNode,
                " (one mass a node; IBAMR's .mass, 'i mass kappa', is Scene/Massive Points File)");
}

/// The current line as one node's mass.
double parseMass(const LineTokenizer& lines) {
  if (lines.size() == 3)
    lines.fail(
        "a mass line must hold exactly 1 value, not 3: is this IBAMR's .mass ('i mass "
        "kappa')? Give it as Scene/Massive Points File",
        lines.data());
  lines.requireValues(1, 1, "a mass line must hold exactly 1 value");
  const double mass = lines.real(0, "mass");
  if (mass <= 0.0) lines.fail("mass is not positive", lines.token(0));
  return mass;
}

/// The current line as one node's velocity: vx vy vz to `v`.
void parseVelocity(const LineTokenizer& lines, double* v) {
  lines.requireValues(3, 3, "a velocity line must hold exactly 3 values (vx vy vz)");
  v[0] = lines.real(0, "x velocity");
  v[1] = lines.real(1, "y velocity");
  v[2] = lines.real(2, "z velocity");
}

/// The current line as an anchor: its node.
std::int64_t parseAnchor(LineTokenizer& lines, std::int64_t numNodes) {
  noteExtraValues(lines, 1, "the node index");
  return nodeIndex(lines, 0, numNodes);
}

/// The current line as a point load: its node, and fx fy fz to `force`.
std::int64_t parsePointLoad(const LineTokenizer& lines, std::int64_t numNodes, double* force) {
  lines.requireValues(4, 4, "a point load line must hold exactly 4 values (i fx fy fz)");
  const std::int64_t node = nodeIndex(lines, 0, numNodes);
  force[0] = lines.real(1, "x force");
  force[1] = lines.real(2, "y force");
  force[2] = lines.real(3, "z force");
  return node;
}

struct TargetLine {
  std::int64_t node;
  double stiffness, damping;
};

/// The current line as a target; a repeat is the caller's to find.
TargetLine parseTarget(LineTokenizer& lines, std::int64_t numNodes) {
  lines.requireValues(2, std::numeric_limits<std::size_t>::max(),
                      "a target line must hold 2 or 3 values (i kappa [eta])");
  noteExtraValues(lines, 3, "i kappa eta");
  TargetLine t;
  t.node = nodeIndex(lines, 0, numNodes);
  t.stiffness = lines.real(1, "stiffness (kappa)");
  if (t.stiffness < 0.0) lines.fail("stiffness (kappa) is negative", lines.token(1));
  t.damping = lines.size() >= 3 ? lines.real(2, "damping (eta)") : 0.0;
  if (t.damping < 0.0) lines.fail("damping (eta) is negative", lines.token(2));
  return t;
}

/// The current line as a massive point: i mass kappa to `p` (the node as a double, exact below
/// 2^53); a repeat is the caller's to find.
void parseMassivePoint(LineTokenizer& lines, std::int64_t numNodes, double* p) {
  lines.requireValues(3, std::numeric_limits<std::size_t>::max(),
                      "a massive point line must hold 3 values (i mass kappa)");
  noteExtraValues(lines, 3, "i mass kappa");
  p[0] = static_cast<double>(nodeIndex(lines, 0, numNodes));
  p[1] = lines.real(1, "mass");
  if (p[1] < 0.0) lines.fail("mass is negative", lines.token(1));
  p[2] = lines.real(2, "stiffness (kappa)");
  if (p[2] < 0.0) lines.fail("stiffness (kappa) is negative", lines.token(2));
}

/// The current line as beam `beam`: prev curr next rigidity cx cy cz to `b` (the nodes as
/// doubles, exact below 2^53; a curvature not given is 0).
void parseBeam(LineTokenizer& lines, std::int64_t beam, std::int64_t numNodes, double* b) {
  lines.requireValues(
      4, std::numeric_limits<std::size_t>::max(),
      "a beam line must hold at least 4 values (prev curr next rigidity [curvature])");
  noteExtraValues(lines, 7, "prev curr next rigidity cx cy cz");
  std::int64_t nodes[3];
  for (int a = 0; a < 3; ++a) nodes[a] = nodeIndex(lines, a, numNodes);
  if (nodes[1] == nodes[0] || nodes[1] == nodes[2])
    lines.fail("beam " + std::to_string(beam) + " bends at node " + std::to_string(nodes[1]) +
                   ", which is also one of its ends",
               lines.data());
  const double rigidity = lines.real(3, "rigidity");
  if (rigidity < 0.0) lines.fail("rigidity is negative", lines.token(3));
  // IBAMR reads NDIM components or none; a 2-D file's two mean cz = 0.
  if (lines.size() == 5)
    lines.fail("incomplete curvature: give 2 or 3 components, or none", lines.data());
  for (int a = 0; a < 3; ++a) b[a] = static_cast<double>(nodes[a]);
  b[3] = rigidity;
  for (std::size_t a = 0; a < 3; ++a)
    b[4 + a] = 4 + a < lines.size() ? lines.real(4 + a, "curvature") : 0.0;
}

/// A file of one value a link: what its values are called in messages, and how one is read.
struct LinkValue {
  explicit LinkValue(const char* what)
      : quantity(what != nullptr && *what != '\0' ? what : "link"),
        singular(quantity + " value"),
        plural(quantity + " values"),
        rule("each line must hold exactly 1 " + singular),
        noun{singular.c_str(), plural.c_str()} {}
  LinkValue(const LinkValue&) = delete;

  /// The current line's value, >= 0.
  double parse(const LineTokenizer& lines) const {
    lines.requireValues(1, 1, rule.c_str());
    const double value = lines.real(0, quantity.c_str());
    if (value < 0.0) lines.fail(quantity + " is negative", lines.token(0));
    return value;
  }

  const std::string quantity, singular, plural, rule;
  const Noun noun;
};

/// The count line of a file of link values: one a link.
void requireOneLinkValuePer(const LineTokenizer& lines, std::int64_t count, std::int64_t numLinks,
                            const Noun& noun) {
  requireOnePer(lines, count, numLinks, noun, kLink,
                " (one a spring the Spring File kept, in its order, then one a massive point; "
                "the Spring File's warnings name the springs left out)");
}

constexpr const char* kRepeatedTarget = "a repeated target";

std::string repeatedTargetMessage(std::int64_t node, long firstLine) {
  return "node " + std::to_string(node) + " has a target on line " + std::to_string(firstLine) +
         " already; this one is skipped, as IBAMR skips it";
}

constexpr const char* kRepeatedMassivePoint = "a repeated node";

std::string repeatedMassivePointMessage(std::int64_t node, long lastLine) {
  return "node " + std::to_string(node) + " already has a massive point on line " +
         std::to_string(lastLine) + "; this line replaces it, as in IBAMR";
}

constexpr const char* kRepeatedSpring = "a repeated spring";

std::string repeatedSpringMessage(std::int64_t spring, std::int64_t i, std::int64_t j,
                                  long firstLine) {
  return "spring " + std::to_string(spring) + " joins nodes " + std::to_string(i) + " and " +
         std::to_string(j) + " again (first on line " + std::to_string(firstLine) +
         "); skipped, as IBAMR skips it";
}

}  // namespace

std::vector<double> readVertices(std::istream& in, const std::string& name, Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kVertex);
  std::vector<double> positions;
  positions.reserve(3 * lines.reservation(count));
  readRecords(lines, count, kVertex, Trailing::Ignored, [&](std::int64_t) {
    double x[3];
    parseVertex(lines, x);
    positions.insert(positions.end(), x, x + 3);
  });
  lines.finish();
  return positions;
}

std::vector<double> readVertexFile(const std::string& path, Warnings* warnings) {
  std::ifstream in = openForReading(path);
  return readVertices(in, path, warnings);
}

SpringData readSprings(std::istream& in, const std::string& name, std::int64_t numNodes,
                       Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kSpring);
  SpringData springs;
  std::map<std::pair<std::int64_t, std::int64_t>, long> seen;
  const std::size_t reservation = lines.reservation(count);
  springs.nodes.reserve(2 * reservation);
  springs.stiffness.reserve(reservation);
  springs.restLength.reserve(reservation);
  readRecords(lines, count, kSpring, Trailing::Ignored, [&](std::int64_t spring) {
    const SpringLine s = parseSpring(lines, spring, numNodes);
    if (s.i == s.j) return;
    // IBAMR keys springs by their node pair and keeps the first of a repeat.
    const auto pair = std::make_pair(std::min(s.i, s.j), std::max(s.i, s.j));
    const auto [it, fresh] = seen.emplace(pair, lines.lineNumber());
    if (!fresh) {
      lines.warn(kRepeatedSpring, repeatedSpringMessage(spring, s.i, s.j, it->second));
      return;
    }
    springs.nodes.push_back(s.i);
    springs.nodes.push_back(s.j);
    springs.stiffness.push_back(s.stiffness);
    springs.restLength.push_back(s.restLength);
  });
  lines.finish();
  return springs;
}

SpringData readSpringFile(const std::string& path, std::int64_t numNodes, Warnings* warnings) {
  std::ifstream in = openForReading(path);
  return readSprings(in, path, numNodes, warnings);
}

struct RecordReader::Impl {
  Impl(const std::string& path, Kind of, std::int64_t nodes)
      : in(openForReading(path)), lines(in, path), kind(of), numNodes(nodes) {}
  std::ifstream in;
  LineTokenizer lines;
  Kind kind;
  const LinkValue damping{"damping"};
  std::int64_t numNodes, count = 0, next = 0;
  /// Of each Kind, in its order: its records' noun, their values, and what may follow them
  /// (IBAMR's files end where their count says; Hooke's own must hold exactly their records).
  struct Rules {
    Noun noun;
    int width;
    Trailing trailing;
  };
  static constexpr Rules kRules[] = {
      {kVertex, 3, Trailing::Ignored},      {kSpring, 5, Trailing::Ignored},
      {kMass, 1, Trailing::Rejected},       {kVelocity, 3, Trailing::Rejected},
      {kAnchor, 1, Trailing::Ignored},      {kPointLoad, 4, Trailing::Rejected},
      {kTarget, 4, Trailing::Ignored},      {kBeam, 7, Trailing::Ignored},
      {{}, 1, Trailing::Rejected},  // damping: its noun is the LinkValue's
      {kMassivePoint, 4, Trailing::Ignored}};
  const Rules& rules() const { return kRules[static_cast<int>(kind)]; }
  const Noun& noun() const { return kind == Kind::Damping ? damping.noun : rules().noun; }
};

RecordReader::RecordReader(const std::string& path, Kind kind, std::int64_t numNodes,
                           Warnings* warnings)
    : impl_(std::make_unique<Impl>(path, kind, numNodes)) {
  auto& lines = impl_->lines;
  lines.setSink(warnings);
  impl_->count = readCount(lines, impl_->noun());
  if (kind == Kind::Masses) requireOneMassPer(lines, impl_->count, numNodes);
  if (kind == Kind::Velocities) requireOnePer(lines, impl_->count, numNodes, kVelocity, kNode);
  if (kind == Kind::Damping)
    requireOneLinkValuePer(lines, impl_->count, numNodes, impl_->damping.noun);
  // A count the rest of the file cannot hold would have every rank make room for records that
  // are not there: the records are read here instead, to the error that says where they end.
  if (static_cast<std::int64_t>(lines.reservation(impl_->count)) < impl_->count) {
    std::vector<double> record(width());
    while (true) read(1, record.data());
  }
}

RecordReader::~RecordReader() = default;

std::int64_t RecordReader::count() const { return impl_->count; }

int RecordReader::width() const { return impl_->rules().width; }

void RecordReader::read(std::int64_t n, double* values) {
  auto& m = *impl_;
  for (std::int64_t r = 0; r < n; ++r, ++m.next, values += width()) {
    nextRecord(m.lines, m.next, m.count, m.noun());
    switch (m.kind) {
      case Kind::Vertices:
        parseVertex(m.lines, values);
        break;
      case Kind::Masses:
        values[0] = parseMass(m.lines);
        break;
      case Kind::Velocities:
        parseVelocity(m.lines, values);
        break;
      case Kind::Springs: {
        const SpringLine s = parseSpring(m.lines, m.next, m.numNodes);
        // Indices and line numbers below 2^53 are exact as doubles.
        values[0] = static_cast<double>(s.i);
        values[1] = static_cast<double>(s.j);
        values[2] = s.stiffness;
        values[3] = s.restLength;
        values[4] = static_cast<double>(m.lines.lineNumber());
        break;
      }
      case Kind::Anchors:
        values[0] = static_cast<double>(parseAnchor(m.lines, m.numNodes));
        break;
      case Kind::PointLoads:
        values[0] = static_cast<double>(parsePointLoad(m.lines, m.numNodes, values + 1));
        break;
      case Kind::Damping:
        values[0] = m.damping.parse(m.lines);
        break;
      case Kind::Beams:
        parseBeam(m.lines, m.next, m.numNodes, values);
        break;
      case Kind::MassivePoints:
        parseMassivePoint(m.lines, m.numNodes, values);
        values[3] = static_cast<double>(m.lines.lineNumber());
        break;
      case Kind::Targets: {
        const TargetLine t = parseTarget(m.lines, m.numNodes);
        values[0] = static_cast<double>(t.node);
        values[1] = t.stiffness;
        values[2] = t.damping;
        values[3] = static_cast<double>(m.lines.lineNumber());
        break;
      }
    }
  }
}

void RecordReader::finish(const std::vector<Repeat>& first, std::int64_t repeats) {
  auto& m = *impl_;
  readTrailing(m.lines, m.count, m.noun(), m.rules().trailing);
  std::vector<std::pair<long, std::string>> notes;
  for (const auto& r : first)
    notes.emplace_back(
        r.line, m.kind == Kind::Springs   ? repeatedSpringMessage(r.record, r.i, r.j, r.firstLine)
                : m.kind == Kind::Targets ? repeatedTargetMessage(r.i, r.firstLine)
                                          : repeatedMassivePointMessage(r.i, r.firstLine));
  const char* category = m.kind == Kind::Springs   ? kRepeatedSpring
                         : m.kind == Kind::Targets ? kRepeatedTarget
                                                   : kRepeatedMassivePoint;
  if (repeats > 0) m.lines.add(category, notes, repeats);
  m.lines.finish();
}

std::vector<double> readMasses(std::istream& in, const std::string& name, std::int64_t numNodes) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kMass);
  requireOneMassPer(lines, count, numNodes);
  std::vector<double> masses;
  masses.reserve(lines.reservation(count));
  readRecords(lines, count, kMass, Trailing::Rejected,
              [&](std::int64_t) { masses.push_back(parseMass(lines)); });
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
  requireOnePer(lines, count, numNodes, kVelocity, kNode);
  std::vector<double> velocities;
  velocities.reserve(3 * lines.reservation(count));
  readRecords(lines, count, kVelocity, Trailing::Rejected, [&](std::int64_t) {
    double v[3];
    parseVelocity(lines, v);
    velocities.insert(velocities.end(), v, v + 3);
  });
  return velocities;
}

std::vector<double> readVelocityFile(const std::string& path, std::int64_t numNodes) {
  std::ifstream in = openForReading(path);
  return readVelocities(in, path, numNodes);
}

std::vector<std::int64_t> readAnchors(std::istream& in, const std::string& name,
                                      std::int64_t numNodes, Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kAnchor);
  std::vector<std::int64_t> anchors;
  anchors.reserve(lines.reservation(count));
  readRecords(lines, count, kAnchor, Trailing::Ignored,
              [&](std::int64_t) { anchors.push_back(parseAnchor(lines, numNodes)); });
  lines.finish();
  return anchors;
}

PointLoadData readPointLoads(std::istream& in, const std::string& name, std::int64_t numNodes) {
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, kPointLoad);
  PointLoadData loads;
  const std::size_t reservation = lines.reservation(count);
  loads.nodes.reserve(reservation);
  loads.forces.reserve(3 * reservation);
  readRecords(lines, count, kPointLoad, Trailing::Rejected, [&](std::int64_t) {
    double force[3];
    loads.nodes.push_back(parsePointLoad(lines, numNodes, force));
    loads.forces.insert(loads.forces.end(), force, force + 3);
  });
  return loads;
}

TargetData readTargets(std::istream& in, const std::string& name, std::int64_t numNodes,
                       Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kTarget);
  TargetData targets;
  const std::size_t reservation = lines.reservation(count);
  targets.nodes.reserve(reservation);
  targets.stiffness.reserve(reservation);
  targets.damping.reserve(reservation);
  // The line each node was first listed on, to name both lines of a repeat.
  std::unordered_map<std::int64_t, long> lineOf;
  lineOf.reserve(reservation);
  readRecords(lines, count, kTarget, Trailing::Ignored, [&](std::int64_t) {
    const TargetLine t = parseTarget(lines, numNodes);
    // IBAMR keeps a node's first target point and skips a repeat with a warning.
    const auto [first, isNew] = lineOf.emplace(t.node, lines.lineNumber());
    if (!isNew) {
      lines.warn(kRepeatedTarget, repeatedTargetMessage(t.node, first->second));
      return;
    }
    targets.nodes.push_back(t.node);
    targets.stiffness.push_back(t.stiffness);
    targets.damping.push_back(t.damping);
  });
  lines.finish();
  return targets;
}

BeamData readBeams(std::istream& in, const std::string& name, std::int64_t numNodes,
                   Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kBeam);
  BeamData beams;
  const std::size_t reservation = lines.reservation(count);
  beams.nodes.reserve(3 * reservation);
  beams.rigidity.reserve(reservation);
  beams.curvature.reserve(3 * reservation);
  readRecords(lines, count, kBeam, Trailing::Ignored, [&](std::int64_t beam) {
    double b[7];
    parseBeam(lines, beam, numNodes, b);
    for (int a = 0; a < 3; ++a) beams.nodes.push_back(static_cast<std::int64_t>(b[a]));
    beams.rigidity.push_back(b[3]);
    beams.curvature.insert(beams.curvature.end(), b + 4, b + 7);
  });
  lines.finish();
  return beams;
}

MassivePointData readMassivePoints(std::istream& in, const std::string& name, std::int64_t numNodes,
                                   Warnings* warnings) {
  LineTokenizer lines(in, name);
  lines.setSink(warnings);
  const std::int64_t count = readCount(lines, kMassivePoint);
  MassivePointData points;
  std::unordered_map<std::int64_t, std::pair<std::size_t, long>> where;  // node: (record, line)
  readRecords(lines, count, kMassivePoint, Trailing::Ignored, [&](std::int64_t) {
    double p[3];
    parseMassivePoint(lines, numNodes, p);
    const auto node = static_cast<std::int64_t>(p[0]);
    // IBAMR stores them by node, so a later line replaces an earlier one.
    const auto [it, fresh] = where.emplace(node, std::make_pair(points.nodes.size(), 0L));
    if (!fresh) {
      lines.warn(kRepeatedMassivePoint, repeatedMassivePointMessage(node, it->second.second));
      points.mass[it->second.first] = p[1];
      points.stiffness[it->second.first] = p[2];
      it->second.second = lines.lineNumber();
      return;
    }
    it->second.second = lines.lineNumber();
    points.nodes.push_back(node);
    points.mass.push_back(p[1]);
    points.stiffness.push_back(p[2]);
  });
  lines.finish();
  return points;
}

MassivePointData readMassivePointFile(const std::string& path, std::int64_t numNodes,
                                      Warnings* warnings) {
  std::ifstream in = openForReading(path);
  return readMassivePoints(in, path, numNodes, warnings);
}

std::vector<double> readLinkValues(std::istream& in, const std::string& name, std::int64_t numLinks,
                                   const char* what) {
  const LinkValue value(what);
  LineTokenizer lines(in, name);
  const std::int64_t count = readCount(lines, value.noun);
  requireOneLinkValuePer(lines, count, numLinks, value.noun);
  std::vector<double> values;
  values.reserve(lines.reservation(count));
  readRecords(lines, count, value.noun, Trailing::Rejected,
              [&](std::int64_t) { values.push_back(value.parse(lines)); });
  return values;
}

std::string zeroValuesWarning(const std::string& file, const std::vector<double>& values,
                              const std::string& records, const std::string& what,
                              const std::string& remedy) {
  return zeroValuesWarning(file, std::count(values.begin(), values.end(), 0.0),
                           static_cast<std::int64_t>(values.size()), records, what, remedy);
}

std::string zeroValuesWarning(const std::string& file, std::int64_t zero, std::int64_t count,
                              const std::string& records, const std::string& what,
                              const std::string& remedy) {
  if (zero == 0) return "";
  return file + ": " + std::to_string(zero) + " of " + std::to_string(count) + " " + records +
         (zero == 1 ? " has zero " + what + " and exerts" : " have zero " + what + " and exert") +
         " no force (IBAMR warns of it too)" + remedy;
}

}  // namespace hooke::io
