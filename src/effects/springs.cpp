#include "hooke/effects/springs.hpp"

#include "hooke/effects/spring_law.hpp"

namespace hooke {

namespace {

/// One link: its force into both endpoints' residual rows and, when wanted, its four blocks.
/// Rows of ghost endpoints belong to another rank, which evaluates the same link itself.
struct SpringAssembly {
  ConstDofView x;
  DofView r;
  ValuesView values;
  BlockLayout layout;
  LinkNodesView ends;
  ScalarView S, R0;
  LocalOrdinal numOwned;
  double h2;
  bool tangent, projected;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal l) const {
    const LocalOrdinal k = ends(l, 0), j = ends(l, 1);
    double d[3], f[3], B[9];
    for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
    SpringLaw::evaluate(d, S(l), R0(l), f, B, projected);
    if (k < numOwned) {
      for (int a = 0; a < 3; ++a) scatterAdd(r(3 * k + a), -h2 * f[a]);
      if (tangent) {
        layout.addBlock(values, k, layout.diagonal(k), h2, B);
        layout.addBlock(values, k, layout.linkBlock(l, 0), -h2, B);
      }
    }
    if (j < numOwned) {
      for (int a = 0; a < 3; ++a) scatterAdd(r(3 * j + a), h2 * f[a]);
      if (tangent) {
        layout.addBlock(values, j, layout.diagonal(j), h2, B);
        layout.addBlock(values, j, layout.linkBlock(l, 1), -h2, B);
      }
    }
  }
};

}  // namespace

Springs::Springs(const Network& global, const DistributedNetwork& local)
    : ends_(local.linkNodes()),
      stiffness_(local.localLinkValues(global.stiffness, "hooke::stiffness")),
      restLength_(local.localLinkValues(global.restLength, "hooke::restLength")),
      numOwned_(local.numOwnedNodes()) {}

void Springs::assemble(const AssemblyTargets& t) const {
  const SpringAssembly kernel{t.positions, t.residual,       t.values,          t.layout,
                              ends_,       stiffness_,       restLength_,       numOwned_,
                              t.h2,        t.wantsTangent(), t.projectedTangent};
  Kokkos::parallel_for("hooke::Springs::assemble",
                       Kokkos::RangePolicy<ExecutionSpace>(0, ends_.extent(0)), kernel);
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
