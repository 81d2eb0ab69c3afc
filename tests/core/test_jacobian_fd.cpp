// The assembled Newton matrix J = M + h^2 K against central finite differences of the assembled
// residual, column by column, on a random 3-D network where many springs are compressed (the
// rotational term T/R is negative there) -- springs alone, then with each other effect (checked
// also alone, by difference with the springs alone), and with a test-only effect over node
// triplets that are not links (a stencil: network/stencil.hpp).
// Runs on 1 and 2 ranks: the ghost, cut-link and cut-stencil paths of the assembly are checked.

#include "hooke/assembly/jacobian_graph.hpp"
#include "hooke/effects/registry.hpp"
#include "hooke/problem/discretize.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <set>
#include <utility>

namespace {

using namespace hooke;

/// A test-only three-node effect, nonlinear and coupling two nodes that no link joins: for each
/// group (i, j, k), E = c/2 g^2 with g = (X_i - X_j) . (X_k - X_j), so that J's blocks (i, k) are
/// its only coupling of i and k. Written as a new stencil effect would be: a stencil hook and a
/// gathering kernel over StencilLayout.
class Perpendicularity final : public Effect {
 public:
  static constexpr double kStiffness = 40;

  explicit Perpendicularity(const EffectContext& context)
      : layout_(buildStencilLayout(context.localStencil, context.graph)),
        numOwned_(context.local.numOwnedNodes()) {}

  /// Every pair of link neighbours of every third node of `net`: (i, j, k) with j in the
  /// middle (a stencil hook sees no links, so the test hands them over).
  static EffectRegistration registration(const Network& net) {
    EffectRegistration r{
        "Perpendicularity", "test only", [] { return Teuchos::rcp(new Teuchos::ParameterList); },
        [](const EffectContext& c) { return std::make_unique<Perpendicularity>(c); }};
    r.stencil = [&net](const EffectInput& input) {
      // Rank 0 declares every group; the distribution deals them to their nodes' owners.
      Stencil stencil{3, {}, 0, {}, {}};
      if (input.comm->getRank() != 0) return stencil;
      std::vector<std::vector<std::int64_t>> neighbours(net.numNodes());
      for (std::int64_t l = 0; l < net.numLinks(); ++l) {
        neighbours[net.linkNodes[2 * l]].push_back(net.linkNodes[2 * l + 1]);
        neighbours[net.linkNodes[2 * l + 1]].push_back(net.linkNodes[2 * l]);
      }
      for (std::int64_t j = 0; j < net.numNodes(); j += 3)
        for (size_t a = 0; a < neighbours[j].size(); ++a)
          for (size_t b = a + 1; b < neighbours[j].size(); ++b) {
            stencil.groups.push_back(stencil.numGroups());
            stencil.nodes.insert(stencil.nodes.end(), {neighbours[j][a], j, neighbours[j][b]});
          }
      return stencil;
    };
    return r;
  }

  std::string name() const override { return "Perpendicularity"; }
  double energy(const ConstDofView&, double) const override { return 0; }

  void assemble(const AssemblyTargets& t) const override {
    const auto x = t.positions;
    const auto r = t.residual;
    const auto values = t.values;
    const auto layout = t.layout;
    const auto groups = layout_;
    const double h2c = t.h2 * kStiffness;
    Kokkos::parallel_for(
        "Perpendicularity", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
        KOKKOS_LAMBDA(const LocalOrdinal k) {
          for (LocalOrdinal m = groups.start(k); m < groups.start(k + 1); ++m) {
            const LocalOrdinal g = groups.group(m), role = groups.role(m);
            double X[3][3], grad[3][3], d1[3], d2[3], dot = 0;
            for (int p = 0; p < 3; ++p)
              for (int a = 0; a < 3; ++a) X[p][a] = x(3 * groups.nodes(g, p) + a);
            for (int a = 0; a < 3; ++a) {
              d1[a] = X[0][a] - X[1][a];
              d2[a] = X[2][a] - X[1][a];
              dot += d1[a] * d2[a];
            }
            for (int a = 0; a < 3; ++a) {
              grad[0][a] = d2[a];
              grad[1][a] = -d1[a] - d2[a];
              grad[2][a] = d1[a];
            }
            for (int a = 0; a < 3; ++a) r(3 * k + a) += h2c * dot * grad[role][a];
            if (values.extent(0) == 0) continue;
            // Hessian of g: I for (0, 2), -I for (0, 1) and (1, 2), 2 I for (1, 1).
            constexpr double second[3][3] = {{0, -1, 1}, {-1, 2, -1}, {1, -1, 0}};
            for (int p = 0; p < 3; ++p) {
              double B[9];
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                  B[3 * a + b] = grad[role][a] * grad[p][b] + (a == b ? dot * second[role][p] : 0);
              layout.addBlock<Writers::Single>(values, k, groups.blocks(m, p), h2c, B);
            }
          }
        });
  }

 private:
  StencilLayout layout_;
  LocalOrdinal numOwned_;
};

struct Case {
  const char* name;
  const char* effects;    ///< the Scene/Effects sublist's body
  bool triplets = false;  ///< add the test-only Perpendicularity effect
};

/// max |J - J_fd| over the columns and max |J|; with a base problem, the same for the
/// difference of the two problems alone (an effect's own blocks, which the springs' would hide).
struct Mismatch {
  double worst = 0, largest = 0;
  double worstOwn = 0, largestOwn = 0;
};

/// x: the network's positions; Z (shifted by up to zShift) and the velocity origin Y nearby, so
/// that inertia, velocity (dashpots, target damping) and forces all contribute. J is assembled
/// at Z first and then at x into the same matrix, so that an entry left unwritten shows.
/// `base` (the same network with springs alone, or null) is assembled and differenced the same
/// way, and subtracted for Mismatch's own figures.
Mismatch mismatch(StepProblem& problem, const DistributedNetwork& network, const Network& global,
                  const std::set<std::int64_t>& pinned, double zShift,
                  StepProblem* base = nullptr) {
  Vector x(network.dofMap()), z(network.dofMap()), y(network.dofMap());
  for (size_t i = 0; i < network.dofMap()->getNodeNumElements(); ++i) {
    const auto gid = network.dofMap()->getGlobalElement(i);
    const auto li = static_cast<LocalOrdinal>(i);
    x.replaceLocalValue(li, global.positions[gid]);
    z.replaceLocalValue(li, global.positions[gid] + zShift * std::sin(gid));
    y.replaceLocalValue(li, global.positions[gid] - 0.02 * std::cos(0.7 * gid));
  }
  Teuchos::RCP<CrsMatrix> J, baseJ;
  for (StepProblem* p : {&problem, base}) {
    if (!p) continue;
    p->setStep(z, y, {0.1 * 0.1, 10.0, 0.1});  // h^2 S / M up to 1e3: forces dominate J
    auto& matrix = p == base ? baseJ : J;
    matrix = p->createMatrix();
    p->evaluate(z, nullptr, matrix.get());
    p->evaluate(x, nullptr, matrix.get());
  }
  const double eps = 1e-6 * global.lengthScale();
  Vector xp(network.dofMap()), xm(network.dofMap()), rp(network.dofMap()), rm(network.dofMap());
  Vector unit(network.dofMap()), column(network.dofMap());
  Vector baseFd(network.dofMap()), baseColumn(network.dofMap());
  Mismatch result;
  const auto n = static_cast<GlobalOrdinal>(network.dofMap()->getGlobalNumElements());
  for (GlobalOrdinal c = 0; c < n; ++c) {
    Tpetra::deep_copy(xp, x);
    Tpetra::deep_copy(xm, x);
    unit.putScalar(0.0);
    if (network.dofMap()->isNodeGlobalElement(c)) {
      xp.sumIntoGlobalValue(c, eps);
      xm.sumIntoGlobalValue(c, -eps);
      unit.replaceGlobalValue(c, 1.0);
    }
    problem.evaluate(xp, &rp, nullptr);
    problem.evaluate(xm, &rm, nullptr);
    rp.update(-1.0 / (2 * eps), rm, 1.0 / (2 * eps));  // finite-difference column
    // A pinned dof is not an unknown: r does not depend on it, so its column is zero, but its
    // row is M times the identity.
    if (pinned.count(c / 3) && network.dofMap()->isNodeGlobalElement(c))
      rp.sumIntoGlobalValue(c, global.masses[c / 3]);
    J->apply(unit, column);
    result.largest = std::max(result.largest, column.normInf());
    if (base) {
      base->evaluate(xp, &baseFd, nullptr);
      base->evaluate(xm, &rm, nullptr);
      baseFd.update(-1.0 / (2 * eps), rm, 1.0 / (2 * eps));
      baseJ->apply(unit, baseColumn);
      baseColumn.update(1.0, column, -1.0);  // the effect's own column of J
      result.largestOwn = std::max(result.largestOwn, baseColumn.normInf());
      baseColumn.update(-1.0, rp, 1.0, baseFd, 1.0);  // minus its finite differences
      result.worstOwn = std::max(result.worstOwn, baseColumn.normInf());
    }
    column.update(-1.0, rp, 1.0);
    result.worst = std::max(result.worst, column.normInf());
  }
  return result;
}

class JacobianFiniteDifferences : public ::testing::TestWithParam<Case> {};

TEST_P(JacobianFiniteDifferences, RandomNetworkWithCompressedSprings) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir(std::string("jacobian-fd-") + GetParam().name, *comm);
  dir.write("loads.txt", "3\n4 1 -2 0.5\n9 0 0 3\n4 -1 0 0\n");
  dir.write("net.target", "3\n2 40\n7 15 0.3\n30 80 1.5\n");
  // Beams over nodes far apart in index, so that on 2 ranks many are cut by the partition.
  std::string beams = "15\n";
  for (int b = 0; b < 15; ++b)
    beams += std::to_string(b) + " " + std::to_string(b + 17) + " " + std::to_string(b + 34) + " " +
             std::to_string(30 + b) + " 0.1 -0.2 " + std::to_string(0.05 * b) + "\n";
  dir.write("net.beam", beams);
  const auto xml = dir.write("scene.xml", test::sceneXml(std::string(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Random Network"/>
        <Parameter name="Number of Nodes" type="int" value="60"/>
        <Parameter name="Neighbours" type="int" value="5"/>
        <Parameter name="Stiffness" type="double" value="10"/>
        <Parameter name="Maximum Stiffness" type="double" value="1000"/>
        <Parameter name="Rest Length Factor" type="double" value="1.1"/>
        <Parameter name="Position Jitter" type="double" value="0.2"/>
        <Parameter name="Seed" type="int" value="3"/>
      </ParameterList>
      <Parameter name="Node Mass" type="double" value="0.01"/>
      <ParameterList name="Effects">)") + GetParam().effects +
                                                         R"(
      </ParameterList>
    </ParameterList>)"));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  const Network global = test::wholeNetwork(scene, *comm);

  // The test only means something if compressed links are present.
  long compressed = 0;
  for (std::int64_t l = 0; l < global.numLinks(); ++l) {
    const auto i = global.linkNodes[2 * l], j = global.linkNodes[2 * l + 1];
    double R2 = 0;
    for (int c = 0; c < 3; ++c)
      R2 += std::pow(global.positions[3 * j + c] - global.positions[3 * i + c], 2);
    compressed += std::sqrt(R2) < global.restLength[l];
  }
  ASSERT_GT(compressed, global.numLinks() / 4);

  EffectRegistry registry = EffectRegistry::builtIn();
  registry.add(Perpendicularity::registration(global));
  Teuchos::ParameterList effects = scene.params->sublist("Scene").sublist("Effects");
  if (GetParam().triplets) effects.sublist("Perpendicularity");
  const Discretization discretization =
      discretize(global, effects, comm, dir.path(), xml, registry);
  const DistributedNetwork& network = *discretization.network;
  StepProblem& problem = *discretization.problem;
  std::set<std::int64_t> pinned;
  for (const auto& effect : problem.effects())
    for (auto node : effect->pinnedNodes()) pinned.insert(node);
  // The springs alone, on the same distribution, to see the effect's own blocks by difference.
  const Discretization springs =
      discretize(global, Teuchos::ParameterList(), comm, dir.path(), xml, registry);

  // Half the nodes sit below the ground.
  const Mismatch m = mismatch(problem, network, global, pinned, 0.01, springs.problem.get());
  EXPECT_LT(m.worst / m.largest, 1e-6)
      << "max |J - J_fd| = " << m.worst << ", max |J| = " << m.largest;
  EXPECT_GT(m.largest, 100 * global.masses[0]);  // K, not M, dominates the entries checked
  // The effect's own blocks, checked against their own size, not against the springs': a
  // tangent wrong by 1e-4 of itself would pass above where the springs are 1e3 times larger.
  // Gravity and point loads add no blocks: what they leave must be round-off of the springs'.
  if (m.largestOwn > 1e-9 * m.largest)
    EXPECT_LT(m.worstOwn / m.largestOwn, 1e-6)
        << "the effect alone: max |J - J_fd| = " << m.worstOwn << ", max |J| = " << m.largestOwn;
  else
    EXPECT_LT(m.worstOwn, 1e-6 * m.largest) << "an effect without blocks changed J";
  const std::string name = GetParam().name;
  const bool blockless = name == "springs" || name == "gravity" || name == "loads";
  EXPECT_EQ(m.largestOwn > 1e-9 * m.largest, !blockless)
      << "max |J_effect| = " << m.largestOwn << " against max |J| = " << m.largest;
  if (std::string(GetParam().name) == "pinned") {
    EXPECT_EQ(pinned.size(), 3u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Effects, JacobianFiniteDifferences,
    ::testing::Values(Case{"springs", ""},
                      Case{"gravity", R"xml(<ParameterList name="Gravity"/>)xml"},
                      Case{"pinned", R"xml(<ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0, 5, 17}"/></ParameterList>)xml"},
                      Case{"loads", R"xml(<ParameterList name="Point Loads">
            <Parameter name="File" type="string" value="loads.txt"/>
            <Parameter name="Ramp Time" type="double" value="0.5"/></ParameterList>)xml"},
                      Case{"dashpots", R"xml(<ParameterList name="Dashpots">
            <Parameter name="Damping" type="double" value="3"/>
            <Parameter name="Tangent" type="string" value="Exact"/></ParameterList>)xml"},
                      Case{"targets", R"xml(<ParameterList name="Target Points">
            <Parameter name="File" type="string" value="net.target"/></ParameterList>)xml"},
                      Case{"ground", R"xml(<ParameterList name="Ground">
            <Parameter name="Normal" type="Array(double)" value="{0.2, 0.1, 1}"/>
            <Parameter name="Offset" type="double" value="2.5"/>
            <Parameter name="Stiffness" type="double" value="300"/></ParameterList>)xml"},
                      Case{"beams", R"xml(<ParameterList name="Beams">
            <Parameter name="File" type="string" value="net.beam"/></ParameterList>)xml"},
                      Case{"triplets", "", true},
                      // Pinned columns are found through stencil blocks too, and Springs may
                      // not overwrite J's rows when a stencil adds blocks to them.
                      Case{"triplets_pinned", R"xml(<ParameterList name="Pinned Nodes">
            <Parameter name="Nodes" type="Array(int)" value="{0, 5, 17}"/></ParameterList>)xml",
                           true}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

// Links between the same two nodes (a network built in code may repeat a pair; the readers
// drop repeats, as IBAMR does): their blocks share one place in J, which the first writes and
// the others add to.
TEST(JacobianFiniteDifferences, RepeatedLinks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("jacobian-fd-repeated", *comm);
  Network global;
  global.positions = {0, 0, 0, 1, 0.2, 0, 1.9, 1, 0.3, 3, 1.1, -0.2, 4.2, 0.4, 0.5, 5, 1.3, 0.1};
  global.velocities.assign(global.positions.size(), 0.0);
  global.masses.assign(6, 0.01);
  global.linkNodes = {0, 1, 1, 0, 1, 2, 2, 3, 3, 2, 2, 3, 3, 4, 4, 5, 0, 5};
  global.stiffness = {10, 400, 50, 30, 70, 5, 90, 20, 8};
  global.restLength = {1.5, 0.7, 1, 2, 0.5, 1.1, 1, 1.4, 5.5};
  global.check("RepeatedLinks");
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <Parameter name="Node Mass" type="double" value="0.01"/>
      <ParameterList name="Generator"><Parameter name="Type" type="string" value="Chain"/>
      </ParameterList>
      <ParameterList name="Effects">
        <ParameterList name="Dashpots"><Parameter name="Damping" type="double" value="2"/>
          <Parameter name="Tangent" type="string" value="Exact"/></ParameterList>
      </ParameterList>
    </ParameterList>)"));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  const Discretization discretization =
      discretize(global, scene.params->sublist("Scene").sublist("Effects"), comm, dir.path(), xml);
  const Mismatch m = mismatch(*discretization.problem, *discretization.network, global, {}, 0.05);
  EXPECT_LT(m.worst / m.largest, 1e-6)
      << "max |J - J_fd| = " << m.worst << ", max |J| = " << m.largest;
  EXPECT_GT(m.largest, 100 * global.masses[0]);
}

}  // namespace
