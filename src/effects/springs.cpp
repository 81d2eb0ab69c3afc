#include "hooke/effects/springs.hpp"

#include "hooke/effects/link_gather.hpp"
#include "hooke/effects/spring_law.hpp"

namespace hooke {

namespace {

/// Peskin's link, seen from its end at k.
struct SpringEnd {
  ConstDofView x;
  ScalarView S, R0;  ///< per incidence entry
  bool projected;

  template <bool kTangent, bool kMagnitude>
  KOKKOS_INLINE_FUNCTION void evaluate(LocalOrdinal k, LocalOrdinal i, LocalOrdinal j, double f[3],
                                       double B[9], double& size) const {
    double d[3];
    for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
    if constexpr (kTangent)
      SpringLaw::evaluate(d, S(i), R0(i), f, B, projected);
    else
      SpringLaw::force(d, S(i), R0(i), f);
    if constexpr (kMagnitude)
      size = Kokkos::Experimental::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  }
};

}  // namespace

Springs::Springs(const DistributedNetwork& local, const NetworkValues& values)
    : incidence_(local.incidence()),
      stiffness_(local.incidenceValues(values.stiffness, "hooke::stiffness")),
      restLength_(local.incidenceValues(values.restLength, "hooke::restLength")),
      numOwned_(local.numOwnedNodes()) {}

void Springs::assemble(const AssemblyTargets& t) const {
  const SpringEnd law{t.positions, stiffness_, restLength_, t.projectedTangent};
  gatherLinks("hooke::Springs", law, incidence_, numOwned_, t);
}

EffectRegistration Springs::registration() {
  return {"Springs",
          "Hookean links (Peskin's note): the links of Spring File or the Generator; they exist "
          "whenever the network has links, and need no sublist",
          [] { return Teuchos::rcp(new Teuchos::ParameterList("Springs")); },
          [](const EffectContext& c) { return std::make_unique<Springs>(c.local, c.values); }};
}

double Springs::energy(const ConstDofView& x, double) const {
  // Every link is counted once: by the owner of its first end (the incidence entry of side 0),
  // so a link cut by the partition is not counted on both ranks.
  const auto start = incidence_.start, entries = incidence_.entries, other = incidence_.other;
  const auto S = stiffness_, R0 = restLength_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::Springs::energy", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
      KOKKOS_LAMBDA(const LocalOrdinal k, double& sum) {
        for (LocalOrdinal i = start(k); i < start(k + 1); ++i) {
          if (entries(i) % 2 != 0) continue;
          const LocalOrdinal j = other(i);
          double d[3];
          for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
          sum += SpringLaw::energy(d, S(i), R0(i));
        }
      },
      total);
  return total;
}

Stiffening Springs::stiffening(const ConstDofView& before, const ConstDofView& after) const {
  const auto start = incidence_.start, entries = incidence_.entries, other = incidence_.other;
  const auto R0 = restLength_;
  int worst = 0;
  Kokkos::parallel_reduce(
      "hooke::Springs::stiffening", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
      KOKKOS_LAMBDA(const LocalOrdinal k, int& most) {
        for (LocalOrdinal i = start(k); i < start(k + 1); ++i) {
          // Each link once, from its first end; B = S I at every length where R0 = 0.
          if (entries(i) % 2 != 0 || R0(i) == 0.0) continue;
          const LocalOrdinal j = other(i);
          double turn = 0, squared = 0;
          for (int a = 0; a < 3; ++a) {
            const double now = after(3 * j + a) - after(3 * k + a);
            turn += (before(3 * j + a) - before(3 * k + a)) * now;
            squared += now * now;
          }
          if (!(turn > 0.0)) {
            most = static_cast<int>(Stiffening::Unresolved);
          } else if (4.0 * squared < R0(i) * R0(i) &&
                     most < static_cast<int>(Stiffening::Possible)) {
            most = static_cast<int>(Stiffening::Possible);
          }
        }
      },
      Kokkos::Max<int>(worst));
  return static_cast<Stiffening>(worst);
}

}  // namespace hooke
