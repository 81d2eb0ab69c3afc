#include "hooke/effects/dashpots.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

namespace hooke {

namespace {

/// One owned node: the forces and blocks of the dashpots on all its links, gathered as the
/// springs gather theirs (see springs.cpp: one thread a row, rows in column order). Seen from
/// either end, d, e and w change sign together, so the block G is the same from both.
template <bool kTangent>
struct DashpotAssembly {
  ConstDofView x, y;
  DofView r;
  ScalarView magnitude;  ///< empty unless the convergence test asks
  ValuesView values;
  BlockLayout layout;
  OrdinalView start, other;
  ScalarView D;  ///< per incidence entry
  double c, h2;
  bool exact, projected;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal k) const {
    double force[3] = {0, 0, 0}, diagonal[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}, size = 0;
    for (LocalOrdinal i = start(k); i < start(k + 1); ++i) {
      const LocalOrdinal j = other(i);
      double d[3], w[3];
      for (int a = 0; a < 3; ++a) {
        d[a] = x(3 * j + a) - x(3 * k + a);
        w[a] = c * (d[a] - (y(3 * j + a) - y(3 * k + a)));  // U_j - U_k
      }
      const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (R == 0.0) continue;  // no direction, no dashpot force
      const double inverse = 1.0 / R;
      double e[3], v[3];
      for (int a = 0; a < 3; ++a) e[a] = d[a] * inverse;
      const double s = w[0] * e[0] + w[1] * e[1] + w[2] * e[2];
      for (int a = 0; a < 3; ++a) v[a] = w[a] - s * e[a];  // (I - P) w
      const double Dl = D(i);
      for (int a = 0; a < 3; ++a) force[a] += Dl * s * e[a];
      size += Kokkos::Experimental::fabs(Dl * s);
      if constexpr (kTangent) {
        double G[9];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const double unsymmetric = exact ? e[a] * v[b] : 0.5 * (e[a] * v[b] + v[a] * e[b]);
            const double rotation = projected && s < 0 ? 0.0 : s * ((a == b) - e[a] * e[b]);
            G[3 * a + b] = Dl * (c * e[a] * e[b] + (rotation + unsymmetric) * inverse);
          }
        for (int a = 0; a < 9; ++a) diagonal[a] += G[a];
        layout.addOwnBlock(values, k, layout.endBlock(i), -h2, G);
      }
    }
    for (int a = 0; a < 3; ++a) r(3 * k + a) -= h2 * force[a];
    if (magnitude.extent(0) > 0) magnitude(k) += h2 * size;
    if constexpr (kTangent) layout.addOwnBlock(values, k, layout.diagonal(k), h2, diagonal);
  }
};

}  // namespace

EffectRegistration Dashpots::registration() {
  return {"Dashpots", "Linear dampers along every link: F_k = D ((U_j - U_k) . e) e",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Dashpots"));
            const auto nonNegative = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
            nonNegative->setMin(0.0);
            valid->set("Damping", 0.0, "D of every link, unless a File gives one per link",
                       nonNegative);
            valid->set("File", "",
                       "Per-link damping: first line M (the number of links), then one D a "
                       "line, relative to the scene's folder",
                       Teuchos::rcp(new Teuchos::FileNameValidator(false)));
            Teuchos::setStringToIntegralParameter<int>(
                "Tangent", "Symmetrized",
                "Symmetrized: (G + G^T)/2, CG stays valid and Newton converges linearly to the "
                "exact root; Exact: G, quadratic, needs GMRES",
                Teuchos::tuple<std::string>("Symmetrized", "Exact"), valid.get());
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<Dashpots>(c); }};
}

Dashpots::Dashpots(const EffectContext& context)
    : incidence_(context.local.incidence()),
      numOwned_(context.local.numOwnedNodes()),
      exact_(context.params.get<std::string>("Tangent") == "Exact") {
  const auto file = effectFile(context, "File");
  const auto numLinks = context.global.numLinks();
  std::vector<double> perLink(numLinks, context.params.get<double>("Damping"));
  if (!file.empty())
    readOnRoot(
        context, [&] { perLink = io::readLinkValueFile(file, numLinks, "damping"); }, perLink);
  if (numLinks == 0) throw InputError(context.origin + ": the network has no links to damp");
  damping_ = context.local.incidenceValues(perLink, "hooke::Dashpots::damping");
}

void Dashpots::assemble(const AssemblyTargets& t) const {
  const auto policy = Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_);
  const auto& in = incidence_;
  if (t.wantsTangent()) {
    const DashpotAssembly<true> kernel{t.positions,       t.velocityOrigin, t.residual, t.magnitude,
                                       t.values,          t.layout,         in.start,   in.other,
                                       damping_,          t.velocityScale,  t.h2,       exact_,
                                       t.projectedTangent};
    Kokkos::parallel_for("hooke::Dashpots::assemble", policy, kernel);
  } else {
    const DashpotAssembly<false> kernel{
        t.positions, t.velocityOrigin, t.residual,      t.magnitude, t.values, t.layout, in.start,
        in.other,    damping_,         t.velocityScale, t.h2,        exact_,   false};
    Kokkos::parallel_for("hooke::Dashpots::residual", policy, kernel);
  }
}

}  // namespace hooke
