// When a kept preconditioner is built anew (solvers/preconditioner_reuse.hpp): at first, after a
// Krylov solve that did not converge, and once the iterations per decade of residual reduction
// pass twice those of the first solve after the build; never for a solve with nothing to do.

#include "hooke/solvers/preconditioner_reuse.hpp"

#include <gtest/gtest.h>

namespace {

using hooke::PreconditionerReuse;

TEST(PreconditionerReuse, KeptUntilTheRateDoubles) {
  PreconditionerReuse reuse;
  EXPECT_TRUE(reuse.stale()) << "nothing is built yet";
  reuse.built();
  EXPECT_FALSE(reuse.stale());
  reuse.solved(20, 1e-2, true);  // the baseline: 10 iterations a decade
  reuse.solved(0, 1.0, true);    // nothing to do: says nothing
  reuse.solved(100, 1e-10, true);
  reuse.solved(39, 1e-2, true);  // 19.5 a decade: still within twice
  EXPECT_FALSE(reuse.stale());
  reuse.solved(41, 1e-2, true);  // 20.5 a decade
  EXPECT_TRUE(reuse.stale());
  reuse.built();
  EXPECT_FALSE(reuse.stale()) << "a new build has a new baseline";
  reuse.solved(60, 1e-3, true);
  reuse.solved(80, 1e-4, true);
  EXPECT_FALSE(reuse.stale());
  reuse.solved(5, 0.5, false);
  EXPECT_TRUE(reuse.stale()) << "a solve stopped at its cap";
  EXPECT_EQ(reuse.builds(), 2);
}

}  // namespace
