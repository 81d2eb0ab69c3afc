#pragma once
// Readers for IBAMR's plain-text network files, so networks built for IBAMR run in Hooke unchanged.
//
// Formats (N nodes, L links, M records; node indices are 0-based):
//   .vertex      first line N, then N lines "x y z"; a line "x y" means z = 0.
//   .spring      first line M, then M lines "i j stiffness rest_length"; further columns (IBAMR's
//                force-function index and parameters) are ignored.
//   masses       first line N, then one mass per line.
//   velocities   first line N, then N lines "vx vy vz".
//   .anchor      first line M, then M lines each holding one node index alone.
//   point loads  first line M, then M lines "i fx fy fz".
//   .target      first line M, then M lines "i kappa [eta]"; eta defaults to 0.
//   link values  first line L, then one value per line (e.g. each link's dashpot damping).
// In every file '#' starts a comment that runs to the end of the line, blank and comment-only
// lines are skipped, and tokens are separated by blanks or tabs. The first data line must hold the
// count alone, and exactly that many data lines must follow.
//
// Every problem throws hooke::InputError naming the file, the 1-based physical line and the
// offending text. The stream overloads take the name to report; the path overloads report the path.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace hooke::io {

/// x y z of vertex k at 3k, 3k+1, 3k+2.
std::vector<double> readVertices(std::istream& in, const std::string& name);
std::vector<double> readVertexFile(const std::string& path);

struct SpringData {
  /// Spring s joins nodes[2s] and nodes[2s+1].
  std::vector<std::int64_t> nodes;
  std::vector<double> stiffness;
  std::vector<double> restLength;
  /// Springs that repeat a node pair (allowed, as in IBAMR: both act), one message each.
  std::vector<std::string> warnings;
};

/// Indices must lie in [0, numNodes) and differ; stiffness and rest length must be >= 0.
SpringData readSprings(std::istream& in, const std::string& name, std::int64_t numNodes);
SpringData readSpringFile(const std::string& path, std::int64_t numNodes);

/// One mass per node, each > 0; the count must equal numNodes.
std::vector<double> readMasses(std::istream& in, const std::string& name, std::int64_t numNodes);
std::vector<double> readMassFile(const std::string& path, std::int64_t numNodes);

/// vx vy vz of node k at 3k, 3k+1, 3k+2; the count must equal numNodes.
std::vector<double> readVelocities(std::istream& in, const std::string& name,
                                   std::int64_t numNodes);
std::vector<double> readVelocityFile(const std::string& path, std::int64_t numNodes);

/// Pinned nodes, in file order. Indices must lie in [0, numNodes); a node listed twice is allowed
/// (pinning is idempotent) and stays listed twice.
std::vector<std::int64_t> readAnchors(std::istream& in, const std::string& name,
                                      std::int64_t numNodes);
std::vector<std::int64_t> readAnchorFile(const std::string& path, std::int64_t numNodes);

struct PointLoadData {
  /// Load l acts on node nodes[l] ...
  std::vector<std::int64_t> nodes;
  /// ... with force forces[3l], forces[3l+1], forces[3l+2].
  std::vector<double> forces;
};

/// Indices must lie in [0, numNodes) and forces be finite; several loads on one node are allowed
/// (they add).
PointLoadData readPointLoads(std::istream& in, const std::string& name, std::int64_t numNodes);
PointLoadData readPointLoadFile(const std::string& path, std::int64_t numNodes);

struct TargetData {
  /// Node nodes[t] is tethered to its target point with stiffness[t] and damping[t].
  std::vector<std::int64_t> nodes;
  std::vector<double> stiffness;
  std::vector<double> damping;
};

/// Indices must lie in [0, numNodes), each node at most once (a repeat names both lines);
/// stiffness (kappa) and damping (eta, 0 when absent) must be >= 0.
TargetData readTargets(std::istream& in, const std::string& name, std::int64_t numNodes);
TargetData readTargetFile(const std::string& path, std::int64_t numNodes);

/// One value per link, each >= 0; the count must equal numLinks. `what` names the quantity in
/// messages (e.g. "damping" gives "damping is negative", "the number of damping values").
std::vector<double> readLinkValues(std::istream& in, const std::string& name, std::int64_t numLinks,
                                   const char* what);
std::vector<double> readLinkValueFile(const std::string& path, std::int64_t numLinks,
                                      const char* what);

}  // namespace hooke::io
