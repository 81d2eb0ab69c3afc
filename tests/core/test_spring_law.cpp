// The law of one link against central finite differences of its force and energy.

#include "hooke/effects/spring_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using hooke::SpringLaw;

/// max |B - dF/dd| / max |B|, with dF/dd by central differences of the force on node k.
double tangentError(const double d0[3], double S, double R0) {
  double f[3], B[9];
  SpringLaw::evaluate(d0, S, R0, f, B);
  const double h = 1e-6 * std::sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
  double worst = 0, scale = 0;
  for (int b = 0; b < 3; ++b) {
    double dp[3] = {d0[0], d0[1], d0[2]}, dm[3] = {d0[0], d0[1], d0[2]};
    dp[b] += h;
    dm[b] -= h;
    double fp[3], fm[3], unused[9];
    SpringLaw::evaluate(dp, S, R0, fp, unused);
    SpringLaw::evaluate(dm, S, R0, fm, unused);
    for (int a = 0; a < 3; ++a) {
      worst = std::max(worst, std::abs((fp[a] - fm[a]) / (2 * h) - B[3 * a + b]));
      scale = std::max(scale, std::abs(B[3 * a + b]));
    }
  }
  return worst / scale;
}

TEST(SpringLaw, TangentMatchesFiniteDifferencesStretchedAndCompressed) {
  const double d[3] = {0.3, -0.7, 0.45};
  EXPECT_LT(tangentError(d, 120.0, 0.5), 1e-8);  // stretched: T > 0
  EXPECT_LT(tangentError(d, 120.0, 1.6), 1e-8);  // compressed: T < 0, negative rotation term
  EXPECT_LT(tangentError(d, 120.0, 0.0), 1e-8);  // zero rest length
}

TEST(SpringLaw, ForceIsMinusEnergyGradientOnFirstNode) {
  // E depends on d = X_j - X_k, so dE/dX_k = -dE/dd and the force on k is +dE/dd.
  const double d[3] = {0.3, -0.7, 0.45}, S = 80, R0 = 1.2, h = 1e-7;
  double f[3], B[9];
  SpringLaw::evaluate(d, S, R0, f, B);
  for (int a = 0; a < 3; ++a) {
    double dp[3] = {d[0], d[1], d[2]}, dm[3] = {d[0], d[1], d[2]};
    dp[a] += h;
    dm[a] -= h;
    const double dEdd = (SpringLaw::energy(dp, S, R0) - SpringLaw::energy(dm, S, R0)) / (2 * h);
    EXPECT_NEAR(f[a], dEdd, 1e-6 * std::abs(f[a]) + 1e-12);
  }
}

TEST(SpringLaw, ZeroRestLengthIsExactlyLinear) {
  const double d[3] = {1e-12, -3e-13, 0}, S = 7;
  double f[3], B[9];
  SpringLaw::evaluate(d, S, 0.0, f, B);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(f[a], S * d[a]);
    for (int b = 0; b < 3; ++b) EXPECT_EQ(B[3 * a + b], a == b ? S : 0.0);
  }
}

TEST(SpringLaw, CoincidentEndpointsStayFinite) {
  const double d[3] = {0, 0, 0};
  double f[3], B[9];
  SpringLaw::evaluate(d, 5.0, 1.0, f, B);
  EXPECT_EQ(f[0], -5.0);  // pushes apart along the documented +x direction
  EXPECT_EQ(f[1], 0.0);
  for (double b : B) EXPECT_TRUE(std::isfinite(b));
}

}  // namespace

namespace {

TEST(SpringLaw, ProjectedTangentDropsOnlyANegativeRotationTerm) {
  const double d[3] = {0.3, -0.7, 0.45}, S = 120;
  double f[3], fp[3], B[9], Bp[9];
  // Stretched: nothing to project.
  hooke::SpringLaw::evaluate(d, S, 0.5, f, B);
  hooke::SpringLaw::evaluate(d, S, 0.5, fp, Bp, true);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(B[i], Bp[i]);
  // Compressed: the force is the same, the block is S P, which is positive semidefinite.
  hooke::SpringLaw::evaluate(d, S, 1.6, f, B);
  hooke::SpringLaw::evaluate(d, S, 1.6, fp, Bp, true);
  const double R = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(f[a], fp[a]);
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(Bp[3 * a + b], S * d[a] * d[b] / (R * R), 1e-12);
  }
  // The exact block has a negative eigenvalue T/R across the link; v . B v < 0 for v ⟂ d.
  const double v[3] = {0.7, 0.3, 0.0};  // v . d = 0
  double vBv = 0, vBpv = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      vBv += v[a] * B[3 * a + b] * v[b];
      vBpv += v[a] * Bp[3 * a + b] * v[b];
    }
  EXPECT_LT(vBv, 0.0);
  EXPECT_NEAR(vBpv, 0.0, 1e-12);
}

}  // namespace
