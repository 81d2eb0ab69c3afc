#pragma once
// Readers for IBAMR's plain-text network files, so networks built for IBAMR run in Hooke unchanged.
//
// IBAMR's formats, read by IBAMR's rules (IBStandardInitializer; N nodes, M records, node indices
// 0-based):
//   .vertex      first line N, then N lines "x y z"; a line "x y" means z = 0.
//   .spring      first line M, then M lines "i j stiffness rest_length [fcn [params]]"; the
//                linear law is used whatever the force-function index fcn (a warning when not
//                0). A spring from a node to itself exerts no force and a repeated node pair
//                keeps its first spring: both are left out, with a warning.
//   .anchor      first line M, then M lines each starting with one node index.
//   .target      first line M, then M lines "i kappa [eta]"; eta defaults to 0. A node's second
//                target is skipped with a warning.
//   .beam        first line M, then M lines "prev curr next rigidity [cx cy [cz]]": the bending
//                energy rigidity/2 |X_prev - 2 X_curr + X_next - c|^2, c = 0 when absent (a 2-D
//                file's two components: cz = 0).
//   .mass        first line M, then M lines "i mass kappa": node i's massive point (IBAMR's
//                PenaltyIBMethod), a mass tied to it by a spring of stiffness kappa. A node listed
//                again takes the later line, as in IBAMR, with a warning.
// In these, values beyond those listed and lines beyond the M records are ignored, as IBAMR
// ignores them, with a warning.
//
// Hooke's own formats (L links), where every line must be as described and the count exact:
//   masses       first line N, then one mass per line (not IBAMR's .mass, "i mass kappa").
//   velocities   first line N, then N lines "vx vy vz".
//   point loads  first line M, then M lines "i fx fy fz".
//   link values  first line L, then one value per line (e.g. each link's dashpot damping).
//
// In every file '#', '!' and '%' start a comment that runs to the end of the line, blank and
// comment-only lines are skipped, and tokens are separated by blanks or tabs. The first data
// line starts with the count; what follows it there is ignored (IBAMR's "48 vertices").
//
// Every problem throws hooke::InputError naming the file, the 1-based physical line and the
// offending text. The stream overloads take the name to report; the path overloads report the path.

#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace hooke::io {

/// Where readers put what a file holds that is legal but often a mistake, or that Hooke reads
/// differently from IBAMR: one message a line, "file:line: what". Null: not wanted.
using Warnings = std::vector<std::string>;
/// Of each kind of warning a file gives, the first this many are shown and the others counted.
inline constexpr int kWarningsShown = 3;

/// x y z of vertex k at 3k, 3k+1, 3k+2.
std::vector<double> readVertices(std::istream& in, const std::string& name,
                                 Warnings* warnings = nullptr);
std::vector<double> readVertexFile(const std::string& path, Warnings* warnings = nullptr);

struct SpringData {
  /// Spring s joins nodes[2s] and nodes[2s+1].
  std::vector<std::int64_t> nodes;
  std::vector<double> stiffness;
  std::vector<double> restLength;
};

/// Indices must lie in [0, numNodes); stiffness and rest length must be >= 0. The springs kept
/// join distinct nodes, each pair once.
SpringData readSprings(std::istream& in, const std::string& name, std::int64_t numNodes,
                       Warnings* warnings = nullptr);
SpringData readSpringFile(const std::string& path, std::int64_t numNodes,
                          Warnings* warnings = nullptr);

/// Rank 0's half of reading a file in pieces (io/block_files.hpp): the records in file order, a
/// chunk at a time, by the rules of readVertices, readSprings, readMasses, readVelocities,
/// readAnchors, readPointLoads, readTargets, readBeams and readLinkValues, except that repeated
/// springs and targets are the caller's to find and report (finish()). Throws InputError as they
/// do.
class RecordReader {
 public:
  enum class Kind {
    Vertices,
    Springs,
    Masses,
    Velocities,
    Anchors,
    PointLoads,
    Targets,
    Beams,
    Damping,  ///< readLinkValues's, of "damping"
    MassivePoints
  };
  /// Opens `path` and reads its count; numNodes bounds a record's node indices and is the count
  /// a mass or velocity file must give (a damping file's: the number of links).
  RecordReader(const std::string& path, Kind kind, std::int64_t numNodes, Warnings* warnings);
  ~RecordReader();
  std::int64_t count() const;
  /// Values a record: 3 a vertex (x y z) or a velocity (vx vy vz), 1 a mass, 5 a spring
  /// (i j stiffness rest_length line: the 1-based line it is on; i == j for a spring from a node
  /// to itself, which is to be left out), 1 an anchor (i), 4 a point load (i fx fy fz) or a
  /// target (i kappa eta line), 7 a beam (prev curr next rigidity cx cy cz), 1 a link's
  /// damping, 4 a massive point (i mass kappa line). Indices and lines are exact as doubles below
  /// 2^53.
  int width() const;
  /// The next n records' values, width() a record.
  void read(std::int64_t n, double* values);

  /// Of a repeated spring, target or massive point: its record, its nodes as written (j: a
  /// spring's other node), and the lines of it and of the first record with the same nodes (of a
  /// massive point, which replaces the one before it: of the last).
  struct Repeat {
    std::int64_t record, i, j;
    long line, firstLine;
  };
  /// After the last record: the lines beyond the records, and the warnings, in line order (the
  /// first few repeats, by line, among them) then the counts of those held back.
  void finish(const std::vector<Repeat>& first = {}, std::int64_t repeats = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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
                                      std::int64_t numNodes, Warnings* warnings = nullptr);

struct PointLoadData {
  /// Load l acts on node nodes[l] ...
  std::vector<std::int64_t> nodes;
  /// ... with force forces[3l], forces[3l+1], forces[3l+2].
  std::vector<double> forces;
};

/// Indices must lie in [0, numNodes) and forces be finite; several loads on one node are allowed
/// (they add).
PointLoadData readPointLoads(std::istream& in, const std::string& name, std::int64_t numNodes);

struct TargetData {
  /// Node nodes[t] is tethered to its target point with stiffness[t] and damping[t].
  std::vector<std::int64_t> nodes;
  std::vector<double> stiffness;
  std::vector<double> damping;
};

/// Indices must lie in [0, numNodes); a node's first target is kept (a repeat is a warning that
/// names both lines); stiffness (kappa) and damping (eta, 0 when absent) must be >= 0.
TargetData readTargets(std::istream& in, const std::string& name, std::int64_t numNodes,
                       Warnings* warnings = nullptr);

/// One value per link, each >= 0; the count must equal numLinks. `what` names the quantity in
/// messages (e.g. "damping" gives "damping is negative", "the number of damping values").
struct BeamData {
  /// Beam b bends at nodes[3b + 1] between nodes[3b] and nodes[3b + 2].
  std::vector<std::int64_t> nodes;
  std::vector<double> rigidity;
  /// Its curvature (the rest value of X_prev - 2 X_curr + X_next) at 3b, 3b+1, 3b+2.
  std::vector<double> curvature;
};

/// Indices must lie in [0, numNodes), the middle one differ from the ends (IBAMR asserts it);
/// rigidity must be >= 0; a curvature has 0, 2 or 3 components.
BeamData readBeams(std::istream& in, const std::string& name, std::int64_t numNodes,
                   Warnings* warnings = nullptr);

struct MassivePointData {
  /// Node nodes[p] carries a massive point of mass mass[p] on a spring of stiffness[p].
  std::vector<std::int64_t> nodes;
  std::vector<double> mass;
  std::vector<double> stiffness;
};

/// Indices must lie in [0, numNodes), each node once (a repeat replaces the earlier line);
/// mass and stiffness must be >= 0.
MassivePointData readMassivePoints(std::istream& in, const std::string& name, std::int64_t numNodes,
                                   Warnings* warnings = nullptr);
MassivePointData readMassivePointFile(const std::string& path, std::int64_t numNodes,
                                      Warnings* warnings = nullptr);

std::vector<double> readLinkValues(std::istream& in, const std::string& name, std::int64_t numLinks,
                                   const char* what);

/// "file: Z of N springs have zero stiffness and exert no force (IBAMR warns of it too)" and
/// `remedy` (`records` "springs", `what` "stiffness"), or "" when no value is 0. IBAMR warns
/// too, once a file: it is mostly a forgotten uniform value (IBAMR's ex3 files hold 0s and its
/// input file gives the value).
std::string zeroValuesWarning(const std::string& file, const std::vector<double>& values,
                              const std::string& records, const std::string& what,
                              const std::string& remedy);
/// The same, of `zero` values 0 among `count`.
std::string zeroValuesWarning(const std::string& file, std::int64_t zero, std::int64_t count,
                              const std::string& records, const std::string& what,
                              const std::string& remedy);

}  // namespace hooke::io
