#include "hooke/effects/point_loads.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>

namespace hooke {

EffectRegistration PointLoads::registration() {
  return {"Point Loads", "Constant external forces on listed nodes, optionally ramped",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Point Loads"));
            valid->set("File", "",
                       "Loads: first line M, then M lines 'i fx fy fz', relative to the "
                       "scene's folder (required)",
                       Teuchos::rcp(new Teuchos::FileNameValidator(false)));
            const auto nonNegative = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
            nonNegative->setMin(0.0);
            valid->set("Ramp Time", 0.0,
                       "Scale the loads by min(t / Ramp Time, 1), t the time at the end of the "
                       "step; 0: full loads from the start",
                       nonNegative);
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<PointLoads>(c); }};
}

PointLoads::PointLoads(const EffectContext& context)
    : rampTime_(context.params.get<double>("Ramp Time")) {
  const auto file = effectFile(context, "File");
  if (file.empty()) throw InputError(context.origin + "/File: a load file is required");
  // Each load reaches the owner of its node alone, where it acts once; several loads on one node
  // arrive in file order.
  auto loads = ownedRecords(context, NodeFile{file, 0, context.network.numNodes},
                            io::RecordReader::Kind::PointLoads);
  loads.finish();
  std::vector<LocalOrdinal> nodes;
  std::vector<double> forces;
  const auto& values = loads.values();
  for (std::size_t r = 0; r < loads.records().size(); ++r) {
    const double* load = &values[loads.width() * r];
    nodes.push_back(context.local.ownedIndex(static_cast<std::int64_t>(load[0])));
    forces.insert(forces.end(), load + 1, load + 4);
  }
  nodes_ = toDevice<OrdinalView>(nodes, "hooke::PointLoads::nodes");
  forces_ = toDevice<DofView>(forces, "hooke::PointLoads::forces");
}

double PointLoads::ramp(double time) const {
  return rampTime_ > 0 ? std::min(time / rampTime_, 1.0) : 1.0;
}

void PointLoads::assemble(const AssemblyTargets& t) const {
  const auto nodes = nodes_;
  const auto f = forces_;
  const auto r = t.residual;
  const auto size = t.magnitude;
  const double scale = t.h2 * ramp(t.time);
  // Several loads may share a node, so the scatter is atomic when threads run.
  Kokkos::parallel_for(
      "hooke::PointLoads::assemble", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i) {
        for (int a = 0; a < 3; ++a) scatterAdd(r(3 * nodes(i) + a), -scale * f(3 * i + a));
        if (size.extent(0) > 0)
          scatterAdd(size(nodes(i)), Kokkos::Experimental::fabs(scale) *
                                         Kokkos::Experimental::sqrt(f(3 * i) * f(3 * i) +
                                                                    f(3 * i + 1) * f(3 * i + 1) +
                                                                    f(3 * i + 2) * f(3 * i + 2)));
      });
}

double PointLoads::energy(const ConstDofView& x, double time) const {
  const auto nodes = nodes_;
  const auto f = forces_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::PointLoads::energy", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) {
        for (int a = 0; a < 3; ++a) sum -= f(3 * i + a) * x(3 * nodes(i) + a);
      },
      total);
  return ramp(time) * total;
}

}  // namespace hooke
