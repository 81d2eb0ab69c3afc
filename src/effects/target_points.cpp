#include "hooke/effects/target_points.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <map>

namespace hooke {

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
  io::TargetData data;
  readOnRoot(
      context,
      [&] {
        // As IBAMR skips a node's second target in one file, a target the effect's File and
        // a structure's Target File both give is kept once, the first.
        std::map<std::int64_t, std::string> seen;
        for (const auto& file : files) {
          const auto some = io::readTargetFile(file.path, file.numNodes, context.warnings);
          for (size_t t = 0; t < some.nodes.size(); ++t) {
            const std::int64_t node = file.firstNode + some.nodes[t];
            if (const auto [first, added] = seen.emplace(node, file.path); !added) {
              if (context.warnings)
                context.warnings->push_back(file.path + ": node " + std::to_string(node) +
                                            " has a target in " + first->second +
                                            " already; skipped");
              continue;
            }
            data.nodes.push_back(node);
            data.stiffness.push_back(some.stiffness[t]);
            data.damping.push_back(some.damping[t]);
          }
        }
      },
      data.nodes, data.stiffness, data.damping);
  std::vector<double> where;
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
  if (!positionsFile.empty()) {
    readOnRoot(
        context, [&] { where = io::readVertexFile(positionsFile, context.warnings); }, where);
    if (where.size() != 3 * data.nodes.size())
      throw InputError(positionsFile + ": " + std::to_string(where.size() / 3) +
                       " target positions for " + std::to_string(data.nodes.size()) + " targets");
  }
  // Keep the targets of owned nodes: each acts once, on its owner, at its initial position
  // unless the positions file says otherwise.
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
    std::map<std::int64_t, size_t> inFile;
    for (size_t t = 0; t < data.nodes.size(); ++t) inFile.emplace(data.nodes[t], t);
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
      const double fileKappa = it == inFile.end() ? 0.0 : data.stiffness[it->second];
      const double fileEta = it == inFile.end() ? 0.0 : data.damping[it->second];
      keep(k, uniformKappa >= 0 ? uniformKappa : fileKappa, uniformEta >= 0 ? uniformEta : fileEta,
           &initial[3 * k]);
    }
  } else {
    for (size_t i = 0; i < data.nodes.size(); ++i) {
      const LocalOrdinal k = context.local.ownedIndex(data.nodes[i]);
      if (k >= 0)
        keep(k, data.stiffness[i], data.damping[i],
             where.empty() ? &initial[3 * k] : &where[3 * i]);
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
