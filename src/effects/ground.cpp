#include "hooke/effects/ground.hpp"

#include "hooke/core/error.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <cmath>

namespace hooke {

EffectRegistration Ground::registration() {
  return {"Ground", "A rigid half-space n . x >= c, as a one-sided penalty",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Ground"));
            valid->set("Normal", Teuchos::Array<double>(Teuchos::tuple<double>(0.0, 0.0, 1.0)),
                       "n, pointing out of the ground (normalised by Hooke)",
                       Teuchos::rcp(new Teuchos::ArrayNumberValidator<double>(
                           Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>()))));
            valid->set("Offset", 0.0, "c: the ground is n . x < c",
                       Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>()));
            const auto positive = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
            positive->setMin(std::numeric_limits<double>::min());
            valid->set("Stiffness", 1e4, "k: penalty force per unit penetration (> 0)", positive);
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<Ground>(c); }};
}

Ground::Ground(const EffectContext& context)
    : numOwned_(context.local.numOwnedNodes()),
      offset_(context.params.get<double>("Offset")),
      stiffness_(context.params.get<double>("Stiffness")) {
  auto n = threeVector(context, "Normal");
  // Scaled by its largest component first: the squares of {0, 0, 1e-200} underflow to zero.
  const double largest = std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2])});
  if (!(largest > 0)) throw InputError(context.origin + "/Normal: must not be zero");
  for (auto& c : n) c /= largest;
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int a = 0; a < 3; ++a) n_[a] = n[a] / length;
}

void Ground::assemble(const AssemblyTargets& t) const {
  const auto x = t.positions;
  const auto r = t.residual;
  const auto size = t.magnitude;
  const auto values = t.values;
  const auto layout = t.layout;
  const double h2 = t.h2, c = offset_, k = stiffness_;
  const double n[3] = {n_[0], n_[1], n_[2]};
  const bool tangent = t.wantsTangent();
  Kokkos::parallel_for(
      "hooke::Ground::assemble", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
      KOKKOS_LAMBDA(const LocalOrdinal i) {
        const double p = c - (n[0] * x(3 * i) + n[1] * x(3 * i + 1) + n[2] * x(3 * i + 2));
        if (p <= 0) return;
        for (int a = 0; a < 3; ++a) r(3 * i + a) -= h2 * k * p * n[a];
        if (size.extent(0) > 0) size(i) += h2 * k * p;
        if (tangent) {
          double B[9];
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) B[3 * a + b] = k * n[a] * n[b];
          layout.addBlock<Writers::Single>(values, i, layout.diagonal(i), h2, B);
        }
      });
}

double Ground::energy(const ConstDofView& x, double) const {
  const double c = offset_, k = stiffness_;
  const double n[3] = {n_[0], n_[1], n_[2]};
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::Ground::energy", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) {
        const double p = c - (n[0] * x(3 * i) + n[1] * x(3 * i + 1) + n[2] * x(3 * i + 2));
        if (p > 0) sum += 0.5 * k * p * p;
      },
      total);
  return total;
}

}  // namespace hooke
