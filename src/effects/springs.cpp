#include "hooke/effects/springs.hpp"

#include "hooke/effects/spring_law.hpp"

namespace hooke {

namespace {

/// One owned node: the forces and blocks of all its links, gathered. Each link is evaluated
/// once from each end; that costs a second square root and saves what dominates, the memory:
/// a node's rows are written by one thread (no atomics) and in column order (streaming, where
/// a loop over links scatters into rows far apart; with one division a link, measured 3.7x
/// faster on a 30^3 lattice). Everything per link end (far node, block offset, stiffness, rest
/// length) is stored in incidence order and read in sequence, not looked up by link.
template <bool kTangent, bool kMagnitude = false>
struct SpringAssembly {
  ConstDofView x;
  DofView r;
  ScalarView magnitude;
  ValuesView values;
  BlockLayout layout;
  OrdinalView start, other;
  ScalarView S, R0;  ///< per incidence entry
  double h2;
  bool projected, overwrite;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal k) const {
    double force[3] = {0, 0, 0}, diagonal[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}, size = 0;
    for (LocalOrdinal i = start(k); i < start(k + 1); ++i) {
      const LocalOrdinal j = other(i);
      double d[3], f[3];
      for (int a = 0; a < 3; ++a) d[a] = x(3 * j + a) - x(3 * k + a);
      if constexpr (kTangent) {
        double B[9];
        SpringLaw::evaluate(d, S(i), R0(i), f, B, projected);
        for (int a = 0; a < 9; ++a) diagonal[a] += B[a];
        // Overwriting, the first link to a neighbour writes the block (links to the same
        // neighbour are adjacent in the incidence) and the others add to it.
        if (overwrite && (i == start(k) || other(i - 1) != j))
          layout.setBlock(values, k, layout.endBlock(i), -h2, B);
        else
          layout.addOwnBlock(values, k, layout.endBlock(i), -h2, B);
      } else {
        SpringLaw::force(d, S(i), R0(i), f);
      }
      for (int a = 0; a < 3; ++a) force[a] += f[a];
      if constexpr (kMagnitude)
        size += Kokkos::Experimental::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    }
    for (int a = 0; a < 3; ++a) r(3 * k + a) -= h2 * force[a];
    if constexpr (kMagnitude) magnitude(k) += h2 * size;
    if constexpr (kTangent) {
      if (overwrite)
        layout.setBlock(values, k, layout.diagonal(k), h2, diagonal);
      else
        layout.addOwnBlock(values, k, layout.diagonal(k), h2, diagonal);
    }
  }
};

}  // namespace

Springs::Springs(const Network& global, const DistributedNetwork& local)
    : incidence_(local.incidence()),
      stiffness_(local.incidenceValues(global.stiffness, "hooke::stiffness")),
      restLength_(local.incidenceValues(global.restLength, "hooke::restLength")),
      numOwned_(local.numOwnedNodes()) {}

void Springs::assemble(const AssemblyTargets& t) const {
  const auto policy = Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_);
  if (t.wantsTangent()) {
    const SpringAssembly<true> kernel{
        t.positions,      t.residual, t.magnitude, t.values, t.layout,           incidence_.start,
        incidence_.other, stiffness_, restLength_, t.h2,     t.projectedTangent, t.overwrite};
    Kokkos::parallel_for("hooke::Springs::assemble", policy, kernel);
  } else if (t.magnitude.extent(0) > 0) {
    const SpringAssembly<false, true> kernel{
        t.positions,      t.residual, t.magnitude, t.values, t.layout, incidence_.start,
        incidence_.other, stiffness_, restLength_, t.h2,     false,    false};
    Kokkos::parallel_for("hooke::Springs::magnitude", policy, kernel);
  } else {
    const SpringAssembly<false> kernel{
        t.positions,      t.residual, t.magnitude, t.values, t.layout, incidence_.start,
        incidence_.other, stiffness_, restLength_, t.h2,     false,    false};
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

}  // namespace hooke
