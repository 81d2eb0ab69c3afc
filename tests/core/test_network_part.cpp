// Rank 0 alone holds the network; the others get its description and their parts. Run on 1, 2
// and 3 ranks: every rank checks what it was dealt against its own copy of the same network,
// which rank 0 alone passes to the dealing.

#include "hooke/network/network_part.hpp"
#include "hooke/scene/scene.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <random>

namespace {

using namespace hooke;

/// 40 nodes in a box, 120 links between random pairs (some given twice), two structures and a
/// named group: the same on every rank.
Network randomNetwork() {
  Network net;
  std::mt19937 draw(7);
  std::uniform_real_distribution<double> coordinate(-2.0, 3.0), positive(0.5, 2.0);
  std::uniform_int_distribution<std::int64_t> node(0, 39);
  for (int k = 0; k < 40; ++k) {
    for (int c = 0; c < 3; ++c) {
      net.positions.push_back(coordinate(draw));
      net.velocities.push_back(coordinate(draw));
    }
    net.masses.push_back(positive(draw));
  }
  while (net.numLinks() < 120) {
    const std::int64_t i = node(draw), j = node(draw);
    if (i == j) continue;
    net.linkNodes.insert(net.linkNodes.end(), {i, j});
    net.stiffness.push_back(positive(draw));
    net.restLength.push_back(positive(draw));
  }
  net.structures = {{"left", 0, 25, {{"Target File", "left.target"}}}, {"right", 25, 15, {}}};
  net.nodeGroups["top"] = {3, 17, 39};
  net.check("randomNetwork");
  return net;
}

/// What `rank` is to own: every node whose index leaves `rank` over 7 mod the rank count,
/// so that parts interleave and cut many links.
std::vector<int> owners(const Network& net, int ranks) {
  std::vector<int> owner(net.numNodes());
  for (std::int64_t k = 0; k < net.numNodes(); ++k) owner[k] = static_cast<int>((k * 7) % ranks);
  return owner;
}

TEST(NetworkPart, EachRankIsDealtItsNodesAndEveryLinkTouchingThem) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), ranks = comm->getSize();
  const Network net = randomNetwork();
  const auto owner = owners(net, ranks);
  // The other ranks hand over nothing: only rank 0's network and owners may be read.
  const NetworkPart part =
      dealNetwork(rank == 0 ? net : Network(), rank == 0 ? owner : std::vector<int>(), *comm);

  std::vector<GlobalOrdinal> nodes;
  for (std::int64_t k = 0; k < net.numNodes(); ++k)
    if (owner[k] == rank) nodes.push_back(k);
  ASSERT_EQ(part.nodes, nodes);
  ASSERT_EQ(part.positions.size(), 3 * nodes.size());
  ASSERT_EQ(part.masses.size(), nodes.size());
  for (size_t a = 0; a < nodes.size(); ++a) {
    EXPECT_EQ(part.place(nodes[a]), static_cast<std::int64_t>(a));
    EXPECT_EQ(part.masses[a], net.masses[nodes[a]]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(part.positions[3 * a + c], net.positions[3 * nodes[a] + c]);
      EXPECT_EQ(part.velocities[3 * a + c], net.velocities[3 * nodes[a] + c]);
    }
  }
  std::vector<std::int64_t> links;
  for (std::int64_t l = 0; l < net.numLinks(); ++l)
    if (owner[net.linkNodes[2 * l]] == rank || owner[net.linkNodes[2 * l + 1]] == rank)
      links.push_back(l);
  ASSERT_EQ(part.links, links);
  ASSERT_EQ(part.linkNodes.size(), 2 * links.size());
  for (size_t e = 0; e < links.size(); ++e) {
    EXPECT_EQ(part.linkNodes[2 * e], net.linkNodes[2 * links[e]]);
    EXPECT_EQ(part.linkNodes[2 * e + 1], net.linkNodes[2 * links[e] + 1]);
    EXPECT_EQ(part.stiffness[e], net.stiffness[links[e]]);
    EXPECT_EQ(part.restLength[e], net.restLength[links[e]]);
  }
  EXPECT_EQ(part.place(-1), -1);
  if (ranks > 1) {
    EXPECT_LT(part.nodes.size(), static_cast<size_t>(net.numNodes()));
  }
}

TEST(NetworkPart, EveryRankLearnsRankZerosDescription) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const Network net = randomNetwork();
  const NetworkInfo info = shareInfo(comm->getRank() == 0 ? net : Network(), *comm);
  const NetworkInfo expected = describe(net);
  EXPECT_EQ(info.numNodes, 40);
  EXPECT_EQ(info.numLinks, 120);
  EXPECT_EQ(info.dimension, 3);
  EXPECT_EQ(info.lengthScale, expected.lengthScale);
  EXPECT_EQ(info.positionScale, expected.positionScale);
  EXPECT_EQ(info.linkLengthScale, expected.linkLengthScale);
  EXPECT_EQ(info.fingerprint, net.fingerprint());
  EXPECT_EQ(info.bounds.low, expected.bounds.low);
  EXPECT_EQ(info.bounds.high, expected.bounds.high);
  ASSERT_EQ(info.structures.size(), 2u);
  EXPECT_EQ(info.structures[0].name, "left");
  EXPECT_EQ(info.structures[0].effectFiles.at("Target File"), "left.target");
  EXPECT_EQ(info.structures[1].firstNode, 25);
  EXPECT_EQ(info.structures[1].numNodes, 15);
  EXPECT_EQ(info.nodeGroups.at("top"), (std::vector<std::int64_t>{3, 17, 39}));
}

// What bounds each rank's memory: loading a scene leaves the network on rank 0 alone.
TEST(NetworkPart, OnlyRankZeroHoldsTheLoadedNetwork) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part", *comm);
  const auto xml = dir.write("scene.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator"><Parameter name="Type" type="string" value="Lattice"/>
      </ParameterList>
    </ParameterList>)"));
  const Scene scene = loadScene(xml, SceneOptions(), *comm);
  if (comm->getRank() == 0) {
    EXPECT_GT(scene.network.numNodes(), 0);
  } else {
    EXPECT_EQ(scene.network.numNodes() + scene.network.numLinks(), 0);
  }
}

}  // namespace
