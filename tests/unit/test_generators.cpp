#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hooke/core/error.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/network/network.hpp"

namespace {

using hooke::Network;

Teuchos::ParameterList validated(Teuchos::ParameterList generator) {
  generator.validateParametersAndSetDefaults(*hooke::io::validGeneratorParameters());
  return generator;
}

Network generate(const Teuchos::ParameterList& generator) {
  return hooke::io::generateNetwork(validated(generator));
}

Teuchos::ParameterList grid(const std::string& type, int nx, int ny, int nz) {
  Teuchos::ParameterList generator("Generator");
  generator.set("Type", type);
  generator.set("Nodes X", nx);
  generator.set("Nodes Y", ny);
  generator.set("Nodes Z", nz);
  return generator;
}

Teuchos::ParameterList randomNetwork(int numNodes, int neighbours, int seed) {
  Teuchos::ParameterList generator("Generator");
  generator.set("Type", "Random Network");
  generator.set("Number of Nodes", numNodes);
  generator.set("Neighbours", neighbours);
  generator.set("Seed", seed);
  return generator;
}

double linkLength(const Network& network, std::int64_t l) {
  const std::int64_t i = network.linkNodes[2 * l];
  const std::int64_t j = network.linkNodes[2 * l + 1];
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = network.positions[3 * i + axis] - network.positions[3 * j + axis];
    sum += d * d;
  }
  return std::sqrt(sum);
}

/// Each link as (lower node, higher node).
std::vector<std::pair<std::int64_t, std::int64_t>> undirectedLinks(const Network& network) {
  std::vector<std::pair<std::int64_t, std::int64_t>> links;
  for (std::int64_t l = 0; l < network.numLinks(); ++l) {
    const std::int64_t i = network.linkNodes[2 * l];
    const std::int64_t j = network.linkNodes[2 * l + 1];
    links.emplace_back(std::min(i, j), std::max(i, j));
  }
  return links;
}

bool hasDuplicateLinks(const Network& network) {
  auto links = undirectedLinks(network);
  std::sort(links.begin(), links.end());
  return std::adjacent_find(links.begin(), links.end()) != links.end();
}

void expectRestLengthsAreInitialLengths(const Network& network) {
  for (std::int64_t l = 0; l < network.numLinks(); ++l) {
    EXPECT_DOUBLE_EQ(network.restLength[l], linkLength(network, l)) << "link " << l;
  }
}

TEST(Generators, EveryParameterHasADefaultDocAndValidator) {
  const auto valid = hooke::io::validGeneratorParameters();
  const std::vector<std::string> keys = {"Type",
                                         "Nodes X",
                                         "Nodes Y",
                                         "Nodes Z",
                                         "Number of Nodes",
                                         "Spacing",
                                         "Stiffness",
                                         "Diagonal Stiffness",
                                         "Maximum Stiffness",
                                         "Neighbours",
                                         "Rest Length Factor",
                                         "Position Jitter",
                                         "Seed"};
  EXPECT_EQ(static_cast<std::size_t>(valid->numParams()), keys.size());
  for (const std::string& key : keys) {
    ASSERT_TRUE(valid->isParameter(key)) << key;
    EXPECT_FALSE(valid->getEntry(key).docString().empty()) << key;
    EXPECT_FALSE(valid->getEntry(key).validator().is_null()) << key;
  }
  EXPECT_EQ(valid->get<std::string>("Type"), "Lattice");
  EXPECT_EQ(valid->get<int>("Number of Nodes"), 500);
  EXPECT_EQ(valid->get<double>("Stiffness"), 100.0);
}

TEST(Generators, ValidParametersWriteToXml) {
  std::ostringstream xml;
  EXPECT_NO_THROW(
      Teuchos::writeParameterListToXmlOStream(*hooke::io::validGeneratorParameters(), xml));
  EXPECT_NE(xml.str().find("Random Network"), std::string::npos);
}

TEST(Generators, ValidatorsRejectBadValues) {
  const auto valid = hooke::io::validGeneratorParameters();
  const auto rejects = [&valid](const std::string& key, const auto& value) {
    Teuchos::ParameterList generator("Generator");
    generator.set(key, value);
    try {
      generator.validateParametersAndSetDefaults(*valid);
    } catch (const std::exception&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(rejects("Type", std::string("Mesh")));
  EXPECT_TRUE(rejects("Nodes X", 0));
  EXPECT_TRUE(rejects("Nodes Y", 2.5));
  EXPECT_TRUE(rejects("Number of Nodes", 1));
  EXPECT_TRUE(rejects("Spacing", 0.0));
  EXPECT_TRUE(rejects("Stiffness", -1.0));
  EXPECT_TRUE(rejects("Neighbours", 0));
  EXPECT_TRUE(rejects("Seed", -1));
  EXPECT_TRUE(rejects("Node Mass", 1.0));
  EXPECT_FALSE(rejects("Type", std::string("Random Network")));
  EXPECT_FALSE(rejects("Position Jitter", 0.0));
}

TEST(Generators, DefaultIsA10By10By10Lattice) {
  const Network network = generate(Teuchos::ParameterList("Generator"));
  EXPECT_EQ(network.numNodes(), 1000);
  EXPECT_EQ(network.numLinks(), 3 * 9 * 10 * 10);
  EXPECT_DOUBLE_EQ(network.lengthScale(), 9.0 * std::sqrt(3.0));
}

TEST(Generators, ChainRunsAlongX) {
  Teuchos::ParameterList generator = grid("Chain", 5, 7, 9);
  generator.set("Spacing", 0.5);
  generator.set("Stiffness", 30.0);
  generator.set("Diagonal Stiffness", 8.0);  // ignored by a chain
  const Network network = generate(generator);
  ASSERT_EQ(network.numNodes(), 5);
  ASSERT_EQ(network.numLinks(), 4);
  EXPECT_EQ(network.positions,
            (std::vector<double>{0, 0, 0, 0.5, 0, 0, 1, 0, 0, 1.5, 0, 0, 2, 0, 0}));
  EXPECT_EQ(network.linkNodes, (std::vector<std::int64_t>{0, 1, 1, 2, 2, 3, 3, 4}));
  EXPECT_EQ(network.stiffness, std::vector<double>(4, 30.0));
  EXPECT_EQ(network.restLength, std::vector<double>(4, 0.5));
  EXPECT_EQ(network.masses, std::vector<double>(5, 1.0));
  EXPECT_EQ(network.velocities, std::vector<double>(15, 0.0));
}

TEST(Generators, ClothCountsAndShearLinks) {
  Teuchos::ParameterList generator = grid("Cloth", 3, 4, 5);
  generator.set("Stiffness", 10.0);
  generator.set("Diagonal Stiffness", 2.0);
  const Network network = generate(generator);
  const std::int64_t axisLinks = 2 * 4 + 3 * 3;
  const std::int64_t diagonalLinks = 2 * (2 * 3);
  ASSERT_EQ(network.numNodes(), 12);
  ASSERT_EQ(network.numLinks(), axisLinks + diagonalLinks);
  for (std::int64_t k = 0; k < network.numNodes(); ++k) {
    EXPECT_EQ(network.positions[3 * k + 2], 0.0);
  }
  // Node 7 is ix = 1, iy = 2.
  EXPECT_EQ(network.positions[3 * 7], 1.0);
  EXPECT_EQ(network.positions[3 * 7 + 1], 2.0);
  for (std::int64_t l = 0; l < network.numLinks(); ++l) {
    const bool diagonal = l >= axisLinks;
    EXPECT_DOUBLE_EQ(linkLength(network, l), diagonal ? std::sqrt(2.0) : 1.0) << "link " << l;
    EXPECT_EQ(network.stiffness[l], diagonal ? 2.0 : 10.0) << "link " << l;
  }
  // The first cell's diagonals, in the documented order.
  EXPECT_EQ(network.linkNodes[2 * axisLinks], 0);
  EXPECT_EQ(network.linkNodes[2 * axisLinks + 1], 4);
  EXPECT_EQ(network.linkNodes[2 * axisLinks + 2], 1);
  EXPECT_EQ(network.linkNodes[2 * axisLinks + 3], 3);
  EXPECT_FALSE(hasDuplicateLinks(network));
  expectRestLengthsAreInitialLengths(network);
}

TEST(Generators, LatticeWithoutDiagonals) {
  const Network network = generate(grid("Lattice", 3, 4, 5));
  EXPECT_EQ(network.numNodes(), 60);
  EXPECT_EQ(network.numLinks(), 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4);
  // Node id = ix + nx (iy + ny iz): node 59 is the far corner.
  EXPECT_EQ(network.positions[3 * 59], 2.0);
  EXPECT_EQ(network.positions[3 * 59 + 1], 3.0);
  EXPECT_EQ(network.positions[3 * 59 + 2], 4.0);
  EXPECT_EQ(network.positions[3 * 13], 1.0);  // 13 = 1 + 3 * (0 + 4 * 1)
  EXPECT_EQ(network.positions[3 * 13 + 2], 1.0);
}

TEST(Generators, LatticeFaceDiagonalsAppearOnceEach) {
  Teuchos::ParameterList generator = grid("Lattice", 3, 4, 5);
  generator.set("Spacing", 2.0);
  generator.set("Diagonal Stiffness", 5.0);
  const Network network = generate(generator);
  const std::int64_t axisLinks = 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4;
  const std::int64_t faces = 2 * 3 * 5 + 2 * 4 * 4 + 3 * 3 * 4;
  ASSERT_EQ(network.numLinks(), axisLinks + 2 * faces);
  EXPECT_FALSE(hasDuplicateLinks(network));
  for (std::int64_t l = 0; l < network.numLinks(); ++l) {
    const bool diagonal = l >= axisLinks;
    EXPECT_DOUBLE_EQ(linkLength(network, l), diagonal ? 2.0 * std::sqrt(2.0) : 2.0) << "link " << l;
  }
  expectRestLengthsAreInitialLengths(network);
}

// The order generators.hpp documents, written out as the loops it describes: the grid builds
// each link from its index alone, and must come out in this order.
TEST(Generators, GridLinksComeInTheDocumentedOrder) {
  Teuchos::ParameterList generator = grid("Lattice", 4, 3, 5);
  generator.set("Stiffness", 2.0);
  generator.set("Diagonal Stiffness", 5.0);
  const Network network = generate(generator);
  const std::int64_t n[3] = {4, 3, 5}, stride[3] = {1, 4, 12};
  std::vector<std::int64_t> expected;
  const auto each = [&](auto visit) {
    for (std::int64_t iz = 0; iz < n[2]; ++iz)
      for (std::int64_t iy = 0; iy < n[1]; ++iy)
        for (std::int64_t ix = 0; ix < n[0]; ++ix)
          visit(ix + n[0] * (iy + n[1] * iz), std::array<std::int64_t, 3>{ix, iy, iz});
  };
  for (int axis = 0; axis < 3; ++axis)
    each([&](std::int64_t id, const std::array<std::int64_t, 3>& index) {
      if (index[axis] + 1 < n[axis]) expected.insert(expected.end(), {id, id + stride[axis]});
    });
  for (const auto& [u, v] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}})
    each([&, u = u, v = v](std::int64_t a, const std::array<std::int64_t, 3>& index) {
      if (index[u] + 1 < n[u] && index[v] + 1 < n[v])
        expected.insert(expected.end(),
                        {a, a + stride[u] + stride[v], a + stride[u], a + stride[v]});
    });
  EXPECT_EQ(network.linkNodes, expected);
  for (std::int64_t l = 0; l < network.numLinks(); ++l)
    EXPECT_EQ(network.stiffness[l], l < 3 * 3 * 5 + 4 * 2 * 5 + 4 * 3 * 4 ? 2.0 : 5.0);
}

// Every rank builds its block alone: side by side, the blocks are the whole, bit for bit (the
// jitter's draws skipped to each block's first node), over more ranks than nodes too.
TEST(Generators, BlocksOfAGridAreItsSlices) {
  Teuchos::ParameterList lattice = grid("Lattice", 5, 4, 3);
  lattice.set("Diagonal Stiffness", 5.0);
  lattice.set("Position Jitter", 0.2);
  lattice.set("Spacing", 0.3);
  lattice.set("Rest Length Factor", 0.7);
  Teuchos::ParameterList chain = grid("Chain", 2, 1, 1);
  chain.set("Position Jitter", 0.1);
  for (const auto& generator :
       {validated(lattice), validated(grid("Cloth", 6, 7, 1)), validated(chain)}) {
    const Network whole = hooke::io::generateNetwork(generator);
    for (int ranks : {1, 2, 3, 7}) {
      Network joined;
      for (int rank = 0; rank < ranks; ++rank) {
        const auto block = hooke::io::generateGridBlock(generator, ranks, rank);
        EXPECT_EQ(block.whole.numNodes, whole.numNodes());
        EXPECT_EQ(block.whole.numLinks, whole.numLinks());
        EXPECT_EQ(block.firstNode, joined.numNodes());
        EXPECT_EQ(block.firstLink, joined.numLinks());
        const auto append = [](auto& to, const auto& from) {
          to.insert(to.end(), from.begin(), from.end());
        };
        append(joined.positions, block.positions);
        append(joined.velocities, block.velocities);
        append(joined.masses, block.masses);
        append(joined.linkNodes, block.linkNodes);
        append(joined.stiffness, block.stiffness);
        append(joined.restLength, block.restLength);
      }
      EXPECT_EQ(joined.positions, whole.positions) << ranks << " ranks";
      EXPECT_EQ(joined.velocities, whole.velocities);
      EXPECT_EQ(joined.masses, whole.masses);
      EXPECT_EQ(joined.linkNodes, whole.linkNodes);
      EXPECT_EQ(joined.stiffness, whole.stiffness);
      EXPECT_EQ(joined.restLength, whole.restLength);
    }
  }
}

// A machine is asked to hold only its ranks' share: a grid of 10^9 nodes, far beyond this
// machine, is refused whole and built as one block of a million ranks on a thousand machines.
TEST(Generators, AMachineHoldsItsRanksShareOfAGrid) {
  const auto lattice = validated(grid("Lattice", 1000, 1000, 1000));
  try {
    hooke::io::generateGridBlock(lattice, 1, 0);
    ADD_FAILURE() << "a lattice of 10^9 nodes was built on one machine";
  } catch (const hooke::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs about"), std::string::npos) << e.what();
  }
  const auto block = hooke::io::generateGridBlock(lattice, 1000000, 7, 1e-3);
  EXPECT_EQ(block.whole.numNodes, 1000000000);
  EXPECT_EQ(block.whole.numLinks, 3 * 1000000 * std::int64_t{999});
  EXPECT_EQ(block.firstNode, 7000);
  ASSERT_EQ(block.numNodes(), 1000);
  // Node 7999 = 999 + 1000 (7 + 1000 0): the end of row y = 7 of the first plane.
  EXPECT_EQ(block.positions[3 * 999], 999.0);
  EXPECT_EQ(block.positions[3 * 999 + 1], 7.0);
  EXPECT_EQ(block.positions[3 * 999 + 2], 0.0);
}

TEST(Generators, LatticeOfOneLayerIsTheCloth) {
  Teuchos::ParameterList lattice = grid("Lattice", 4, 3, 1);
  Teuchos::ParameterList cloth = grid("Cloth", 4, 3, 7);
  lattice.set("Diagonal Stiffness", 1.0);
  cloth.set("Diagonal Stiffness", 1.0);
  const Network a = generate(lattice);
  const Network b = generate(cloth);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.linkNodes, b.linkNodes);
}

TEST(Generators, RestLengthFactorScalesInitialLengths) {
  Teuchos::ParameterList generator = grid("Cloth", 3, 3, 1);
  generator.set("Diagonal Stiffness", 1.0);
  generator.set("Rest Length Factor", 0.5);
  const Network network = generate(generator);
  for (std::int64_t l = 0; l < network.numLinks(); ++l) {
    EXPECT_DOUBLE_EQ(network.restLength[l], 0.5 * linkLength(network, l));
  }
}

TEST(Generators, JitterMovesNodesButNotRestLengths) {
  Teuchos::ParameterList generator = grid("Lattice", 4, 4, 4);
  generator.set("Spacing", 2.0);
  const Network straight = generate(generator);
  generator.set("Position Jitter", 0.1);
  const Network jittered = generate(generator);
  ASSERT_EQ(jittered.positions.size(), straight.positions.size());
  double largest = 0.0;
  for (std::size_t i = 0; i < straight.positions.size(); ++i) {
    largest = std::max(largest, std::abs(jittered.positions[i] - straight.positions[i]));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_LE(largest, 0.1 * 2.0);
  EXPECT_EQ(jittered.restLength, straight.restLength);
  EXPECT_EQ(jittered.linkNodes, straight.linkNodes);
}

TEST(Generators, RandomNetworkLinksEachNodeToItsNearestNeighbours) {
  const int numNodes = 400;
  const int k = 5;
  Teuchos::ParameterList generator = randomNetwork(numNodes, k, 3);
  generator.set("Spacing", 0.25);
  const Network network = generate(generator);
  ASSERT_EQ(network.numNodes(), numNodes);
  EXPECT_FALSE(hasDuplicateLinks(network));

  const double side = 0.25 * std::cbrt(static_cast<double>(numNodes));
  for (double x : network.positions) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, side);
  }
  std::set<std::pair<std::int64_t, std::int64_t>> links;
  std::vector<int> degree(numNodes, 0);
  for (const auto& link : undirectedLinks(network)) {
    EXPECT_NE(link.first, link.second);
    links.insert(link);
    ++degree[link.first];
    ++degree[link.second];
  }
  for (int p = 0; p < numNodes; ++p) {
    EXPECT_GE(degree[p], k) << "node " << p;
    // Brute force: the k nearest nodes must all be linked to p.
    std::vector<std::pair<double, std::int64_t>> byDistance;
    for (int q = 0; q < numNodes; ++q) {
      if (q != p) {
        double sum = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
          const double d = network.positions[3 * p + axis] - network.positions[3 * q + axis];
          sum += d * d;
        }
        byDistance.emplace_back(sum, q);
      }
    }
    std::sort(byDistance.begin(), byDistance.end());
    for (int i = 0; i < k; ++i) {
      const std::int64_t q = byDistance[i].second;
      EXPECT_EQ(links.count({std::min<std::int64_t>(p, q), std::max<std::int64_t>(p, q)}), 1u)
          << "node " << p << " is not linked to its neighbour " << q;
    }
  }
  EXPECT_EQ(network.stiffness, std::vector<double>(network.numLinks(), 100.0));
  expectRestLengthsAreInitialLengths(network);
}

// The links are exactly the pairs brute force finds, ties to the lower index, at any scale: at
// a Spacing of 1e-300 squared distances underflow to 0 and every point ties with every other
// (the search before this one stopped there after its first ring, most of its links wrong).
TEST(Generators, RandomNetworkLinksAreTheNearestPairsAtAnyScale) {
  for (const double spacing : {1e-300, 1e-162, 1.0, 1e150}) {
    Teuchos::ParameterList generator = randomNetwork(300, 6, 11);
    generator.set("Spacing", spacing);
    const Network network = generate(generator);
    const auto& x = network.positions;
    std::set<std::pair<std::int64_t, std::int64_t>> expected;
    for (std::int64_t p = 0; p < 300; ++p) {
      std::vector<std::pair<double, std::int64_t>> byDistance;
      for (std::int64_t q = 0; q < 300; ++q) {
        double sum = 0.0;
        for (int c = 0; c < 3; ++c)
          sum += (x[3 * p + c] - x[3 * q + c]) * (x[3 * p + c] - x[3 * q + c]);
        if (q != p) byDistance.emplace_back(sum, q);
      }
      std::sort(byDistance.begin(), byDistance.end());
      for (int a = 0; a < 6; ++a) expected.insert(std::minmax(p, byDistance[a].second));
    }
    const auto links = undirectedLinks(network);
    EXPECT_EQ(std::set(links.begin(), links.end()), expected) << "Spacing " << spacing;
    EXPECT_EQ(links.size(), expected.size());
  }
}

TEST(Generators, RandomNetworkWithMoreNeighboursThanNodesIsComplete) {
  const Network network = generate(randomNetwork(5, 10, 1));
  EXPECT_EQ(network.numLinks(), 5 * 4 / 2);
  EXPECT_FALSE(hasDuplicateLinks(network));
}

TEST(Generators, RandomNetworkLogUniformStiffness) {
  Teuchos::ParameterList generator = randomNetwork(300, 6, 4);
  generator.set("Stiffness", 10.0);
  generator.set("Maximum Stiffness", 1000.0);
  const Network network = generate(generator);
  const auto [lo, hi] = std::minmax_element(network.stiffness.begin(), network.stiffness.end());
  EXPECT_GE(*lo, 10.0);
  EXPECT_LE(*hi, 1000.0);
  // Log-uniform: about half the links lie below the geometric mean, 100.
  const auto below = std::count_if(network.stiffness.begin(), network.stiffness.end(),
                                   [](double s) { return s < 100.0; });
  EXPECT_GT(below, network.numLinks() / 3);
  EXPECT_LT(below, 2 * network.numLinks() / 3);
}

TEST(Generators, RandomNetworkRejectsAnEmptyLogUniformRange) {
  Teuchos::ParameterList generator = randomNetwork(20, 3, 1);
  generator.set("Stiffness", 0.0);
  generator.set("Maximum Stiffness", 5.0);
  EXPECT_THROW(generate(generator), hooke::InputError);
  generator.set("Stiffness", 10.0);
  EXPECT_THROW(generate(generator), hooke::InputError);
}

TEST(Generators, SameSeedSameNetworkOtherSeedOtherNetwork) {
  Teuchos::ParameterList generator = randomNetwork(200, 4, 7);
  generator.set("Maximum Stiffness", 1000.0);
  generator.set("Position Jitter", 0.05);
  const Network a = generate(generator);
  const Network b = generate(generator);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.linkNodes, b.linkNodes);
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.restLength, b.restLength);

  generator.set("Seed", 8);
  const Network c = generate(generator);
  EXPECT_NE(a.positions, c.positions);
  EXPECT_NE(a.stiffness, c.stiffness);

  Teuchos::ParameterList lattice = grid("Lattice", 3, 3, 3);
  lattice.set("Position Jitter", 0.1);
  const Network d = generate(lattice);
  lattice.set("Seed", 2);
  EXPECT_NE(d.positions, generate(lattice).positions);
}

TEST(NetworkCheck, AcceptsGeneratedNetworksAndNamesProblems) {
  const Network good = generate(grid("Chain", 4, 1, 1));
  EXPECT_NO_THROW(good.check("scene.xml"));

  const auto problem = [](Network network) {
    try {
      network.check("scene.xml");
    } catch (const hooke::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Network bad = good;
  bad.linkNodes[5] = 2;  // link 2 joins node 2 to itself
  EXPECT_EQ(problem(bad), "scene.xml: link 2 joins node 2 to itself");
  bad = good;
  bad.linkNodes[1] = 4;
  EXPECT_NE(problem(bad).find("link 0 refers to node 4"), std::string::npos) << problem(bad);
  bad = good;
  bad.masses[3] = 0.0;
  EXPECT_NE(problem(bad).find("node 3 has mass 0"), std::string::npos) << problem(bad);
  bad = good;
  bad.positions[4] = std::nan("");
  EXPECT_NE(problem(bad).find("node 1 has position y = nan"), std::string::npos) << problem(bad);
  bad = good;
  bad.stiffness[1] = -2.0;
  EXPECT_NE(problem(bad).find("link 1 has stiffness -2"), std::string::npos) << problem(bad);
  bad = good;
  bad.restLength[2] = -0.5;
  EXPECT_NE(problem(bad).find("link 2 has rest length -0.5"), std::string::npos) << problem(bad);
  bad = good;
  bad.velocities.pop_back();
  EXPECT_NE(problem(bad).find("11 velocity values, expected 12"), std::string::npos)
      << problem(bad);
  bad = good;
  bad.restLength.pop_back();
  EXPECT_NE(problem(bad).find("2 rest lengths, expected 3"), std::string::npos) << problem(bad);
}

TEST(NetworkCheck, LengthScaleIsTheBoundingBoxDiagonal) {
  Network network;
  EXPECT_EQ(network.lengthScale(), 0.0);
  network.positions = {1, 2, 3};
  EXPECT_EQ(network.lengthScale(), 0.0);
  network.positions = {1, 2, 3, 4, -2, 3, 0, 2, 3};
  EXPECT_DOUBLE_EQ(network.lengthScale(), std::sqrt(16.0 + 16.0));
}

}  // namespace
