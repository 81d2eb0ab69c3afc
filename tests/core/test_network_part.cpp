// The network reaches the ranks as blocks (rank 0 sends each its own), is described from them,
// and each rank is dealt its part from every rank's block. Run on 1 to 4 ranks: every rank
// checks what it holds against its own copy of the same network, which rank 0 alone passes on.

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/core/root_stream.hpp"
#include "hooke/io/block_files.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/io/mesh_blocks.hpp"
#include "hooke/io/mesh_files.hpp"
#include "hooke/io/nearest_neighbours.hpp"
#include "hooke/network/network_part.hpp"
#include "hooke/network/partition.hpp"
#include "hooke/scene/scene.hpp"
#include "hooke/scene/structures.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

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

/// Rank 0's `net` sent out in blocks: every rank's must be its slice of `net`.
NetworkBlock blocksOf(const Network& net, const Comm& comm) {
  return scatterBlocks(comm.getRank() == 0 ? net : Network(), comm);
}

TEST(NetworkPart, EachRankIsDealtItsNodesAndEveryLinkTouchingThem) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), ranks = comm->getSize();
  const Network net = randomNetwork();
  const auto owner = owners(net, ranks);
  const NetworkBlock block = blocksOf(net, *comm);
  NodeOwners given;
  for (std::int64_t a = 0; a < block.numNodes(); ++a)
    given.owner.push_back(owner[block.firstNode + a]);
  for (const auto node : block.linkNodes) given.endOwner.push_back(owner[node]);
  const NetworkPart part = dealBlocks(NetworkBlock(block), given, *comm);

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

TEST(NetworkPart, EachRanksBlockIsItsSliceOfTheNetwork) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), ranks = comm->getSize();
  const Network net = randomNetwork();
  const NetworkBlock block = blocksOf(net, *comm);
  // 40 and 120 split evenly over 1, 2 and 3 ranks but 40 over 3: 14, 13, 13.
  const std::array<std::int64_t, 3> thirds{0, 14, 27};
  EXPECT_EQ(block.firstNode, ranks == 3 ? thirds[rank] : 40 * rank / ranks);
  EXPECT_EQ(block.firstLink, 120 * rank / ranks);
  ASSERT_EQ(block.numNodes(), blockStart(40, ranks, rank + 1) - block.firstNode);
  ASSERT_EQ(block.numLinks(), 120 / ranks);
  for (std::int64_t a = 0; a < block.numNodes(); ++a) {
    EXPECT_EQ(blockHolder(block.firstNode + a, 40, ranks), rank);
    EXPECT_EQ(block.masses[a], net.masses[block.firstNode + a]);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(block.velocities[3 * a + c], net.velocities[3 * (block.firstNode + a) + c]);
  }
  for (std::int64_t e = 0; e < block.numLinks(); ++e) {
    EXPECT_EQ(block.linkNodes[2 * e + 1], net.linkNodes[2 * (block.firstLink + e) + 1]);
    EXPECT_EQ(block.restLength[e], net.restLength[block.firstLink + e]);
  }
  EXPECT_EQ(block.whole.structures.size(), 2u);
  EXPECT_EQ(block.whole.nodeGroups.at("top"), (std::vector<std::int64_t>{3, 17, 39}));
  // Each rank asks for nodes of every block, in no order, some twice.
  std::vector<std::int64_t> asked;
  for (std::int64_t k = 39 - rank; k >= 0; k -= 3) asked.insert(asked.end(), {k, (k * 11) % 40});
  const NodeLookup<double> mass(*comm, block, asked, block.masses, 1);
  const NodeLookup<double> position(*comm, block, asked, block.positions, 3);
  for (const auto k : asked) {
    EXPECT_EQ(*mass(k), net.masses[k]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(position(k)[c], net.positions[3 * k + c]);
  }
}

// MPI counts are ints: an exchange past them is refused on every rank, before anything is sent
// (a rank that threw alone would leave the others waiting in the exchange).
TEST(NetworkPart, AnExchangePastMpisCountsIsRefusedOnEveryRank) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  if (comm->getSize() == 1) GTEST_SKIP() << "one rank exchanges nothing";
  std::vector<long long> counts(comm->getSize(), 0);
  if (comm->getRank() == 0) counts[1] = std::int64_t{1} << 31;
  EXPECT_THROW(allToAll(*comm, std::vector<double>(), counts), std::length_error);
  // The ranks still agree afterwards.
  counts.assign(comm->getSize(), 1);
  const auto got = allToAll(*comm, std::vector<double>(comm->getSize(), comm->getRank()), counts);
  ASSERT_EQ(got.size(), static_cast<size_t>(comm->getSize()));
  for (int p = 0; p < comm->getSize(); ++p) EXPECT_EQ(got[p], p);
}

/// The error of bad values in the blocks is the whole network's, whichever ranks hold them: a
/// bad link in the first block and a bad node in the last are reported as the node, every
/// position before every velocity, mass and link, as Network::check reports them.
TEST(NetworkPart, BadBlocksAreReportedAsTheWholeWouldBe) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const auto expectError = [&](const Network& net) {
    std::string whole, blocks;
    try {
      net.check("net");
    } catch (const InputError& e) {
      whole = e.what();
    }
    try {
      checkBlock(blocksOf(net, *comm), "net", *comm);
    } catch (const InputError& e) {
      blocks = e.what();
    }
    EXPECT_FALSE(whole.empty());
    EXPECT_EQ(blocks, whole);
  };
  Network net = randomNetwork();
  net.structures.clear();
  net.restLength[0] = std::numeric_limits<double>::infinity();
  net.positions[3 * 39 + 1] = std::nan("");
  expectError(net);
  net.positions[3 * 39 + 1] = 0;
  net.masses[38] = -1;
  net.velocities[5] = std::numeric_limits<double>::infinity();
  expectError(net);
  net.velocities[5] = 0;
  expectError(net);
}

/// describe() from the blocks and from the whole agree in every bit.
void expectSameDescription(const Network& net, const Comm& comm) {
  const NetworkInfo info = describe(blocksOf(net, comm), comm);
  const NetworkInfo expected = describe(net);
  EXPECT_EQ(info.numNodes, expected.numNodes);
  EXPECT_EQ(info.numLinks, expected.numLinks);
  EXPECT_EQ(info.dimension, expected.dimension);
  EXPECT_EQ(info.lengthScale, expected.lengthScale);
  EXPECT_EQ(info.positionScale, expected.positionScale);
  EXPECT_EQ(info.linkLengthScale, expected.linkLengthScale);
  EXPECT_EQ(info.fingerprint, expected.fingerprint);
  EXPECT_EQ(info.bounds.low, expected.bounds.low);
  EXPECT_EQ(info.bounds.high, expected.bounds.high);
}

TEST(NetworkPart, TheBlocksDescribeTheWholeBitForBit) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  Network net = randomNetwork();
  expectSameDescription(net, *comm);
  const NetworkInfo info = describe(blocksOf(net, *comm), *comm);
  EXPECT_EQ(info.fingerprint, net.fingerprint());
  ASSERT_EQ(info.structures.size(), 2u);
  EXPECT_EQ(info.structures[0].name, "left");
  EXPECT_EQ(info.structures[0].effectFiles.at("Target File"), "left.target");
  EXPECT_EQ(info.structures[1].firstNode, 25);
  EXPECT_EQ(info.structures[1].numNodes, 15);
  EXPECT_EQ(info.nodeGroups.at("top"), (std::vector<std::int64_t>{3, 17, 39}));

  // Lengths of one value many times over, where the median's bytes are least spread out: an
  // even count, its upper middle; planar, whose fingerprint differs.
  for (std::int64_t l = 0; l < 60; ++l)
    for (int c = 0; c < 3; ++c)
      net.positions[3 * net.linkNodes[2 * l + 1] + c] = net.positions[3 * net.linkNodes[2 * l] + c];
  expectSameDescription(net, *comm);
  net.dimension = 2;
  expectSameDescription(net, *comm);
  EXPECT_NE(describe(net).fingerprint, randomNetwork().fingerprint());
  // Every link of length 0 (the median falls back on the box), then no links, then one node
  // (more ranks than nodes): no extent.
  for (auto& x : net.positions) x = 1.5;
  net.positions[0] = -1;
  expectSameDescription(net, *comm);
  net.linkNodes.clear();
  net.stiffness.clear();
  net.restLength.clear();
  expectSameDescription(net, *comm);
  net.positions.resize(3);
  net.velocities.resize(3);
  net.masses.resize(1);
  net.structures.clear();
  expectSameDescription(net, *comm);
}

/// The scene's blocks, side by side, are `expected` in every value, and describe the same.
void expectBlocksOf(const Scene& scene, const Network& expected, const Comm& comm) {
  ASSERT_TRUE(scene.block);
  const Network joined = test::wholeNetwork(scene, comm);
  EXPECT_EQ(joined.positions, expected.positions);
  EXPECT_EQ(joined.velocities, expected.velocities);
  EXPECT_EQ(joined.masses, expected.masses);
  EXPECT_EQ(joined.linkNodes, expected.linkNodes);
  EXPECT_EQ(joined.stiffness, expected.stiffness);
  EXPECT_EQ(joined.restLength, expected.restLength);
  EXPECT_EQ(joined.dimension, expected.dimension);
  EXPECT_EQ(describe(NetworkBlock(*scene.block), comm).fingerprint, expected.fingerprint());
  EXPECT_EQ(joined.numMassivePoints, expected.numMassivePoints);
  EXPECT_EQ(scene.block->whole.nodeGroups, expected.nodeGroups);
  ASSERT_EQ(joined.structures.size(), expected.structures.size());
  for (std::size_t s = 0; s < expected.structures.size(); ++s) {
    EXPECT_EQ(joined.structures[s].name, expected.structures[s].name);
    EXPECT_EQ(joined.structures[s].firstNode, expected.structures[s].firstNode);
    EXPECT_EQ(joined.structures[s].numNodes, expected.structures[s].numNodes);
    EXPECT_EQ(joined.structures[s].effectFiles, expected.structures[s].effectFiles);
  }
}

/// What loadScene makes of the scene at `path` (in `directory`), and what readNetwork makes of
/// it whole, must agree: the error, or the network and rank 0's warnings. Returns the error.
std::string expectReadAsWhole(const std::string& path, const std::string& directory,
                              const Comm& comm) {
  std::string blocks, whole;
  Scene read;
  try {
    read = loadScene(path, SceneOptions(), comm);
  } catch (const InputError& e) {
    blocks = e.what();
  }
  std::vector<std::string> warnings;
  Network expected;
  try {
    auto params = readSceneParameters(io::readTextFile(path), path, SceneOptions(), "");
    expected = readNetwork(params->sublist("Scene"), directory, path, warnings);
  } catch (const InputError& e) {
    whole = e.what();
  }
  EXPECT_EQ(blocks, whole);
  comm.barrier();  // every rank has read the files before rank 0 writes the next
  if (!whole.empty()) return whole;
  expectBlocksOf(read, expected, comm);
  if (comm.getRank() == 0) {
    EXPECT_EQ(read.warnings, warnings);
  }
  return "";
}

// What bounds each rank's memory: no rank holds the whole of a generated network or of a mesh.
TEST(NetworkPart, NoRankHoldsAGeneratedNetworkOrAMeshWhole) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), ranks = comm->getSize();
  test::ScratchDir dir("network-part", *comm);
  const auto generated = dir.write("generated.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator"><Parameter name="Type" type="string" value="Lattice"/>
      </ParameterList>
    </ParameterList>)"));
  const Scene scene = loadScene(generated, SceneOptions(), *comm);
  // Every rank of the tests runs on this machine, which must hold all their blocks.
  EXPECT_EQ(ranksOnThisMachine(*comm), ranks);
  EXPECT_EQ(scene.network.numNodes() + scene.network.numLinks(), 0);
  ASSERT_TRUE(scene.block);
  EXPECT_EQ(scene.block->whole.numNodes, 1000);
  EXPECT_EQ(scene.block->numNodes(),
            blockStart(1000, ranks, rank + 1) - blockStart(1000, ranks, rank));
  EXPECT_EQ(scene.block->numLinks(), scene.block->whole.numLinks / ranks +
                                         (rank < scene.block->whole.numLinks % ranks ? 1 : 0));

  // So does a Random Network, whose links depend on all its points.
  const auto random = dir.write("random.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator"><Parameter name="Type" type="string" value="Random Network"/>
      </ParameterList>
    </ParameterList>)"));
  const Scene randomScene = loadScene(random, SceneOptions(), *comm);
  EXPECT_EQ(randomScene.network.numNodes() + randomScene.network.numLinks(), 0);
  ASSERT_TRUE(randomScene.block);
  EXPECT_EQ(randomScene.block->numNodes(),
            blockStart(500, ranks, rank + 1) - blockStart(500, ranks, rank));

  // The scene's own keys reach each block as they reach the whole network.
  const auto keyed = dir.write("keyed.xml", test::sceneXml(R"xml(
    <ParameterList name="Scene">
      <ParameterList name="Generator">
        <Parameter name="Type" type="string" value="Cloth"/>
        <Parameter name="Nodes X" type="int" value="7"/><Parameter name="Nodes Y" type="int" value="5"/>
        <Parameter name="Diagonal Stiffness" type="double" value="3"/>
      </ParameterList>
      <Parameter name="Dimension" type="int" value="2"/>
      <Parameter name="Length Scale Factor" type="double" value="0.3"/>
      <Parameter name="Position Shift" type="Array(double)" value="{1, -2, 5}"/>
      <Parameter name="Uniform Spring Rest Length" type="double" value="0.25"/>
      <Parameter name="Node Mass" type="double" value="0.125"/>
    </ParameterList>)xml"));
  const Scene keyedScene = loadScene(keyed, SceneOptions(), *comm);
  ASSERT_TRUE(keyedScene.block);
  std::vector<std::string> warnings;
  const Network expected =
      readNetwork(keyedScene.params->sublist("Scene"), dir.path(), keyed, warnings);
  expectBlocksOf(keyedScene, expected, *comm);
  EXPECT_EQ(keyedScene.block->whole.dimension, 2);
  // A planar run of a grid off the plane is refused on every rank, whichever rank builds it.
  const auto lifted = dir.write("lifted.xml", test::sceneXml(R"(
    <ParameterList name="Scene">
      <ParameterList name="Generator"><Parameter name="Type" type="string" value="Lattice"/>
        <Parameter name="Nodes Z" type="int" value="2"/></ParameterList>
      <Parameter name="Dimension" type="int" value="2"/>
    </ParameterList>)"));
  try {
    loadScene(lifted, SceneOptions(), *comm);
    ADD_FAILURE() << "a lattice off the plane was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("builds 100 of 200 nodes off the plane"),
              std::string::npos)
        << e.what();
  }

  dir.write("two.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n");
  const auto read = dir.write("read.xml", test::sceneXml(R"(
    <ParameterList name="Scene"><Parameter name="Mesh File" type="string" value="two.obj"/>
      <Parameter name="Uniform Spring Stiffness" type="double" value="1"/>
    </ParameterList>)"));
  const Scene fromFiles = loadScene(read, SceneOptions(), *comm);
  ASSERT_TRUE(fromFiles.block);
  EXPECT_EQ(fromFiles.network.numNodes(), 0);
  EXPECT_EQ(fromFiles.block->numNodes(),
            blockStart(3, ranks, rank + 1) - blockStart(3, ranks, rank));
  EXPECT_EQ(fromFiles.block->whole.numLinks, 2);
}

/// A jittered grid of n^3 points, each cube cut into the six tetrahedra around its diagonal,
/// with the triangles of its bottom face beside them, as legacy VTK (5.1's layout with
/// `newLayout`): sums of lumped volumes that depend on their order.
std::string tetrahedralGridVtk(int n, bool newLayout) {
  const auto at = [n](int i, int j, int k) {
    return static_cast<std::int64_t>((i * n + j) * n + k);
  };
  std::ostringstream text;
  text.precision(17);
  text << "# vtk DataFile Version " << (newLayout ? "5.1" : "3.0")
       << "\ngrid\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << n * n * n << " double\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        text << i + 0.1 * std::sin(7 * i + 3 * j + k) << " " << j + 0.1 * std::cos(i + 5 * j) << " "
             << k + 0.1 * std::sin(2 * i + j + 11 * k) << "\n";
  std::vector<std::vector<std::int64_t>> cells;
  std::vector<int> types;
  const int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                           {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      cells.push_back({at(i, j, 0), at(i + 1, j, 0), at(i + 1, j + 1, 0)});
      cells.push_back({at(i, j, 0), at(i + 1, j + 1, 0), at(i, j + 1, 0)});
      types.insert(types.end(), {5, 5});
      for (int k = 0; k + 1 < n; ++k)
        for (const auto& tet : kTets) {
          cells.emplace_back();
          for (const int corner : tet)
            cells.back().push_back(
                at(i + (corner & 1), j + ((corner >> 1) & 1), k + (corner >> 2)));
          types.push_back(10);
        }
    }
  std::size_t size = 0;
  for (const auto& cell : cells) size += cell.size();
  if (newLayout) {
    text << "CELLS " << cells.size() + 1 << " " << size << "\nOFFSETS vtktypeint64\n0";
    std::size_t offset = 0;
    for (const auto& cell : cells) text << " " << (offset += cell.size());
    text << "\nCONNECTIVITY vtktypeint64\n";
    for (const auto& cell : cells)
      for (const auto p : cell) text << p << " ";
  } else {
    text << "CELLS " << cells.size() << " " << size + cells.size() << "\n";
    for (const auto& cell : cells) {
      text << cell.size();
      for (const auto p : cell) text << " " << p;
      text << "\n";
    }
  }
  text << "\nCELL_TYPES " << types.size() << "\n";
  for (const int type : types) text << type << "\n";
  return text.str();
}

/// Rank r's slice [from(r), to(r)) of `whole`, `width` values an item.
template <class T>
std::vector<T> sliceOf(const std::vector<T>& whole, std::int64_t count, int width,
                       const Comm& comm) {
  const auto first = blockStart(count, comm.getSize(), comm.getRank());
  const auto end = blockStart(count, comm.getSize(), comm.getRank() + 1);
  return std::vector<T>(whole.begin() + width * first, whole.begin() + width * end);
}

// A mesh read into blocks (rank 0 parsing, the others given points and cells as it reads) is
// the mesh read whole, bit for bit: each rank's points, edges, edge lengths, groups and lumped
// measures are its slice of readMeshFile's, with the cells dealt one chunk after another to each
// rank in turn (a chunk of 7 numbers is about one cell) and lumped a cell a round, or all dealt
// to rank 0 and lumped in one round (the defaults), in every format, and its errors are
// readMeshFile's.
TEST(NetworkPart, AMeshIsReadIntoBlocksAsItIsReadWhole) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part-meshes", *comm);
  const std::vector<std::pair<std::string, std::string>> meshes = {
      {"grid.vtk", tetrahedralGridVtk(6, false)},
      {"grid51.vtk", tetrahedralGridVtk(5, true)},
      // Tags that do not follow each other, groups by name and by tag, and a point (Gmsh 15).
      {"tags.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 4 \"top face\"\n"
       "$EndPhysicalNames\n$Nodes\n6\n10 0 0 0\n20 1 0 0\n30 1 1 0.25\n5 0 1 0\n7 0.5 0.5 1\n"
       "8 3 3 3\n$EndNodes\n$Elements\n6\n1 2 2 4 1 10 20 30\n2 2 2 4 1 10 30 5\n"
       "3 2 2 0 1 10 20 7\n4 2 2 9 1 20 30 7\n5 15 2 9 9 8\n6 1 2 3 3 8 7\n$EndElements\n"},
      // Two blocks of nodes whose tags follow each other, and an element block of a group.
      {"runs.msh",
       "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 1 1 0 1 3 0\n"
       "$EndEntities\n$Nodes\n2 5 1 5\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n1 1 0.5\n2 1 0 2\n4\n5\n"
       "0 1 0\n2 2 0.25\n$EndNodes\n$Elements\n1 3 1 3\n2 1 2 3\n1 1 2 3\n2 1 3 4\n3 2 3 5\n"
       "$EndElements\n"},
      {"quads.obj",
       "v 0 0 0\nv 1 0 0\nv 1 1 0.1\nv 0 1 0\nv 2 0 0.3\nv 2 1 0\ng left\nf 1 2 3 4\n"
       "g right both\nf 2 -1 -3 3\nf 2/1 5/2 6//3\n"},
      {"rod.vtk",
       "# vtk DataFile Version 3.0\nrod\nASCII\nDATASET POLYDATA\nPOINTS 5 double\n"
       "0 0 0 2 0 0 2 3 0 2 3 1 5 5 5\nLINES 2 7\n3 0 1 2\n2 2 3\nVERTICES 1 2\n1 4\n"},
      {"hex.vtk",
       "# vtk DataFile Version 3.0\nhex\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n"
       "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
       "CELL_TYPES 1\n12\n"},
      {"flat.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 2 0\nf 1 2 3\nf 1 3 4\n"},
      {"bad.vtk",
       "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
       "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n"},
      {"none.obj", "# nothing\n"}};
  for (const auto& [name, text] : meshes) {
    const auto path = dir.write(name, text);
    std::string wholeError, wholeLumpError;
    io::Mesh whole;
    std::vector<double> share;
    try {
      whole = io::readMeshFile(path);
      try {
        share = io::lumpedMeasure(whole, whole.positions, path);
      } catch (const InputError& e) {
        wholeLumpError = e.what();
      }
    } catch (const InputError& e) {
      wholeError = e.what();
    }
    for (const std::int64_t chunk : {std::int64_t{7}, io::kMeshChunk}) {
      SCOPED_TRACE(name + ", chunk " + std::to_string(chunk));
      io::MeshBlock mesh;
      try {
        mesh = io::readMeshBlock(path, *comm, io::allGroups, chunk);
      } catch (const InputError& e) {
        EXPECT_EQ(e.what(), wholeError);
        continue;
      }
      ASSERT_EQ(wholeError, "");
      const auto& block = mesh.network;
      const auto n = static_cast<std::int64_t>(whole.positions.size() / 3);
      const auto m = static_cast<std::int64_t>(whole.edgeLengths.size());
      EXPECT_EQ(block.whole.numNodes, n);
      EXPECT_EQ(block.whole.numLinks, m);
      EXPECT_EQ(block.firstNode, blockStart(n, comm->getSize(), comm->getRank()));
      EXPECT_EQ(block.firstLink, blockStart(m, comm->getSize(), comm->getRank()));
      EXPECT_EQ(block.positions, sliceOf(whole.positions, n, 3, *comm));
      EXPECT_EQ(block.linkNodes, sliceOf(whole.edges, m, 2, *comm));
      EXPECT_EQ(block.restLength, sliceOf(whole.edgeLengths, m, 1, *comm));
      EXPECT_EQ(block.whole.nodeGroups, whole.groups);
      EXPECT_EQ(mesh.cells.dimension, whole.cellDimension);
      try {
        // Rounds of one cell, or of all.
        const auto lumped = io::lumpedMeasure(mesh.cells, block, path, *comm,
                                              chunk == io::kMeshChunk ? io::kLumpRound : 1);
        ASSERT_EQ(wholeLumpError, "");
        EXPECT_EQ(lumped, sliceOf(share, n, 1, *comm));
      } catch (const InputError& e) {
        EXPECT_EQ(e.what(), wholeLumpError);
      }
    }
  }
  // The cases above that must fail do, whole.
  const auto errorOf = [&](const std::string& name) {
    try {
      const auto mesh = io::readMeshFile(dir.path() + "/" + name);
      io::lumpedMeasure(mesh, mesh.positions, name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("hex.vtk").find("other than tetrahedra"), std::string::npos);
  EXPECT_NE(errorOf("flat.obj").find("cell 1 (counting from 0) has zero area"), std::string::npos);
  EXPECT_NE(errorOf("bad.vtk").find("point index 4 is out of range"), std::string::npos);
  EXPECT_NE(errorOf("none.obj").find("the mesh has no points"), std::string::npos);
  EXPECT_NE(errorOf("rod.vtk").find("point 4 (counting from 0) belongs to no cell"),
            std::string::npos);
}

// A scene's meshes reach the ranks as blocks with the scene's keys applied as to the mesh read
// whole: scaled and shifted, lumped masses where a structure has a Mesh Density, the groups
// named by structure (only the pinned one's points kept), beside a structure of IBAMR files; errors
// as the whole's.
TEST(NetworkPart, ScenesOfMeshesReachTheRanksAsBlocks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part-mesh-scenes", *comm);
  dir.write("grid.vtk", tetrahedralGridVtk(5, false));
  dir.write("cloth.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0.1\nv 0 1 0\nv 2 0 0.3\nv 2 1 0\ng edge\nl 1 4\n"
            "g cloth\nf 1 2 3 4\nf 2 5 6 3\n");
  dir.write("a.vertex", "3\n0 0 0\n1 0 0\n2 0.5 0\n");
  dir.write("a.spring", "2\n0 1 1 1\n1 2 1 1\n");
  dir.write("mass.txt", [] {
    std::string m = "134\n";
    for (int k = 0; k < 134; ++k) m += std::to_string(0.5 + 0.0625 * k) + "\n";
    return m;
  }());
  const auto scene = [&](bool lumped, const std::string& sceneKeys) {
    const std::string clothKeys =
        lumped ? R"(<Parameter name="Mesh Density" type="double" value="0.5"/>)" : "";
    const std::string gridKeys =
        lumped ? R"(<Parameter name="Mesh Density" type="double" value="1000"/>)" : "";
    return dir.write("meshes.xml", test::sceneXml(R"xml(
      <ParameterList name="Scene">
        <ParameterList name="Structures">
          <ParameterList name="cloth">
            <Parameter name="Mesh File" type="string" value="cloth.obj"/>
            <Parameter name="Uniform Spring Stiffness" type="double" value="3"/>)xml" +
                                                  clothKeys + R"xml(
          </ParameterList>
          <ParameterList name="a">
            <Parameter name="Vertex File" type="string" value="a.vertex"/>
            <Parameter name="Spring File" type="string" value="a.spring"/>
          </ParameterList>
          <ParameterList name="grid">
            <Parameter name="Mesh File" type="string" value="grid.vtk"/>
            <Parameter name="Uniform Spring Stiffness" type="double" value="2"/>)xml" +
                                                  gridKeys + R"xml(
          </ParameterList>
        </ParameterList>
        <Parameter name="Length Scale Factor" type="double" value="0.3"/>
        <Parameter name="Position Shift" type="Array(double)" value="{1, -2, 0.5}"/>
        <ParameterList name="Effects"><ParameterList name="Pinned Nodes">
          <Parameter name="Mesh Groups" type="Array(string)" value="{cloth/edge}"/>
        </ParameterList></ParameterList>)xml" + sceneKeys +
                                                  R"(
      </ParameterList>)"));
  };
  const std::string massFile = R"(<Parameter name="Mass File" type="string" value="mass.txt"/>)";
  const std::string planar = R"(<Parameter name="Dimension" type="int" value="2"/>)";
  for (const auto& [lumped, sceneKeys] :
       {std::pair{true, std::string()}, std::pair{false, massFile}, std::pair{true, planar},
        std::pair{false, std::string()}}) {
    const auto path = scene(lumped, sceneKeys);
    EXPECT_EQ(expectReadAsWhole(path, dir.path(), *comm), "");
    const Scene read = loadScene(path, SceneOptions(), *comm);
    ASSERT_TRUE(read.block);
    EXPECT_EQ(read.block->whole.numNodes, 6 + 3 + 125);
    // The group pinned keeps its points, the other is listed by name.
    EXPECT_EQ(read.block->whole.nodeGroups.at("cloth/edge"), (std::vector<std::int64_t>{0, 3}));
    EXPECT_TRUE(read.block->whole.nodeGroups.at("cloth/cloth").empty());
  }
  // A degenerate cell, lumped; a point of the grid in no cell, lumped.
  dir.write("cloth.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_NE(expectReadAsWhole(scene(true, ""), dir.path(), *comm).find("cloth.obj: cell 0"),
            std::string::npos);
  dir.write("cloth.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_NE(expectReadAsWhole(scene(true, ""), dir.path(), *comm).find("point 2 (counting from 0)"),
            std::string::npos);
  dir.write("cloth.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  dir.write("grid.vtk", tetrahedralGridVtk(3, true));
  EXPECT_EQ(expectReadAsWhole(scene(true, ""), dir.path(), *comm), "");
  dir.write(
      "grid.vtk",
      "# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 nan 0\n");
  EXPECT_NE(expectReadAsWhole(scene(true, ""), dir.path(), *comm).find("grid.vtk:6"),
            std::string::npos);
}

Teuchos::ParameterList randomGenerator(int nodes, int neighbours, int seed) {
  Teuchos::ParameterList generator("Generator");
  generator.set("Type", "Random Network");
  generator.set("Number of Nodes", nodes);
  generator.set("Neighbours", neighbours);
  generator.set("Seed", seed);
  return generator;
}

/// Brute force: i, j and |x_i - x_j|^2 of the pairs (i, j), i < j, of `x`'s points whose i lies
/// in this rank's block, where either is among the other's k nearest (ties to the lower index).
std::vector<std::array<double, 3>> nearestPairsOf(const std::vector<double>& x, std::int64_t k,
                                                  const Comm& comm) {
  const auto n = static_cast<std::int64_t>(x.size() / 3);
  const std::int64_t first = blockStart(n, comm.getSize(), comm.getRank());
  const std::int64_t end = blockStart(n, comm.getSize(), comm.getRank() + 1);
  const auto squaredDistance = [&x](std::int64_t i, std::int64_t j) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
      sum += (x[3 * i + c] - x[3 * j + c]) * (x[3 * i + c] - x[3 * j + c]);
    return sum;
  };
  std::vector<std::array<double, 3>> pairs;
  for (std::int64_t p = 0; p < n; ++p) {
    std::vector<std::pair<double, std::int64_t>> byDistance;
    for (std::int64_t q = 0; q < n; ++q)
      if (q != p) byDistance.emplace_back(squaredDistance(p, q), q);
    std::sort(byDistance.begin(), byDistance.end());
    for (std::int64_t a = 0; a < k; ++a) {
      const auto [i, j] = std::minmax(p, byDistance[a].second);
      if (i >= first && i < end)
        pairs.push_back({static_cast<double>(i), static_cast<double>(j), squaredDistance(i, j)});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// A Random Network's links depend on all its points, yet no rank holds them all: each rank's
// block is the slice of the network one rank builds, bit for bit, on any number of ranks (more
// ranks than nodes too), and its links are the nearest neighbours brute force finds, even where
// a point's halo had to grow.
TEST(NetworkPart, ARandomNetworkIsBuiltInBlocksAsOneRankBuildsIt) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), ranks = comm->getSize();
  struct Case {
    int nodes, neighbours, seed;
    double spacing, maxStiffness, jitter, factor;
  };
  for (const Case& c :
       {Case{2, 1, 1, 1.0, 0.0, 0.0, 1.0}, Case{3, 5, 2, 1.0, 0.0, 0.1, 1.0},
        Case{40, 39, 3, 1.0, 0.0, 0.0, 1.0}, Case{300, 6, 4, 0.5, 1e3, 0.2, 0.8},
        Case{2000, 12, 5, 1.0, 0.0, 0.0, 1.0}, Case{5000, 3, 6, 2.0, 5e3, 0.05, 1.1}}) {
    auto generator = randomGenerator(c.nodes, c.neighbours, c.seed);
    generator.set("Spacing", c.spacing);
    generator.set("Maximum Stiffness", c.maxStiffness);
    generator.set("Position Jitter", c.jitter);
    generator.set("Rest Length Factor", c.factor);
    generator.validateParametersAndSetDefaults(*io::validGeneratorParameters());
    const Network whole = io::generateNetwork(generator);
    const NetworkBlock block = io::generateBlock(generator, *comm);
    SCOPED_TRACE(std::to_string(c.nodes) + " nodes, " + std::to_string(c.neighbours) +
                 " neighbours");
    EXPECT_EQ(block.whole.numNodes, whole.numNodes());
    EXPECT_EQ(block.whole.numLinks, whole.numLinks());
    EXPECT_EQ(block.firstNode, blockStart(whole.numNodes(), ranks, rank));
    ASSERT_EQ(block.firstLink, blockStart(whole.numLinks(), ranks, rank));
    const auto slice = [](const auto& of, std::int64_t first, std::int64_t count) {
      return std::vector(of.begin() + first, of.begin() + first + count);
    };
    const std::int64_t nodes = blockStart(whole.numNodes(), ranks, rank + 1) - block.firstNode;
    const std::int64_t links = blockStart(whole.numLinks(), ranks, rank + 1) - block.firstLink;
    EXPECT_EQ(block.positions, slice(whole.positions, 3 * block.firstNode, 3 * nodes));
    EXPECT_EQ(block.velocities, slice(whole.velocities, 3 * block.firstNode, 3 * nodes));
    EXPECT_EQ(block.masses, slice(whole.masses, block.firstNode, nodes));
    EXPECT_EQ(block.linkNodes, slice(whole.linkNodes, 2 * block.firstLink, 2 * links));
    EXPECT_EQ(block.stiffness, slice(whole.stiffness, block.firstLink, links));
    EXPECT_EQ(block.restLength, slice(whole.restLength, block.firstLink, links));
  }

  // Two dense clusters at the ends of a long box, and two points far from both just past the
  // slabs' boundaries of 2, 3 and 4 ranks: the halo a uniform density would need is far too
  // narrow for those two, whose halos must grow.
  int mostRounds = 0;
  for (const int k : {1, 2, 4, 9}) {
    std::mt19937_64 draw(static_cast<unsigned>(k));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> x(3 * 600);
    for (std::size_t a = 0; a < x.size(); a += 3) {
      x[a] = (a % 2 == 0 ? 0.05 : 7.7) + 0.25 * unit(draw);
      x[a + 1] = 0.1 * unit(draw);
      x[a + 2] = 0.1 * unit(draw);
    }
    x[3 * 100] = 4.01;
    x[3 * 377] = 8.0 / 3.0 + 0.01;
    const std::int64_t first = blockStart(600, ranks, rank);
    const std::vector<double> mine(x.begin() + 3 * first,
                                   x.begin() + 3 * blockStart(600, ranks, rank + 1));
    const auto found = io::nearestNeighbourPairs(mine, 600, k, 8.0, *comm);
    EXPECT_EQ(found.pairs, nearestPairsOf(x, k, *comm)) << k << " neighbours";
    mostRounds = std::max(mostRounds, found.haloRounds);
  }
  EXPECT_EQ(mostRounds > 1, ranks > 1);
}

// IBAMR's vertex and spring files reach the ranks as blocks, read by rank 0 a chunk of records
// at a time: the blocks side by side, and rank 0's warnings, are readNetwork's of the whole.
TEST(NetworkPart, IbamrFilesReachTheRanksAsBlocks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part-files", *comm);
  std::string vertices = "13 vertices\n";
  for (int k = 0; k < 13; ++k)
    vertices += std::to_string(0.25 * k) + " " + std::to_string(k % 3) + " " +
                std::to_string(0.5 * (k % 2)) + (k == 4 ? " 9 # a fourth value\n" : "\n");
  dir.write("net.vertex", vertices + "1 2 3\n");
  // Repeats of a pair far apart in the file (so on other ranks than its first), either way
  // round; springs from a node to itself; a force-function index; zero stiffness; more springs
  // than the count, and comments.
  std::string springs = "# springs\n22\n";
  for (int s = 0; s < 12; ++s)
    springs += std::to_string(s) + " " + std::to_string(s + 1) + " " + std::to_string(s % 4) +
               " 0.3" + (s == 7 ? " 2\n" : "\n");
  springs += "5 5 1 1\n1 0 8 1\n12 11 9 9\n0 12 1 2 # new\n2 3 1 1\n7 7 1 1\n";
  springs += "3 2 1 1\n12 0 4 4\n0 2 1 0.5\n9 10 1 1\n0 1 1 1\n";
  dir.write("net.spring", springs);
  const auto path = dir.write("files.xml", test::sceneXml(R"(
    <ParameterList name="Scene"><Parameter name="Vertex File" type="string" value="net.vertex"/>
      <Parameter name="Spring File" type="string" value="net.spring"/>
      <Parameter name="Length Scale Factor" type="double" value="2"/>
      <Parameter name="Node Mass" type="double" value="0.5"/>
    </ParameterList>)"));
  const Scene scene = loadScene(path, SceneOptions(), *comm);
  ASSERT_TRUE(scene.block);
  EXPECT_EQ(scene.network.numNodes(), 0);
  EXPECT_EQ(scene.block->numNodes(), blockStart(13, comm->getSize(), comm->getRank() + 1) -
                                         blockStart(13, comm->getSize(), comm->getRank()));
  std::vector<std::string> warnings;
  const Network expected = readNetwork(scene.params->sublist("Scene"), dir.path(), path, warnings);
  ASSERT_EQ(expected.numLinks(), 14);  // 22 less 2 to themselves and 6 repeats
  expectBlocksOf(scene, expected, *comm);
  if (comm->getRank() == 0) {
    EXPECT_EQ(scene.warnings, warnings);
    EXPECT_EQ(warnings.size(), 11u);  // 2 of the vertex file, 9 of the spring file
  }
}

// Hooke's mass and velocity files reach the ranks as blocks too, of a generated grid or of
// IBAMR files: their values, a planar run's word on the z it drops, and every error are those
// of readNetwork on the whole.
TEST(NetworkPart, MassAndVelocityFilesReachTheRanksAsBlocks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part-values", *comm);
  const auto write = [&](const std::string& name, int count, const std::string& bad, int at) {
    std::string text = "# " + name + "\n" + std::to_string(count) + "\n";
    for (int k = 0; k < 11; ++k) {
      if (k == at) {
        text += bad + "\n";
        continue;
      }
      text += name == "mass" ? std::to_string(0.5 + 0.125 * k) + "\n"
                             : std::to_string(0.25 * k) + " " + std::to_string(k % 3) + " " +
                                   std::to_string(k % 4 == 1 ? 0.5 : 0.0) + " # v\n";
    }
    dir.write(name + ".txt", text);
  };
  std::string vertices = "11\n";
  for (int k = 0; k < 11; ++k) vertices += std::to_string(k) + " " + std::to_string(k % 2) + "\n";
  dir.write("net.vertex", vertices);
  const auto scene = [&](const std::string& network, int dimension) {
    return dir.write("values.xml", test::sceneXml(R"(
      <ParameterList name="Scene">)" + network + R"(
        <Parameter name="Mass File" type="string" value="mass.txt"/>
        <Parameter name="Velocity File" type="string" value="velocity.txt"/>
        <Parameter name="Dimension" type="int" value=")" +
                                                  std::to_string(dimension) + R"("/>
      </ParameterList>)"));
  };
  const std::string files = R"(<Parameter name="Vertex File" type="string" value="net.vertex"/>)";
  const std::string grid = R"(<ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Chain"/>
      <Parameter name="Nodes X" type="int" value="11"/></ParameterList>)";
  const auto expectAsWhole = [&](const std::string& path) {
    return expectReadAsWhole(path, dir.path(), *comm);
  };
  for (const auto& network : {files, grid}) {
    for (int dimension : {3, 2}) {
      write("mass", 11, "0.75", -1);
      write("velocity", 11, "", -1);
      EXPECT_EQ(expectAsWhole(scene(network, dimension)), "");
    }
    // Each error on the last rank's share of the file, or in its count or past its end.
    const std::string path = scene(network, 3);
    const std::pair<int, std::string> badMasses[] = {
        {10, "-1"}, {9, "2 1 0.5"}, {8, "x"}, {10, "1\n1"}};
    for (const auto& [at, bad] : badMasses) {
      write("mass", 11, bad, at);
      EXPECT_NE(expectAsWhole(path), "") << bad;
    }
    write("mass", 12, "1", -1);
    EXPECT_NE(expectAsWhole(path).find("lists 12 masses but the scene has 11 nodes"),
              std::string::npos);
    write("mass", 11, "1", -1);
    write("velocity", 11, "1 2", 10);
    EXPECT_NE(expectAsWhole(path).find("exactly 3 values"), std::string::npos);
    write("velocity", 10, "", -1);
    EXPECT_NE(expectAsWhole(path), "");
  }
}

// Several structures, and cross springs between them, reach the ranks as blocks too: each
// structure's files are read into blocks of their own, then joined (io::joinBlocks) into the
// network's, so that on 2 and 3 ranks a rank's block straddles structures. Values, structures,
// rank 0's warnings and every error are readNetwork's of the whole.
TEST(NetworkPart, SeveralStructuresReachTheRanksAsBlocks) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  test::ScratchDir dir("network-part-structures", *comm);
  const auto vertices = [](int n, int at, const std::string& bad) {
    std::string text = std::to_string(n) + "\n";
    for (int k = 0; k < n; ++k)
      text += k == at ? bad + "\n"
                      : std::to_string(0.5 * k) + " " + std::to_string(k % 4) + " " +
                            std::to_string(0.25 * (k % 3)) + (k == 2 ? " 7 # extra\n" : "\n");
    return text;
  };
  std::string chain = "14\n";  // 12 springs along b, a repeat and a spring to itself
  for (int k = 0; k < 12; ++k)
    chain += std::to_string(k) + " " + std::to_string(k + 1) + " " + std::to_string(k % 3) + " " +
             std::to_string(0.5 + 0.125 * k) + "\n";
  chain += "3 2 1 1\n6 6 1 1\n";
  // Massive points on a's nodes, one given three times (a later line replaces the point), one
  // of no mass (none), one on no spring; on each of c's nodes, on no spring.
  const std::string goodMass = "6\n4 1 1\n0 2 0\n4 3 3\n1 0 1\n4 0.5 2 # last\n2 1 1\n";
  const auto writeFiles = [&](const std::string& bSprings, const std::string& aCross,
                              const std::string& cVertices, const std::string& aMass) {
    dir.write("a.mass", aMass);
    dir.write("a.vertex", vertices(5, -1, ""));
    dir.write("a.spring", "7\n0 1 1 1\n1 2 2 1\n2 3 0 1\n3 4 1 2\n1 0 5 5\n4 0 1 1\n2 2 1 1\n");
    dir.write("b.vertex", vertices(13, -1, ""));
    dir.write("b.spring", bSprings);
    dir.write("c.vertex", cVertices);
    dir.write("a.xspring", aCross);
    dir.write("c.xspring", "2\n18 0 1 1\n1 19 1 1.5\n");
    dir.write(
        "mass.txt", "20\n" + [] {
          std::string m;
          for (int k = 0; k < 20; ++k) m += std::to_string(0.5 + 0.0625 * k) + "\n";
          return m;
        }());
    dir.write(
        "velocity.txt", "20\n" + [] {
          std::string v;
          for (int k = 0; k < 20; ++k)
            v += "1 " + std::to_string(k % 5) + " " + (k % 2 ? "1" : "0") + "\n";
          return v;
        }());
  };
  const std::string goodCross =
      "7\n0 5 1 1\n4 17 2 0.5\n5 0 3 3\n18 19 0 1\n7 7 1 1\n19 3 1 2\n12 6 1 1 9 # more\n";
  const auto scene = [&](int dimension, bool valueFiles) {
    const std::string values = valueFiles ? R"(
        <Parameter name="Mass File" type="string" value="mass.txt"/>
        <Parameter name="Velocity File" type="string" value="velocity.txt"/>)"
                                          : R"(
        <Parameter name="Node Mass" type="double" value="0.25"/>)";
    return dir.write("structures.xml", test::sceneXml(R"xml(
      <ParameterList name="Scene">
        <ParameterList name="Structures">
          <ParameterList name="a">
            <Parameter name="Vertex File" type="string" value="a.vertex"/>
            <Parameter name="Spring File" type="string" value="a.spring"/>
            <Parameter name="Cross Spring File" type="string" value="a.xspring"/>
            <Parameter name="Massive Points File" type="string" value="a.mass"/>
          </ParameterList>
          <ParameterList name="b">
            <Parameter name="Vertex File" type="string" value="b.vertex"/>
            <Parameter name="Spring File" type="string" value="b.spring"/>
            <Parameter name="Uniform Spring Stiffness" type="double" value="2"/>
            <Parameter name="Uniform Boundary Mass Stiffness" type="double" value="3"/>
          </ParameterList>
          <ParameterList name="c">
            <Parameter name="Vertex File" type="string" value="c.vertex"/>
            <Parameter name="Cross Spring File" type="string" value="c.xspring"/>
            <Parameter name="Uniform Boundary Mass" type="double" value="0.75"/>
          </ParameterList>
        </ParameterList>
        <Parameter name="Length Scale Factor" type="double" value="0.5"/>
        <Parameter name="Position Shift" type="Array(double)" value="{1, -2, 3}"/>
      )xml" + values + R"(
        <Parameter name="Dimension" type="int" value=")" +
                                                      std::to_string(dimension) + R"("/>
      </ParameterList>)"));
  };
  writeFiles(chain, goodCross, vertices(2, -1, ""), goodMass);
  for (int dimension : {3, 2})
    for (bool valueFiles : {false, true}) {
      const auto path = scene(dimension, valueFiles);
      EXPECT_EQ(expectReadAsWhole(path, dir.path(), *comm), "");
      const Scene read = loadScene(path, SceneOptions(), *comm);
      ASSERT_TRUE(read.block);
      // 20 nodes and 5 massive points (3 of a's, 2 of c's); 5 springs of a's, 12 of b's, 5 of
      // a's cross springs, 2 of c's and 5 to massive points.
      EXPECT_EQ(read.block->whole.numNodes, 25);
      EXPECT_EQ(read.block->whole.numMassivePoints, 5);
      EXPECT_EQ(read.block->whole.numLinks, 29);
      if (comm->getRank() == 0) {
        EXPECT_GE(read.warnings.size(), 6u);
      }
      comm->barrier();
    }
  // Errors in the last structure's file, in a structure's springs (past its own nodes), in a
  // cross spring file (past all nodes), and a structure with no nodes.
  const auto path = scene(3, true);
  writeFiles(chain, goodCross, vertices(2, 1, "1 nan 2"), goodMass);
  EXPECT_NE(expectReadAsWhole(path, dir.path(), *comm).find("c.vertex"), std::string::npos);
  writeFiles(chain.substr(0, chain.size() - 8) + "6 13 1 1\n", goodCross, vertices(2, -1, ""),
             goodMass);
  EXPECT_NE(expectReadAsWhole(path, dir.path(), *comm).find("b.spring"), std::string::npos);
  writeFiles(chain, "2\n0 5 1 1\n3 20 1 1\n", vertices(2, -1, ""), goodMass);
  EXPECT_NE(expectReadAsWhole(path, dir.path(), *comm).find("a.xspring"), std::string::npos);
  writeFiles(chain, goodCross, vertices(2, -1, ""), "2\n0 1 1\n5 1 1\n");
  EXPECT_NE(expectReadAsWhole(path, dir.path(), *comm).find("a.mass:3"), std::string::npos);
  writeFiles(chain, goodCross, "0\n", goodMass);
  EXPECT_NE(expectReadAsWhole(path, dir.path(), *comm).find("structure 'c' lists no nodes"),
            std::string::npos);
}

// An effect's file of node records (anchors, point loads, targets) reaches the owners of its
// nodes, read by rank 0 a chunk at a time: every rank gets exactly the records of the nodes it
// owns, in file order and with their places in the file, and rank 0's warnings, or everyone's
// error, are those of one reader reading the whole file. The owners interleave (node 7k mod P),
// and the files hold more than two chunks' records, so that every rank reads from every chunk.
TEST(NetworkPart, NodeRecordFilesReachTheOwnersOfTheirNodes) {
  using Kind = io::RecordReader::Kind;
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int ranks = comm->getSize(), rank = comm->getRank();
  test::ScratchDir dir("network-part-node-records", *comm);
  constexpr std::int64_t kNodes = 1000, kRecords = 2 * RootStream::kChunk + 17;
  const auto owners = [&](const std::vector<std::int64_t>& nodes) {
    std::vector<int> owner(nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a)
      owner[a] = static_cast<int>((7 * nodes[a]) % ranks);
    return owner;
  };
  const auto fileOf = [&](Kind kind, const std::string& bad) {
    std::string text = "# records\n" + std::to_string(kRecords) + "\n";
    for (std::int64_t r = 0; r < kRecords; ++r) {
      const std::string node = std::to_string((r * 37) % kNodes);
      if (r == kRecords - 3 && !bad.empty())
        text += bad + "\n";
      else if (kind == Kind::Anchors)
        text += node + (r == 5 ? " 1 # a value beyond\n" : "\n");
      else if (kind == Kind::PointLoads)
        text += node + " " + std::to_string(r % 5) + " -1 0.5\n";
      else
        text += node + " " + std::to_string(r % 9) + (r % 2 ? " 0.25\n" : "\n");
    }
    return dir.write("records.txt", kind == Kind::PointLoads ? text : text + "1 2\n");
  };
  for (const Kind kind : {Kind::Anchors, Kind::PointLoads, Kind::Targets}) {
    for (const std::string bad : {"", "x 1 2 3"}) {
      const auto path = fileOf(kind, bad);
      // One reader reading the whole file, on every rank: what the ranks' shares must add up to.
      std::vector<double> whole;
      io::Warnings warnings, theirs;
      std::string error, theirError;
      int width = 0;
      try {
        io::RecordReader reader(path, kind, kNodes, &warnings);
        width = reader.width();
        whole.resize(width * reader.count());
        reader.read(reader.count(), whole.data());
        reader.finish();
      } catch (const InputError& e) {
        error = e.what();
      }
      try {
        io::OwnedRecords mine(path, kind, kNodes, *comm, owners, &theirs);
        mine.finish();
        ASSERT_EQ(mine.count(), kRecords);
        ASSERT_EQ(mine.width(), width);
        std::vector<double> expected;
        std::vector<std::int64_t> records;
        for (std::int64_t r = 0; r < kRecords; ++r)
          if ((7 * static_cast<std::int64_t>(whole[width * r])) % ranks == rank) {
            expected.insert(expected.end(), &whole[width * r], &whole[width * r] + width);
            records.push_back(r);
          }
        EXPECT_EQ(mine.values(), expected);
        EXPECT_EQ(mine.records(), records);
      } catch (const InputError& e) {
        theirError = e.what();
      }
      EXPECT_EQ(theirError, error);
      EXPECT_EQ(error.empty(), bad.empty());
      if (rank == 0 && error.empty()) {
        EXPECT_EQ(theirs, warnings);
        EXPECT_EQ(warnings.size(), kind == Kind::PointLoads ? 0u : kind == Kind::Anchors ? 2u : 1u);
      }
      comm->barrier();  // every rank has read the file before rank 0 writes the next
    }
  }
}

}  // namespace
