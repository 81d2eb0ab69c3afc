#pragma once
// The kernel every link effect runs: one thread per owned node, over the node's link ends
// (DistributedNetwork::Incidence), with the forces and the diagonal block summed in registers
// and the node's rows written once, in column order.
//
// Why gather from the nodes rather than loop over the links: each link is then evaluated once
// from each end, which costs a second square root and saves what dominates, the memory. A
// node's rows are written by one thread (no atomics) and in column order (streaming), where a
// loop over links scatters four blocks into rows far apart; measured 3.7x faster on a 30^3
// lattice. Everything an end needs (far node, block offset, stiffness, damping, ...) is stored
// in incidence order and read in sequence, not looked up by link.
//
// An effect supplies the law of one link end, seen from the owned node k:
//
//   struct Law {
//     template <bool kTangent, bool kMagnitude>
//     KOKKOS_INLINE_FUNCTION void evaluate(LocalOrdinal k, LocalOrdinal i, LocalOrdinal j,
//                                          double f[3], double B[9], double& size) const;
//   };
//
// with i the incidence entry (per-end data is indexed by it) and j the far end (an overlap node).
// It sets f, the force on k; when kTangent, B = df/dX_j (K gets -B at (k, j) and +B at (k, k));
// when kMagnitude, size = |f|, the convergence test's scale. A link that adds nothing sets f
// and B to zero.

#include "hooke/effects/effect.hpp"
#include "hooke/network/distribution.hpp"

#include <string>

namespace hooke {

template <class Law, bool kTangent, bool kMagnitude>
struct LinkGather {
  Law law;
  DofView r;
  ScalarView magnitude;
  ValuesView values;
  BlockLayout layout;
  OrdinalView start, other;
  double h2;
  bool overwrite;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal k) const {
    double force[3] = {0, 0, 0}, diagonal[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}, sizes = 0;
    for (LocalOrdinal i = start(k); i < start(k + 1); ++i) {
      const LocalOrdinal j = other(i);
      double f[3], B[9], size = 0;
      law.template evaluate<kTangent, kMagnitude>(k, i, j, f, B, size);
      for (int a = 0; a < 3; ++a) force[a] += f[a];
      if constexpr (kMagnitude) sizes += size;
      if constexpr (kTangent) {
        for (int a = 0; a < 9; ++a) diagonal[a] += B[a];
        // Overwriting, the first link to a neighbour writes the block (links to the same
        // neighbour are adjacent in the incidence) and the others add to it.
        if (overwrite && (i == start(k) || other(i - 1) != j))
          layout.setBlock(values, k, layout.endBlock(i), -h2, B);
        else
          layout.addBlock<Writers::Single>(values, k, layout.endBlock(i), -h2, B);
      }
    }
    for (int a = 0; a < 3; ++a) r(3 * k + a) -= h2 * force[a];
    if constexpr (kMagnitude) magnitude(k) += h2 * sizes;
    if constexpr (kTangent) {
      if (overwrite)
        layout.setBlock(values, k, layout.diagonal(k), h2, diagonal);
      else
        layout.addBlock<Writers::Single>(values, k, layout.diagonal(k), h2, diagonal);
    }
  }
};

/// Runs `law` over the links of the numOwned owned nodes for what `t` asks: the residual and
/// J, the residual and the sizes, or the residual alone (kernels named `name`::assemble,
/// ::magnitude, ::residual). The step problem asks for sizes only with the residual alone.
template <class Law>
void gatherLinks(const std::string& name, const Law& law,
                 const DistributedNetwork::Incidence& incidence, LocalOrdinal numOwned,
                 const AssemblyTargets& t) {
  const auto policy = Kokkos::RangePolicy<ExecutionSpace>(0, numOwned);
  const auto& in = incidence;
  if (t.wantsTangent()) {
    const LinkGather<Law, true, false> kernel{
        law, t.residual, t.magnitude, t.values, t.layout, in.start, in.other, t.h2, t.overwrite};
    Kokkos::parallel_for(name + "::assemble", policy, kernel);
  } else if (t.magnitude.extent(0) > 0) {
    const LinkGather<Law, false, true> kernel{law,      t.residual, t.magnitude, t.values, t.layout,
                                              in.start, in.other,   t.h2,        false};
    Kokkos::parallel_for(name + "::magnitude", policy, kernel);
  } else {
    const LinkGather<Law, false, false> kernel{
        law, t.residual, t.magnitude, t.values, t.layout, in.start, in.other, t.h2, false};
    Kokkos::parallel_for(name + "::residual", policy, kernel);
  }
}

}  // namespace hooke
