#include "hooke/effects/gravity.hpp"

#include <cmath>

#include <Teuchos_StandardParameterEntryValidators.hpp>

namespace hooke {

EffectRegistration Gravity::registration() {
  return {"Gravity", "A uniform acceleration on every node: F = M g",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Gravity"));
            valid->set("Acceleration",
                       Teuchos::Array<double>(Teuchos::tuple<double>(0.0, 0.0, -9.81)),
                       "g, three components",
                       Teuchos::rcp(new Teuchos::ArrayNumberValidator<double>(
                           Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>()))));
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<Gravity>(c); }};
}

Gravity::Gravity(const EffectContext& context)
    : masses_(toDevice<ScalarView>(context.values.masses, "hooke::Gravity::masses")) {
  const auto g = threeVector(context, "Acceleration");
  for (int a = 0; a < 3; ++a) g_[a] = g[a];
}

void Gravity::assemble(const AssemblyTargets& t) const {
  const auto M = masses_;
  const auto r = t.residual;
  const auto size = t.magnitude;
  const double h2 = t.h2, gx = g_[0], gy = g_[1], gz = g_[2];
  const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
  Kokkos::parallel_for(
      "hooke::Gravity::assemble", Kokkos::RangePolicy<ExecutionSpace>(0, M.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal k) {
        r(3 * k) -= h2 * M(k) * gx;
        r(3 * k + 1) -= h2 * M(k) * gy;
        r(3 * k + 2) -= h2 * M(k) * gz;
        if (size.extent(0) > 0) size(k) += h2 * M(k) * g;
      });
}

double Gravity::energy(const ConstDofView& x, double) const {
  const auto M = masses_;
  const double gx = g_[0], gy = g_[1], gz = g_[2];
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::Gravity::energy", Kokkos::RangePolicy<ExecutionSpace>(0, M.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal k, double& sum) {
        sum -= M(k) * (gx * x(3 * k) + gy * x(3 * k + 1) + gz * x(3 * k + 2));
      },
      total);
  return total;
}

}  // namespace hooke
