#include "hooke/effects/springs.hpp"

#include "hooke/effects/spring_law.hpp"

namespace hooke {

namespace {

/// One owned node: the forces and blocks of all its links, gathered. Each link is evaluated
/// once from each end; that costs a second square root and saves what dominates, the memory:
/// a node's rows are written by one thread (no atomics) and in column order (streaming, where
/// a loop over links scatters into rows far apart; with one division a link, measured 3.7x
/// faster on a 30^3 lattice).
template <bool kTangent>
struct SpringAssembly {
  ConstDofView x;
  DofView r;
  ValuesView values;
  BlockLayout layout;
  LinkNodesView ends;
  OrdinalView start, incident;
  ScalarView S, R0;
  double h2;
  bool projected;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal k) const {
    double force[3] = {0, 0, 0}, diagonal[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (LocalOrdinal e = start(k); e < start(k + 1); ++e) {
      const LocalOrdinal l = incident(e) / 2, side = incident(e) % 2;
      const LocalOrdinal j = ends(l, 1 - side);
      double d[3], f[3];
      for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
      if constexpr (kTangent) {
        double B[9];
        SpringLaw::evaluate(d, S(l), R0(l), f, B, projected);
        for (int a = 0; a < 9; ++a) diagonal[a] += B[a];
        layout.addOwnBlock(values, k, layout.linkBlock(l, side), -h2, B);
      } else {
        SpringLaw::force(d, S(l), R0(l), f);
      }
      for (int a = 0; a < 3; ++a) force[a] += f[a];
    }
    for (int a = 0; a < 3; ++a) r(3 * k + a) -= h2 * force[a];
    if constexpr (kTangent) layout.addOwnBlock(values, k, layout.diagonal(k), h2, diagonal);
  }
};

}  // namespace

Springs::Springs(const Network& global, const DistributedNetwork& local)
    : ends_(local.linkNodes()),
      incidence_(local.incidence()),
      stiffness_(local.localLinkValues(global.stiffness, "hooke::stiffness")),
      restLength_(local.localLinkValues(global.restLength, "hooke::restLength")),
      numOwned_(local.numOwnedNodes()) {}

void Springs::assemble(const AssemblyTargets& t) const {
  const auto policy = Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_);
  if (t.wantsTangent()) {
    const SpringAssembly<true> kernel{
        t.positions,       t.residual,         t.values,   t.layout,    ends_,
        incidence_.start,  incidence_.entries, stiffness_, restLength_, t.h2,
        t.projectedTangent};
    Kokkos::parallel_for("hooke::Springs::assemble", policy, kernel);
  } else {
    const SpringAssembly<false> kernel{
        t.positions,        t.residual, t.values,    t.layout, ends_, incidence_.start,
        incidence_.entries, stiffness_, restLength_, t.h2,     false};
    Kokkos::parallel_for("hooke::Springs::residual", policy, kernel);
  }
}

EffectRegistration Springs::registration() {
  return {"Springs",
          "Hookean links (Peskin's note): the links of Spring File or the Generator; they exist "
          "whenever the network has links, and need no sublist",
          [] { return Teuchos::rcp(new Teuchos::ParameterList("Springs")); },
          [](const EffectContext& c) { return std::make_unique<Springs>(c.global, c.local); }};
}

double Springs::energy(const ConstDofView& x, double) const {
  // A cut link lives on two ranks; only the owner of its first endpoint counts it.
  const auto ends = ends_;
  const auto S = stiffness_, R0 = restLength_;
  const LocalOrdinal numOwned = numOwned_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::Springs::energy", Kokkos::RangePolicy<ExecutionSpace>(0, ends.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal l, double& sum) {
        const LocalOrdinal k = ends(l, 0), j = ends(l, 1);
        if (k >= numOwned) return;
        double d[3];
        for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
        sum += SpringLaw::energy(d, S(l), R0(l));
      },
      total);
  return total;
}

}  // namespace hooke
