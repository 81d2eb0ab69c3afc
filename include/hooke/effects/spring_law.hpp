#pragma once
// The Hookean law of one link (C. S. Peskin's note): force, 3x3 tangent and energy.
//
// For a link from node k to node j with d = X_j - X_k, R = |d|, e = d / R, T = S (R - R0):
//   force on k:  f = T e                (on j: -f)
//   df/dX_j   =  B = S P + (T / R)(I - P),  P = e e^T   (stretching + rotation; df/dX_k = -B)
//   energy:      S (R - R0)^2 / 2
// so the link adds +B to the K blocks (k,k) and (j,j) and -B to (k,j) and (j,k).
//
// The projected tangent clamps the rotational stiffness T/R at zero (a compressed link then
// adds only S P): J = M + h^2 K stays symmetric positive definite, so CG cannot break down, and
// since the residual is unchanged Newton still converges to the same root, more slowly.
//
// Zero rest length (allowed by IBAMR) is handled without dividing by R: f = S d and B = S I
// exactly. Coincident endpoints with R0 > 0 have no direction; we take +x so the result is
// finite and deterministic, and drop the (then unbounded) rotational term.

#include <Kokkos_Core.hpp>

namespace hooke {

struct SpringLaw {
  /// f[3]: force on the first node; B[9]: the symmetric tangent block, row-major.
  KOKKOS_INLINE_FUNCTION static void evaluate(const double d[3], double S, double R0, double f[3],
                                              double B[9], bool projected = false) {
    if (R0 == 0.0) {
      for (int a = 0; a < 3; ++a) {
        f[a] = S * d[a];
        for (int b = 0; b < 3; ++b) B[3 * a + b] = a == b ? S : 0.0;
      }
      return;
    }
    const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    // One division a link: they, not the memory, bound the residual kernel.
    const double inverse = R > 0.0 ? 1.0 / R : 0.0;
    double e[3] = {1.0, 0.0, 0.0};
    if (R > 0.0)
      for (int a = 0; a < 3; ++a) e[a] = d[a] * inverse;
    double rotation = S * (R - R0) * inverse;
    if (projected && rotation < 0.0) rotation = 0.0;
    const double T = S * (R - R0);
    for (int a = 0; a < 3; ++a) {
      f[a] = T * e[a];
      for (int b = 0; b < 3; ++b)
        B[3 * a + b] = (S - rotation) * e[a] * e[b] + (a == b ? rotation : 0.0);
    }
  }

  /// The force alone, as evaluate() computes it.
  KOKKOS_INLINE_FUNCTION static void force(const double d[3], double S, double R0, double f[3]) {
    if (R0 == 0.0) {
      for (int a = 0; a < 3; ++a) f[a] = S * d[a];
      return;
    }
    const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double inverse = R > 0.0 ? 1.0 / R : 0.0;
    const double T = S * (R - R0);
    if (R > 0.0) {
      for (int a = 0; a < 3; ++a) f[a] = T * (d[a] * inverse);
    } else {
      f[0] = T, f[1] = 0.0, f[2] = 0.0;
    }
  }

  /// The tension T = S (R - R0): positive when stretched (what a frame shows per link).
  KOKKOS_INLINE_FUNCTION static double tension(const double d[3], double S, double R0) {
    const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return S * (R - R0);
  }

  KOKKOS_INLINE_FUNCTION static double energy(const double d[3], double S, double R0) {
    const double R = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return 0.5 * S * (R - R0) * (R - R0);
  }
};

}  // namespace hooke
