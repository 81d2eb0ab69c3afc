// libFuzzer target for one network-file reader (io/network_files.hpp), chosen when it is compiled:
// HOOKE_FUZZ_READER is "vertex", "spring", "mass", "velocity", "target" or "anchor". The input is
// the file's text. A reader may refuse it only with InputError, its documented way to fail; what it
// accepts must keep the promises of network_files.hpp, or the target aborts and libFuzzer reports
// the input.

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace hooke::io;

// The scene the records refer to: few nodes, so that the indices the fuzzer writes often fit.
constexpr std::int64_t kNodes = 4;
const std::string kName = "fuzz-input";

void require(bool promise) {
  if (!promise) std::abort();
}

bool finite(const std::vector<double>& values) {
  for (const double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool nonNegative(const std::vector<double>& values) {
  for (const double v : values)
    if (!(v >= 0.0)) return false;
  return finite(values);
}

bool nodesInRange(const std::vector<std::int64_t>& nodes) {
  for (const auto n : nodes)
    if (n < 0 || n >= kNodes) return false;
  return true;
}

void vertex(std::istream& in) {
  const auto x = readVertices(in, kName);
  require(x.size() % 3 == 0 && finite(x));
}

void spring(std::istream& in) {
  const auto s = readSprings(in, kName, kNodes);
  const std::size_t n = s.stiffness.size();
  require(s.nodes.size() == 2 * n && s.restLength.size() == n && nodesInRange(s.nodes));
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = s.nodes[2 * k], j = s.nodes[2 * k + 1];
    require(i != j && pairs.emplace(std::min(i, j), std::max(i, j)).second);
  }
  require(nonNegative(s.stiffness) && nonNegative(s.restLength));
}

void mass(std::istream& in) {
  const auto m = readMasses(in, kName, kNodes);
  require(static_cast<std::int64_t>(m.size()) == kNodes && finite(m));
  for (const double v : m) require(v > 0.0);
}

void velocity(std::istream& in) {
  const auto u = readVelocities(in, kName, kNodes);
  require(static_cast<std::int64_t>(u.size()) == 3 * kNodes && finite(u));
}

void target(std::istream& in) {
  const auto t = readTargets(in, kName, kNodes);
  require(t.stiffness.size() == t.nodes.size() && t.damping.size() == t.nodes.size());
  require(nodesInRange(t.nodes) && nonNegative(t.stiffness) && nonNegative(t.damping));
  require(std::set<std::int64_t>(t.nodes.begin(), t.nodes.end()).size() == t.nodes.size());
}

void anchor(std::istream& in) { require(nodesInRange(readAnchors(in, kName, kNodes))); }

void beam(std::istream& in) {
  const auto b = readBeams(in, kName, kNodes);
  const std::size_t n = b.rigidity.size();
  require(b.nodes.size() == 3 * n && b.curvature.size() == 3 * n && nodesInRange(b.nodes));
  for (std::size_t k = 0; k < n; ++k)
    require(b.nodes[3 * k + 1] != b.nodes[3 * k] && b.nodes[3 * k + 1] != b.nodes[3 * k + 2]);
  require(nonNegative(b.rigidity) && finite(b.curvature));
}

using Reader = void (*)(std::istream&);

Reader chosen() {
  const std::string name = HOOKE_FUZZ_READER;
  const std::pair<const char*, Reader> readers[] = {
      {"vertex", vertex}, {"spring", spring}, {"mass", mass}, {"velocity", velocity},
      {"target", target}, {"anchor", anchor}, {"beam", beam}};
  for (const auto& [known, reader] : readers)
    if (name == known) return reader;
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Reader read = chosen();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    read(in);
  } catch (const hooke::InputError&) {
    // Refused, with a message: what a reader must do with a bad file.
  }
  return 0;
}
