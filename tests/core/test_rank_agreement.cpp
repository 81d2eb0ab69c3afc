// The same scenes on one rank and on all ranks of the run, in one process: the 1-rank run uses
// a communicator holding rank 0 alone. Final positions must agree to 1e-10 of the length scale
// (the partition changes only the Krylov iterates and the per-rank preconditioner, never the
// equations), and the reference cases are in tests/reference.

#include "hooke/simulation/simulation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <cmath>

namespace {

using namespace hooke;

std::vector<double> finalPositions(const std::string& xml, const Teuchos::RCP<const Comm>& comm,
                                   const std::string& outDir,
                                   const std::vector<std::string>& overrides) {
  SceneOptions options;
  options.outputDirectory = outDir;
  options.overrides = overrides;
  const Scene scene = loadScene(xml, options, *comm);
  Simulation simulation(scene, comm);
  simulation.run();
  return test::gatherAll(*simulation.state().positions);
}

/// `tolerance`: of the length scale. `overrides`: as --set gives them.
void expectSameOnOneAndAllRanks(const std::string& xml, const std::string& name,
                                double tolerance = 1e-10,
                                const std::vector<std::string>& overrides = {}) {
  const auto world = Teuchos::DefaultComm<int>::getComm();
  const auto alone = world->split(world->getRank() == 0 ? 0 : 1, world->getRank());
  test::ScratchDir dir(name, *world);
  const auto all = finalPositions(xml, world, dir.path() + "/all", overrides);
  std::vector<double> one;
  if (world->getRank() == 0) one = finalPositions(xml, alone, dir.path() + "/one", overrides);
  if (world->getRank() != 0) return;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (size_t i = 0; i < one.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], one[i]);
    hi[i % 3] = std::max(hi[i % 3], one[i]);
  }
  const double L = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  ASSERT_EQ(one.size(), all.size());
  double worst = 0;
  for (size_t i = 0; i < one.size(); ++i) worst = std::max(worst, std::abs(one[i] - all[i]));
  EXPECT_LE(worst / L, tolerance) << name << ": " << world->getSize() << " ranks";
}

TEST(RankAgreement, DefaultScene) {
  expectSameOnOneAndAllRanks(HOOKE_PARAMS_DIR "/default-scene.xml", "ranks-default");
}

TEST(RankAgreement, RandomNetworkReferenceCase) {
  expectSameOnOneAndAllRanks(HOOKE_TESTS_DIR "/reference/random_network/scene.xml", "ranks-random");
}

TEST(RankAgreement, CompressedReferenceCase) {
  expectSameOnOneAndAllRanks(HOOKE_TESTS_DIR "/reference/compressed_mild/scene.xml",
                             "ranks-compressed");
}

TEST(RankAgreement, EveryEffectAtOnce) {
  expectSameOnOneAndAllRanks(HOOKE_TESTS_DIR "/scenes/all-effects.xml", "ranks-all-effects");
}

TEST(RankAgreement, VelocityVerletIsTheSameOnAnyNumberOfRanks) {
  // No solve: the forces alone make the step, and they do not depend on the partition, so
  // the runs agree to the last bit.
  expectSameOnOneAndAllRanks(
      HOOKE_TESTS_DIR "/scenes/all-effects.xml", "ranks-verlet", 0.0,
      {"Time Integration/Method=Velocity Verlet", "Time Integration/Time Step=1e-4",
       "Time Integration/Number of Steps=200"});
}

TEST(RankAgreement, APerLinkDampingFileReachesTheLinksOfEveryRank) {
  // Rank 0 reads the file and sends each rank its local links' values, a cut link's to both of
  // its ranks: a value sent to the wrong link, or to one rank only, would move the nodes apart.
  expectSameOnOneAndAllRanks(
      HOOKE_TESTS_DIR "/scenes/all-effects.xml", "ranks-damping-file", 0.0,
      {"Scene/Effects/Dashpots/File=lattice.damping", "Time Integration/Method=Velocity Verlet",
       "Time Integration/Time Step=1e-4", "Time Integration/Number of Steps=200"});
}

}  // namespace
