#include "hooke/effects/target_points.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/io/block_files.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <array>
#include <unordered_map>
#include <utility>

namespace hooke {

namespace {

/// The targets of a rank's nodes, each node's first (IBAMR skips a node's second target in one
/// file, and a target the effect's File and a structure's Target File both give is kept once),
/// in file order, the files in order.
struct FileTargets {
  std::vector<std::int64_t> nodes;  ///< global indices
  std::vector<double> stiffness, damping;
  std::vector<std::int64_t> records;  ///< each one's record in its file
  std::vector<std::int64_t> skipped;  ///< the records of the rank's targets skipped
};

/// Collective: rank 0's warnings of file f's targets skipped for a target an earlier file gave
/// their node: the first few of every rank's `skipped` (record, node, earlier file; by record),
/// and how many others there are.
void warnOfEarlierTargets(const EffectContext& context, const std::vector<NodeFile>& files,
                          std::size_t f, const std::vector<std::int64_t>& skipped) {
  const auto& comm = *context.comm;
  constexpr int kSkip = 3;
  const std::size_t shown = std::min<std::size_t>(skipped.size(), kSkip * io::kWarningsShown);
  std::vector<long long> counts(comm.getSize(), 0);
  counts[0] = static_cast<long long>(shown);
  auto first =
      allToAll(comm, std::vector<std::int64_t>(skipped.begin(), skipped.begin() + shown), counts);
  long long total = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<long long>(skipped.size() / kSkip),
                     Teuchos::outArg(total));
  if (comm.getRank() != 0 || !context.warnings || total == 0) return;
  std::vector<std::array<std::int64_t, kSkip>> byRecord(first.size() / kSkip);
  for (std::size_t s = 0; s < byRecord.size(); ++s)
    std::copy_n(&first[kSkip * s], kSkip, byRecord[s].begin());
  std::sort(byRecord.begin(), byRecord.end());
  const auto& path = files[f].path;
  for (std::size_t s = 0; s < byRecord.size() && s < std::size_t{io::kWarningsShown}; ++s)
    context.warnings->push_back(path + ": node " + std::to_string(byRecord[s][1]) +
                                " has a target in " + files[byRecord[s][2]].path +
                                " already; skipped");
  if (total > io::kWarningsShown)
    context.warnings->push_back(path + ": ... and " + std::to_string(total - io::kWarningsShown) +
                                " more targets of nodes an earlier file gives one; skipped");
}

/// Collective: every rank's targets of its nodes from `files`, with rank 0's warnings.
FileTargets ownedTargets(const EffectContext& context, const std::vector<NodeFile>& files) {
  FileTargets kept;
  // Of each node the rank has a target for: the file and line that gave it.
  std::unordered_map<std::int64_t, std::pair<std::size_t, long>> given;
  for (std::size_t f = 0; f < files.size(); ++f) {
    auto file = ownedRecords(context, files[f], io::RecordReader::Kind::Targets);
    const auto& values = file.values();
    std::vector<io::RecordReader::Repeat> repeats;
    std::vector<std::int64_t> earlier;
    std::unordered_map<std::int64_t, long> laterFile;  // of nodes an earlier file gave a target
    for (std::size_t r = 0; r < file.records().size(); ++r) {
      const double* t = &values[file.width() * r];  // i kappa eta line
      const auto own = static_cast<std::int64_t>(t[0]);
      const std::int64_t node = files[f].firstNode + own, record = file.records()[r];
      const auto line = static_cast<long>(t[3]);
      const auto [first, fresh] = given.emplace(node, std::make_pair(f, line));
      if (fresh) {
        kept.nodes.push_back(node);
        kept.stiffness.push_back(t[1]);
        kept.damping.push_back(t[2]);
        kept.records.push_back(record);
        continue;
      }
      kept.skipped.push_back(record);
      // A node's repeat within one file is the file's warning, as readTargets gives it, even
      // when an earlier file gave the node its target.
      long firstLine = -1;
      if (first->second.first == f)
        firstLine = first->second.second;
      else if (const auto [at, isNew] = laterFile.emplace(node, line); !isNew)
        firstLine = at->second;
      if (firstLine >= 0)
        repeats.push_back({record, own, 0, line, firstLine});
      else
        earlier.insert(earlier.end(),
                       {record, node, static_cast<std::int64_t>(first->second.first)});
    }
    file.finish(repeats);
    warnOfEarlierTargets(context, files, f, earlier);
  }
  return kept;
}

/// Collective: the Target Positions File's position of each of the rank's targets `kept`, from
/// the one target file, whose kept targets it lists in order, one a line.
std::vector<double> targetPositions(const EffectContext& context, const std::string& path,
                                    const FileTargets& kept) {
  const auto& comm = *context.comm;
  const int ranks = comm.getSize();
  // A target's line is its record less the targets skipped before it: every rank is told of
  // every skipped one (a file rarely lists a node twice).
  std::vector<std::int64_t> mine;
  for (int p = 0; p < ranks; ++p) mine.insert(mine.end(), kept.skipped.begin(), kept.skipped.end());
  auto skipped =
      allToAll(comm, std::move(mine),
               std::vector<long long>(ranks, static_cast<long long>(kept.skipped.size())));
  std::sort(skipped.begin(), skipped.end());
  std::vector<std::int64_t> lines(kept.records.size());
  for (std::size_t t = 0; t < lines.size(); ++t)
    lines[t] =
        kept.records[t] -
        (std::lower_bound(skipped.begin(), skipped.end(), kept.records[t]) - skipped.begin());
  long long numKept = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<long long>(lines.size()),
                     Teuchos::outArg(numKept));
  const auto checkCount = [&](std::int64_t count) {
    if (count != numKept)
      throw InputError(path + ": " + std::to_string(count) + " target positions for " +
                       std::to_string(numKept) + " targets");
  };
  return io::readVertexRecords(path, lines, checkCount, comm, context.warnings);
}

}  // namespace

EffectRegistration TargetPoints::registration() {
  return {"Target Points", "Nodes tied to target positions by zero-rest-length springs",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Target Points"));
            const auto file = Teuchos::rcp(new Teuchos::FileNameValidator(false));
            valid->set("File", "",
                       "IBAMR .target file (first line M, then 'i kappa [eta]' a line), "
                       "relative to the scene's folder, numbering the nodes of all structures "
                       "(required unless a structure gives its Target File, or Uniform "
                       "Stiffness or Uniform Damping is given)",
                       file);
            valid->set(
                "Target Positions File", "",
                "Targets in .vertex format, one per line of File in the same order, taken as "
                "written (not scaled or shifted by Length Scale Factor and Position Shift); "
                "default: each node's initial position",
                file);
            const auto number = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
            valid->set("Uniform Stiffness", -1.0,
                       "IBAMR's uniform_target_stiffness: when >= 0, every node of the structure "
                       "is a target point at its initial position with this kappa (File then "
                       "optional, giving eta); negative: the File's targets",
                       number);
            valid->set("Uniform Damping", -1.0,
                       "IBAMR's uniform_target_damping: when >= 0, every node of the structure "
                       "is a target point with this eta (File then optional, giving kappa); "
                       "negative: the File's",
                       number);
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<TargetPoints>(c); }};
}

TargetPoints::TargetPoints(const EffectContext& context) {
  const auto files = nodeFiles(context, "File", "Target File");
  const bool uniform = context.params.get<double>("Uniform Stiffness") >= 0 ||
                       context.params.get<double>("Uniform Damping") >= 0;
  if (files.empty() && !uniform)
    throw InputError(context.origin +
                     "/File: a .target file is required (or a structure's Target File, or Uniform "
                     "Stiffness or Uniform Damping, which make every node a target)");
  const auto positionsFile = effectFile(context, "Target Positions File");
  if (uniform && !positionsFile.empty())
    throw InputError(context.origin +
                     ": Target Positions File lists one position a line of File, but Uniform "
                     "Stiffness or Uniform Damping makes every node a target, at its initial "
                     "position (as IBAMR does); give one or the other");
  if (!positionsFile.empty() && !context.network.structures.empty())
    throw InputError(context.origin +
                     ": Target Positions File is not read in a scene of several structures "
                     "(Scene/Structures), whose targets come from several files: the targets "
                     "are at their nodes' initial positions");
  const FileTargets kept = ownedTargets(context, files);
  const std::vector<double> where =
      positionsFile.empty() ? std::vector<double>() : targetPositions(context, positionsFile, kept);
  // Each target acts once, on its owner, at its initial position unless the positions file says
  // otherwise.
  std::vector<LocalOrdinal> local;
  std::vector<double> targets, kappa, eta;
  const auto& initial = context.values.positions;
  const auto keep = [&](LocalOrdinal k, double stiffness, double damping, const double* at) {
    local.push_back(k);
    kappa.push_back(stiffness);
    eta.push_back(damping);
    targets.insert(targets.end(), at, at + 3);
  };
  if (uniform) {
    // IBAMR's uniform target keys give every node of the structure a target point (readTarget-
    // PointFiles sets them for every vertex), with the files' values where the uniform ones
    // are not given.
    std::unordered_map<std::int64_t, size_t> inFile;
    for (size_t t = 0; t < kept.nodes.size(); ++t) inFile.emplace(kept.nodes[t], t);
    const double uniformKappa = context.params.get<double>("Uniform Stiffness");
    const double uniformEta = context.params.get<double>("Uniform Damping");
    // In the order of the nodes' numbers, as the files' targets are (the sums of energies
    // then do not depend on how a rank orders its nodes).
    const auto& overlap = context.local.overlapNodes();
    std::vector<std::pair<std::int64_t, LocalOrdinal>> owned;
    for (LocalOrdinal k = 0; k < context.local.numOwnedNodes(); ++k)
      if (overlap[k] < context.network.numStructureNodes()) owned.emplace_back(overlap[k], k);
    std::sort(owned.begin(), owned.end());
    for (const auto& [node, k] : owned) {
      const auto it = inFile.find(node);
      const double fileKappa = it == inFile.end() ? 0.0 : kept.stiffness[it->second];
      const double fileEta = it == inFile.end() ? 0.0 : kept.damping[it->second];
      keep(k, uniformKappa >= 0 ? uniformKappa : fileKappa, uniformEta >= 0 ? uniformEta : fileEta,
           &initial[3 * k]);
    }
  } else {
    for (size_t i = 0; i < kept.nodes.size(); ++i) {
      const LocalOrdinal k = context.local.ownedIndex(kept.nodes[i]);
      keep(k, kept.stiffness[i], kept.damping[i], where.empty() ? &initial[3 * k] : &where[3 * i]);
    }
  }
  nodes_ = toDevice<OrdinalView>(local, "hooke::TargetPoints::nodes");
  targets_ = toDevice<DofView>(targets, "hooke::TargetPoints::targets");
  stiffness_ = toDevice<ScalarView>(kappa, "hooke::TargetPoints::kappa");
  damping_ = toDevice<ScalarView>(eta, "hooke::TargetPoints::eta");
}

void TargetPoints::assemble(const AssemblyTargets& t) const {
  const auto nodes = nodes_;
  const auto target = targets_;
  const auto kappa = stiffness_, eta = damping_;
  const auto x = t.positions, y = t.velocityOrigin;
  const auto r = t.residual;
  const auto size = t.magnitude;
  const auto values = t.values;
  const auto layout = t.layout;
  const double h2 = t.h2, c = t.velocityScale;
  const bool tangent = t.wantsTangent();
  Kokkos::parallel_for(
      "hooke::TargetPoints::assemble", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal m) {
        const LocalOrdinal k = nodes(m);
        double spring = 0, damper = 0;  // squared sizes of the two terms
        for (int a = 0; a < 3; ++a) {
          const double u = c * (x(3 * k + a) - y(3 * k + a));
          const double pull = kappa(m) * (target(3 * m + a) - x(3 * k + a));
          r(3 * k + a) -= h2 * (pull - eta(m) * u);
          spring += pull * pull;
          damper += eta(m) * u * eta(m) * u;
        }
        if (size.extent(0) > 0)
          size(k) += h2 * (Kokkos::Experimental::sqrt(spring) + Kokkos::Experimental::sqrt(damper));
        if (tangent) layout.addDiagonal<Writers::Shared>(values, k, h2 * (kappa(m) + eta(m) * c));
      });
}

double TargetPoints::energy(const ConstDofView& x, double) const {
  const auto nodes = nodes_;
  const auto target = targets_;
  const auto kappa = stiffness_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::TargetPoints::energy", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal m, double& sum) {
        for (int a = 0; a < 3; ++a) {
          const double d = x(3 * nodes(m) + a) - target(3 * m + a);
          sum += 0.5 * kappa(m) * d * d;
        }
      },
      total);
  return total;
}

double TargetPoints::dampingPotential(const ConstDofView& x, const ConstDofView& y,
                                      double c) const {
  const auto nodes = nodes_;
  const auto eta = damping_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::TargetPoints::dampingPotential",
      Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal m, double& sum) {
        for (int a = 0; a < 3; ++a) {
          const double d = x(3 * nodes(m) + a) - y(3 * nodes(m) + a);
          sum += 0.5 * c * eta(m) * d * d;
        }
      },
      total);
  return total;
}

}  // namespace hooke
