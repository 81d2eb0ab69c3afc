#include "hooke/effects/dashpots.hpp"

#include "hooke/core/error.hpp"
#include "hooke/effects/link_gather.hpp"
#include "hooke/io/block_files.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>

namespace hooke {

namespace {

/// A link's dashpot, seen from its end at k. Seen from either end, d, e and w change sign
/// together, so the block G is the same from both.
struct DashpotEnd {
  ConstDofView x, y;
  ScalarView D;  ///< per incidence entry
  double c;
  bool exact, projected;

  template <bool kTangent, bool kMagnitude>
  KOKKOS_INLINE_FUNCTION void evaluate(LocalOrdinal k, LocalOrdinal i, LocalOrdinal j, double f[3],
                                       double G[9], double& size) const {
    double d[3], w[3];
    for (int a = 0; a < 3; ++a) {
      d[a] = x(3 * j + a) - x(3 * k + a);
      w[a] = c * (d[a] - (y(3 * j + a) - y(3 * k + a)));  // U_j - U_k
    }
    const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (R == 0.0) {  // no direction, no dashpot force
      for (int a = 0; a < 3; ++a) f[a] = 0.0;
      if constexpr (kTangent)
        for (int a = 0; a < 9; ++a) G[a] = 0.0;
      return;
    }
    const double inverse = 1.0 / R;
    double e[3], v[3];
    for (int a = 0; a < 3; ++a) e[a] = d[a] * inverse;
    const double s = w[0] * e[0] + w[1] * e[1] + w[2] * e[2];
    for (int a = 0; a < 3; ++a) v[a] = w[a] - s * e[a];  // (I - P) w
    const double Dl = D(i);
    for (int a = 0; a < 3; ++a) f[a] = Dl * s * e[a];
    if constexpr (kMagnitude) size = Kokkos::Experimental::fabs(Dl * s);
    if constexpr (kTangent)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double unsymmetric = exact ? e[a] * v[b] : 0.5 * (e[a] * v[b] + v[a] * e[b]);
          const double rotation = projected && s < 0 ? 0.0 : s * ((a == b) - e[a] * e[b]);
          G[3 * a + b] = Dl * (c * e[a] * e[b] + (rotation + unsymmetric) * inverse);
        }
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
  const auto numLinks = context.network.numLinks;
  if (numLinks == 0) throw InputError(context.origin + ": the network has no links to damp");
  std::vector<double> perLink(context.local.numLocalLinks(), context.params.get<double>("Damping"));
  // Rank 0 reads the file a chunk at a time and sends each rank its local links' values alone.
  if (!file.empty())
    perLink = io::readLinkDamping(file, context.local.globalLinks(), numLinks, *context.comm);
  damping_ = context.local.incidenceValues(perLink, "hooke::Dashpots::damping");
}

void Dashpots::assemble(const AssemblyTargets& t) const {
  const DashpotEnd law{t.positions,     t.velocityOrigin, damping_,
                       t.velocityScale, exact_,           t.projectedTangent};
  gatherLinks("hooke::Dashpots", law, incidence_, numOwned_, t);
}

}  // namespace hooke
