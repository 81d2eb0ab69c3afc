#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

namespace {

using hooke::InputError;
using hooke::io::PointLoadData;
using hooke::io::SpringData;
using hooke::io::TargetData;

// Succeeds when `message` contains every one of `parts`, and shows the whole message otherwise.
::testing::AssertionResult mentions(const std::string& message,
                                    std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure()
             << "'" << message << "' does not mention '" << part << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

// The message of the InputError that `read` throws; an empty string (and a failure) otherwise.
template <class Read>
std::string inputErrorOf(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError was thrown";
  return std::string();
}

std::string vertexError(const std::string& text) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readVertices(in, "net.vertex");
  });
}

std::string springError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readSprings(in, "net.spring", numNodes);
  });
}

std::string massError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readMasses(in, "net.mass", numNodes);
  });
}

std::string velocityError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readVelocities(in, "net.velocity", numNodes);
  });
}

std::string anchorError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readAnchors(in, "net.anchor", numNodes);
  });
}

std::string pointLoadError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readPointLoads(in, "net.load", numNodes);
  });
}

std::string targetError(const std::string& text, std::int64_t numNodes) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readTargets(in, "net.target", numNodes);
  });
}

std::string dampingError(const std::string& text, std::int64_t numLinks) {
  return inputErrorOf([&] {
    std::istringstream in(text);
    hooke::io::readLinkValues(in, "net.damping", numLinks, "damping");
  });
}

TEST(InputError, NamesFileLineMessageAndText) {
  EXPECT_STREQ(InputError::at("a.vertex", 7, "bad value", "1.5abc").what(),
               "a.vertex:7: bad value (found: '1.5abc')");
  EXPECT_STREQ(InputError::at("a.vertex", 7, "bad value").what(), "a.vertex:7: bad value");
  EXPECT_STREQ(InputError::at("scene.xml", 0, "no line").what(), "scene.xml: no line");
  EXPECT_STREQ(InputError::at("scene.xml", -3, "no line", "x").what(),
               "scene.xml: no line (found: 'x')");
}

TEST(InputError, TruncatesLongTextTo80Characters) {
  const std::string text = std::string(80, 'a') + std::string(40, 'b');
  EXPECT_EQ(std::string(InputError::at("f", 1, "m", text).what()),
            "f:1: m (found: '" + std::string(80, 'a') + "')");
}

TEST(ReadVertices, ParsesCommentsBlankLinesAndTwoValueLines) {
  std::istringstream in(
      "# an IBAMR vertex file\n"
      "\n"
      "  4   # vertices\n"
      "0 0 0\n"
      "\t1.5  -2e-3\t4\r\n"
      "   \n"
      "# comment only\n"
      "3 4 # 2-D vertex: z = 0\n"
      "+1E2 .5 -0\n");
  const std::vector<double> x = hooke::io::readVertices(in, "net.vertex");
  const std::vector<double> expected = {0, 0, 0, 1.5, -2e-3, 4, 3, 4, 0, 100, 0.5, -0.0};
  EXPECT_EQ(x, expected);
}

TEST(ReadVertices, AcceptsAnEmptyNetwork) {
  std::istringstream in("0\n# nothing else\n");
  EXPECT_TRUE(hooke::io::readVertices(in, "net.vertex").empty());
}

TEST(ReadVertices, RejectsAMissingOrBadCount) {
  EXPECT_TRUE(mentions(vertexError(""), {"net.vertex: ", "number of vertices"}));
  EXPECT_TRUE(mentions(vertexError("# only a comment\n\n"), {"net.vertex:2: ", "no data"}));
  EXPECT_TRUE(mentions(vertexError("abc\n"), {"net.vertex:1: ", "not an integer", "'abc'"}));
  EXPECT_TRUE(mentions(vertexError("\n2.5\n"), {"net.vertex:2: ", "not an integer", "'2.5'"}));
  EXPECT_TRUE(mentions(vertexError("-3\n"), {"net.vertex:1: ", "negative", "'-3'"}));
  EXPECT_TRUE(mentions(vertexError("99999999999999999999\n"),
                       {"net.vertex:1: ", "out of range", "'99999999999999999999'"}));
}

TEST(ReadVertices, RejectsTooFewLines) {
  EXPECT_TRUE(mentions(vertexError("3\n1 2 3\n# c\n4 5 6\n\n"),
                       {"net.vertex:5: ", "expected 3 vertices, file ends after 2"}));
}

// IBAMR's reading rules (IBStandardInitializer): '!' and '%' comment like '#', text after the
// count is ignored, and so are values and lines beyond the records, each with a warning.
TEST(ReadVertices, FollowsIbamrsRulesWithWarnings) {
  std::istringstream in(
      "2 vertices ! IBAMR writes this\n"
      "1 2 3 4 % a fourth value\n"
      "5 6 7\n"
      "8 9 10\n"
      "# and one more\n"
      "11 12 13\n");
  hooke::io::Warnings warnings;
  EXPECT_EQ(hooke::io::readVertices(in, "net.vertex", &warnings),
            (std::vector<double>{1, 2, 3, 5, 6, 7}));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_TRUE(mentions(warnings[0], {"net.vertex:2: ", "4 values", "x y z"}));
  EXPECT_TRUE(mentions(warnings[1], {"net.vertex:4: ", "2 data lines after the 2 vertices",
                                     "ignored (as IBAMR does)"}));
}

TEST(ReadVertices, RejectsLinesWithTooFewValues) {
  EXPECT_TRUE(mentions(vertexError("2\n1 2 3\n7\n"), {"net.vertex:3: ", "2 or 3", "'7'"}));
}

TEST(ReadVertices, RejectsNonNumericAndNonFiniteValues) {
  EXPECT_TRUE(mentions(vertexError("1\n1.5abc 2 3\n"), {"net.vertex:2: ", "'1.5abc'"}));
  EXPECT_TRUE(mentions(vertexError("1\n1 two 3\n"), {"net.vertex:2: ", "not a number", "'two'"}));
  EXPECT_TRUE(mentions(vertexError("1\n1 2 nan\n"), {"net.vertex:2: ", "not finite", "'nan'"}));
  EXPECT_TRUE(mentions(vertexError("1\n-inf 2 3\n"), {"net.vertex:2: ", "not finite", "'-inf'"}));
  EXPECT_TRUE(mentions(vertexError("1\n1 1e999 3\n"), {"net.vertex:2: ", "'1e999'"}));
}

TEST(ReadSprings, ParsesSpringsAndIgnoresExtraColumns) {
  std::istringstream in(
      "3 # springs\n"
      "0 1 10.0 1.0\n"
      "\n"
      "1 2 2.5e1 0.5 0 # IBAMR's force function index\n"
      "2 0 0 0 7 8 9\n");
  const SpringData springs = hooke::io::readSprings(in, "net.spring", 3);
  EXPECT_EQ(springs.nodes, (std::vector<std::int64_t>{0, 1, 1, 2, 2, 0}));
  EXPECT_EQ(springs.stiffness, (std::vector<double>{10, 25, 0}));
  EXPECT_EQ(springs.restLength, (std::vector<double>{1, 0.5, 0}));
}

TEST(ReadSprings, RejectsBadIndices) {
  EXPECT_TRUE(
      mentions(springError("1\n0 3 1 1\n", 3), {"net.spring:2: ", "out of range [0, 3)", "'3'"}));
  EXPECT_TRUE(
      mentions(springError("1\n-1 2 1 1\n", 3), {"net.spring:2: ", "out of range", "'-1'"}));
  EXPECT_TRUE(
      mentions(springError("1\n0 1.0 1 1\n", 3), {"net.spring:2: ", "not an integer", "'1.0'"}));
  EXPECT_TRUE(
      mentions(springError("1\n0 3.5 1 1\n", 9), {"net.spring:2: ", "not an integer", "'3.5'"}));
}

// As IBAMR: a spring from a node to itself exerts no force, a repeated pair keeps its first
// spring, a force-function index other than 0 is worth a word.
TEST(ReadSprings, SkipsSelfAndRepeatedSpringsAndWarnsAsIbamrDoes) {
  std::istringstream in(
      "5\n"
      "0 1 10 1\n"
      "2 2 10 1\n"
      "1 0 99 2\n"
      "1 2 5 1 3 0.5\n"
      "0 2 0 1\n");
  hooke::io::Warnings warnings;
  const SpringData springs = hooke::io::readSprings(in, "net.spring", 3, &warnings);
  EXPECT_EQ(springs.nodes, (std::vector<std::int64_t>{0, 1, 1, 2, 0, 2}));
  EXPECT_EQ(springs.stiffness, (std::vector<double>{10, 5, 0}));
  EXPECT_EQ(springs.restLength, (std::vector<double>{1, 1, 1}));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_TRUE(mentions(warnings[0], {"net.spring:3: ", "joins node 2 to itself", "no force"}));
  EXPECT_TRUE(mentions(
      warnings[1], {"net.spring:4: ", "joins nodes 1 and 0 again", "first on line 2", "skipped"}));
  EXPECT_TRUE(mentions(warnings[2], {"net.spring:5: ", "force-function index '3'", "linear"}));
}

TEST(ReadSprings, ShowsTheFirstFewWarningsOfAKindAndCountsTheRest) {
  std::string text = "6\n";
  for (int k = 0; k < 6; ++k) text += std::to_string(k) + " " + std::to_string(k) + " 1 1\n";
  std::istringstream in(text);
  hooke::io::Warnings warnings;
  EXPECT_TRUE(hooke::io::readSprings(in, "net.spring", 6, &warnings).nodes.empty());
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_TRUE(mentions(warnings[2], {"net.spring:4: ", "joins node 2 to itself"}));
  EXPECT_TRUE(mentions(warnings[3],
                       {"net.spring: ... and 3 more lines with a spring from a node to itself"}));
}

TEST(ReadSprings, RejectsBadStiffnessAndRestLength) {
  EXPECT_TRUE(mentions(springError("1\n0 1 -1 1\n", 2),
                       {"net.spring:2: ", "stiffness is negative", "'-1'"}));
  EXPECT_TRUE(mentions(springError("1\n0 1 1 -0.5\n", 2),
                       {"net.spring:2: ", "rest length is negative", "'-0.5'"}));
  EXPECT_TRUE(mentions(springError("1\n0 1 inf 1\n", 2), {"net.spring:2: ", "'inf'"}));
  EXPECT_TRUE(mentions(springError("1\n0 1 1 1x\n", 2), {"net.spring:2: ", "'1x'"}));
}

TEST(ReadSprings, RequiresTheRestLength) {
  EXPECT_TRUE(
      mentions(springError("1\n0 1 10\n", 2), {"net.spring:2: ", "at least 4", "'0 1 10'"}));
}

TEST(ReadSprings, RejectsTooFewLinesAndIgnoresExtraOnes) {
  EXPECT_TRUE(mentions(springError("2\n0 1 1 1\n", 2),
                       {"net.spring:2: ", "expected 2 springs, file ends after 1"}));
  // A 2007 IBAMR file announces 799 springs and holds 800; IBAMR reads 799.
  std::istringstream in("1\n0 1 1 1\n1 0 1 1\n");
  hooke::io::Warnings warnings;
  EXPECT_EQ(hooke::io::readSprings(in, "net.spring", 2, &warnings).stiffness.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(mentions(warnings[0], {"net.spring:3: ", "1 data line after the 1 spring"}));
}

TEST(ReadMasses, ParsesOneMassPerLine) {
  std::istringstream in("3\n1\n# heavy node\n2.5e3\n  0.125  \n");
  EXPECT_EQ(hooke::io::readMasses(in, "net.mass", 3), (std::vector<double>{1, 2500, 0.125}));
}

TEST(ReadMasses, RejectsBadFiles) {
  EXPECT_TRUE(mentions(massError("# masses\n2\n1\n1\n", 3),
                       {"net.mass:2: ", "lists 2 masses but the scene has 3 nodes", "'2'"}));
  EXPECT_TRUE(mentions(massError("2\n1\n0\n", 2), {"net.mass:3: ", "not positive", "'0'"}));
  EXPECT_TRUE(mentions(massError("2\n1\n-2\n", 2), {"net.mass:3: ", "not positive", "'-2'"}));
  EXPECT_TRUE(mentions(massError("1\n1 2\n", 1), {"net.mass:2: ", "exactly 1", "'1 2'"}));
  EXPECT_TRUE(mentions(massError("1\nheavy\n", 1), {"net.mass:2: ", "not a number", "'heavy'"}));
  EXPECT_TRUE(mentions(massError("2\n1\n", 2), {"net.mass:2: ", "expected 2 masses"}));
  EXPECT_TRUE(mentions(massError("1\n1\n1\n", 1), {"net.mass:3: ", "extra data", "'1'"}));
}

TEST(ReadVelocities, ParsesThreeValuesPerLine) {
  std::istringstream in("2\n1 2 3\n-1 0 0.5 # leftward\n");
  EXPECT_EQ(hooke::io::readVelocities(in, "net.velocity", 2),
            (std::vector<double>{1, 2, 3, -1, 0, 0.5}));
}

TEST(ReadVelocities, RejectsBadFiles) {
  EXPECT_TRUE(
      mentions(velocityError("3\n", 2),
               {"net.velocity:1: ", "lists 3 velocities but the scene has 2 nodes", "'3'"}));
  EXPECT_TRUE(mentions(velocityError("1\n1 2\n", 1), {"net.velocity:2: ", "exactly 3", "'1 2'"}));
  EXPECT_TRUE(
      mentions(velocityError("1\n1 2 3 4\n", 1), {"net.velocity:2: ", "exactly 3", "'1 2 3 4'"}));
  EXPECT_TRUE(mentions(velocityError("1\n1 NaN 3\n", 1), {"net.velocity:2: ", "'NaN'"}));
}

TEST(NetworkFiles, PathOverloadsReadFilesAndNameThePath) {
  const std::string dir = ::testing::TempDir();
  const std::string vertexPath = dir + "hooke_test_net.vertex";
  const std::string springPath = dir + "hooke_test_net.spring";
  const std::string massPath = dir + "hooke_test_net.mass";
  const std::string velocityPath = dir + "hooke_test_net.velocity";
  std::ofstream(vertexPath) << "2\n0 0 0\n1 0\n";
  std::ofstream(springPath) << "1\n0 1 5 1\n0 1 5 1\n";
  std::ofstream(massPath) << "2\n1\n2\n";
  std::ofstream(velocityPath) << "2\n0 0 0\n0 0 1\n";

  EXPECT_EQ(hooke::io::readVertexFile(vertexPath), (std::vector<double>{0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(hooke::io::readMassFile(massPath, 2), (std::vector<double>{1, 2}));
  EXPECT_EQ(hooke::io::readVelocityFile(velocityPath, 2), (std::vector<double>{0, 0, 0, 0, 0, 1}));
  hooke::io::Warnings warnings;
  EXPECT_EQ(hooke::io::readSpringFile(springPath, 2, &warnings).stiffness.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(mentions(warnings[0], {springPath + ":3: ", "after the 1 spring"}));

  const std::string missing = dir + "hooke_test_no_such_file.vertex";
  EXPECT_TRUE(mentions(inputErrorOf([&] { hooke::io::readVertexFile(missing); }),
                       {missing, "cannot open"}));
  EXPECT_TRUE(mentions(inputErrorOf([&] { hooke::io::readSpringFile(missing, 2); }),
                       {missing, "cannot open"}));
  EXPECT_TRUE(mentions(inputErrorOf([&] { hooke::io::readMassFile(missing, 2); }),
                       {missing, "cannot open"}));
  EXPECT_TRUE(mentions(inputErrorOf([&] { hooke::io::readVelocityFile(missing, 2); }),
                       {missing, "cannot open"}));
}

TEST(ReadAnchors, ParsesIndicesInFileOrderKeepingRepeats) {
  std::istringstream in(
      "# pinned nodes\n"
      "\n"
      "4 # anchors\n"
      "3\n"
      "\t0\r\n"
      "# the same node again is harmless\n"
      "3   # again\n"
      "\n"
      "+1\n");
  EXPECT_EQ(hooke::io::readAnchors(in, "net.anchor", 4), (std::vector<std::int64_t>{3, 0, 3, 1}));
}

TEST(ReadAnchors, AcceptsAnEmptyFileOfAnchors) {
  std::istringstream in("0\n");
  EXPECT_TRUE(hooke::io::readAnchors(in, "net.anchor", 0).empty());
}

TEST(ReadAnchors, RejectsABadCount) {
  EXPECT_TRUE(mentions(anchorError("", 3), {"net.anchor: ", "number of anchors"}));
  EXPECT_TRUE(mentions(anchorError("# c\ntwo\n", 3),
                       {"net.anchor:2: ", "number of anchors is not an integer", "'two'"}));
  EXPECT_TRUE(mentions(anchorError("-1\n", 3),
                       {"net.anchor:1: ", "number of anchors is negative", "'-1'"}));
}

TEST(ReadAnchors, RejectsTooFewLines) {
  EXPECT_TRUE(mentions(anchorError("3\n0\n\n1\n# end\n", 3),
                       {"net.anchor:5: ", "expected 3 anchors, file ends after 2"}));
}

TEST(ReadAnchors, IgnoresFurtherColumnsAndLinesAsIbamrDoes) {
  std::istringstream in("2 0 1\n0 1 # two\n2\n# more\n1\n");
  hooke::io::Warnings warnings;
  EXPECT_EQ(hooke::io::readAnchors(in, "net.anchor", 3, &warnings),
            (std::vector<std::int64_t>{0, 2}));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_TRUE(mentions(warnings[0], {"net.anchor:2: ", "2 values", "the node index"}));
  EXPECT_TRUE(mentions(warnings[1], {"net.anchor:5: ", "1 data line after the 2 anchors"}));
}

TEST(ReadAnchors, RejectsBadIndices) {
  EXPECT_TRUE(mentions(anchorError("1\n1.5\n", 3), {"net.anchor:2: ", "not an integer", "'1.5'"}));
  EXPECT_TRUE(mentions(anchorError("1\nfirst\n", 3), {"net.anchor:2: ", "'first'"}));
  EXPECT_TRUE(mentions(anchorError("2\n0\n3\n", 3),
                       {"net.anchor:3: ", "node index 3 is out of range [0, 3)", "'3'"}));
  EXPECT_TRUE(mentions(anchorError("1\n-1\n", 3),
                       {"net.anchor:2: ", "node index -1 is out of range [0, 3)", "'-1'"}));
}

TEST(ReadPointLoads, ParsesLoadsInFileOrderKeepingRepeats) {
  std::istringstream in(
      "# loads\n"
      "3\n"
      "\n"
      "2 0 0 -9.81 # gravity on node 2\n"
      "0\t1.5e2 -0.25 0\r\n"
      "# node 2 again: the loads add\n"
      "2 1 2 3\n");
  const PointLoadData loads = hooke::io::readPointLoads(in, "net.load", 3);
  EXPECT_EQ(loads.nodes, (std::vector<std::int64_t>{2, 0, 2}));
  EXPECT_EQ(loads.forces, (std::vector<double>{0, 0, -9.81, 150, -0.25, 0, 1, 2, 3}));
}

TEST(ReadPointLoads, RejectsBadFiles) {
  EXPECT_TRUE(mentions(pointLoadError("\n1.0\n", 3),
                       {"net.load:2: ", "number of point loads is not an integer", "'1.0'"}));
  EXPECT_TRUE(mentions(pointLoadError("2\n0 1 2 3\n", 3),
                       {"net.load:2: ", "expected 2 point loads, file ends after 1"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 1 2 3\n1 1 1 1\n", 3),
                       {"net.load:3: ", "extra data after the 1 point load", "'1 1 1 1'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 1 2\n", 3),
                       {"net.load:2: ", "exactly 4 values", "not 3", "'0 1 2'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 1 2 3 4\n", 3),
                       {"net.load:2: ", "exactly 4 values", "not 5", "'0 1 2 3 4'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 1 2N 3\n", 3),
                       {"net.load:2: ", "y force is not a number", "'2N'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 1 2 nan\n", 3),
                       {"net.load:2: ", "z force is not finite", "'nan'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n0 -inf 2 3\n", 3),
                       {"net.load:2: ", "x force is not finite", "'-inf'"}));
  EXPECT_TRUE(mentions(pointLoadError("2\n0 0 0 0\n3 0 0 1\n", 3),
                       {"net.load:3: ", "node index 3 is out of range [0, 3)", "'3'"}));
  EXPECT_TRUE(mentions(pointLoadError("1\n-2 0 0 1\n", 3),
                       {"net.load:2: ", "node index -2 is out of range [0, 3)", "'-2'"}));
}

TEST(ReadTargets, ParsesTwoAndThreeValueLines) {
  std::istringstream in(
      "# IBAMR target points\n"
      "3\n"
      "4 1e3 # no damping given: eta = 0\n"
      "\n"
      "0\t25 0.5\r\n"
      "# stiffness may be zero\n"
      "2 0 0\n");
  const TargetData targets = hooke::io::readTargets(in, "net.target", 5);
  EXPECT_EQ(targets.nodes, (std::vector<std::int64_t>{4, 0, 2}));
  EXPECT_EQ(targets.stiffness, (std::vector<double>{1000, 25, 0}));
  EXPECT_EQ(targets.damping, (std::vector<double>{0, 0.5, 0}));
}

TEST(ReadTargets, RejectsABadCountOrLineCount) {
  EXPECT_TRUE(mentions(targetError("# nothing\n", 3), {"net.target:1: ", "no data"}));
  EXPECT_TRUE(mentions(targetError("2\n0 1\n", 3),
                       {"net.target:2: ", "expected 2 targets, file ends after 1"}));
}

TEST(ReadTargets, RejectsBadLines) {
  EXPECT_TRUE(
      mentions(targetError("1\n0\n", 3), {"net.target:2: ", "2 or 3 values", "not 1", "'0'"}));
  EXPECT_TRUE(mentions(targetError("1\n0 stiff\n", 3),
                       {"net.target:2: ", "stiffness (kappa) is not a number", "'stiff'"}));
  EXPECT_TRUE(mentions(targetError("1\n0 1 NaN\n", 3),
                       {"net.target:2: ", "damping (eta) is not finite", "'NaN'"}));
  EXPECT_TRUE(mentions(targetError("1\n0 -5 1\n", 3),
                       {"net.target:2: ", "stiffness (kappa) is negative", "'-5'"}));
  EXPECT_TRUE(mentions(targetError("1\n0 5 -1e-3\n", 3),
                       {"net.target:2: ", "damping (eta) is negative", "'-1e-3'"}));
  EXPECT_TRUE(mentions(targetError("1\n3 5\n", 3),
                       {"net.target:2: ", "node index 3 is out of range [0, 3)", "'3'"}));
  EXPECT_TRUE(mentions(targetError("1\n-1 5\n", 3),
                       {"net.target:2: ", "node index -1 is out of range [0, 3)", "'-1'"}));
  EXPECT_TRUE(mentions(targetError("1\nx 5\n", 3),
                       {"net.target:2: ", "node index is not an integer", "'x'"}));
}

TEST(ReadTargets, KeepsANodesFirstTargetAndIgnoresExtrasAsIbamrDoes) {
  std::istringstream in("3 targets\n1 10\n# c\n2 10 0 7 % IBAMR ignores the 7\n\n1 20 1\n0 5\n");
  hooke::io::Warnings warnings;
  const TargetData targets = hooke::io::readTargets(in, "net.target", 3, &warnings);
  EXPECT_EQ(targets.nodes, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(targets.stiffness, (std::vector<double>{10, 10}));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_TRUE(mentions(warnings[0], {"net.target:4: ", "4 values"}));
  EXPECT_TRUE(
      mentions(warnings[1], {"net.target:6: ", "node 1 has a target on line 2", "skipped"}));
  EXPECT_TRUE(mentions(warnings[2], {"net.target:7: ", "1 data line after the 3 targets"}));
}

TEST(ReadBeams, ParsesIbamrsBeamLinesWithAndWithoutCurvature) {
  std::istringstream in(
      "3 # number of beams in file\n"
      "0 1 2 1.5 # idx1, idx2, idx3, bend rigidity\n"
      "1 2 3 2 0.1 -0.2 ! a 2-D curvature: cz = 0\n"
      "4 3 2 0 0.5 0.25 -1\n");
  hooke::io::Warnings warnings;
  const auto beams = hooke::io::readBeams(in, "net.beam", 5, &warnings);
  EXPECT_EQ(beams.nodes, (std::vector<std::int64_t>{0, 1, 2, 1, 2, 3, 4, 3, 2}));
  EXPECT_EQ(beams.rigidity, (std::vector<double>{1.5, 2, 0}));
  EXPECT_EQ(beams.curvature, (std::vector<double>{0, 0, 0, 0.1, -0.2, 0, 0.5, 0.25, -1}));
  EXPECT_TRUE(warnings.empty());
}

TEST(ReadBeams, RejectsBadLines) {
  const auto beamError = [](const std::string& text) {
    return inputErrorOf([&] {
      std::istringstream in(text);
      hooke::io::readBeams(in, "net.beam", 4);
    });
  };
  EXPECT_TRUE(mentions(beamError("1\n0 1 2\n"), {"net.beam:2: ", "at least 4", "'0 1 2'"}));
  EXPECT_TRUE(mentions(beamError("1\n0 1 4 1\n"), {"net.beam:2: ", "out of range [0, 4)", "'4'"}));
  EXPECT_TRUE(mentions(beamError("1\n0 1 2 -1\n"), {"net.beam:2: ", "rigidity is negative"}));
  EXPECT_TRUE(mentions(beamError("1\n0 1 2 1 0.5\n"),
                       {"net.beam:2: ", "incomplete curvature", "'0 1 2 1 0.5'"}));
  EXPECT_TRUE(mentions(beamError("1\n1 1 2 1\n"),
                       {"net.beam:2: ", "bends at node 1, which is also one of its ends"}));
  EXPECT_TRUE(mentions(beamError("1\n0 1 2 1 0 0 nan\n"), {"net.beam:2: ", "not finite"}));
  EXPECT_TRUE(mentions(beamError("2\n0 1 2 1\n"), {"expected 2 beams, file ends after 1"}));
}

TEST(ReadMassivePoints, ParsesIbamrsMassFileALaterLineReplacingAnEarlierOne) {
  std::istringstream in(
      "3 % massive points\n"
      "2 0.5 100\n"
      "0 1e-3 1e4 7 # a fourth value: ignored\n"
      "2 0.25 50\n");
  hooke::io::Warnings warnings;
  const auto points = hooke::io::readMassivePoints(in, "net.mass", 3, &warnings);
  EXPECT_EQ(points.nodes, (std::vector<std::int64_t>{2, 0}));
  EXPECT_EQ(points.mass, (std::vector<double>{0.25, 1e-3}));
  EXPECT_EQ(points.stiffness, (std::vector<double>{50, 1e4}));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_TRUE(mentions(warnings[0], {"net.mass:3: ", "4 values"}));
  EXPECT_TRUE(mentions(
      warnings[1], {"net.mass:4: ", "node 2 already has a massive point on line 2", "replaces"}));
}

TEST(ReadMassivePoints, RejectsBadLines) {
  const auto error = [](const std::string& text) {
    return inputErrorOf([&] {
      std::istringstream in(text);
      hooke::io::readMassivePoints(in, "net.mass", 2);
    });
  };
  EXPECT_TRUE(mentions(error("1\n0 1\n"), {"net.mass:2: ", "3 values (i mass kappa)"}));
  EXPECT_TRUE(mentions(error("1\n2 1 1\n"), {"net.mass:2: ", "out of range [0, 2)"}));
  EXPECT_TRUE(mentions(error("1\n0 -1 1\n"), {"net.mass:2: ", "mass is negative"}));
  EXPECT_TRUE(mentions(error("1\n0 1 -1\n"), {"net.mass:2: ", "stiffness (kappa) is negative"}));
}

TEST(ReadLinkValues, ParsesOneValuePerLink) {
  std::istringstream in(
      "# dashpot damping per link\n"
      "3\n"
      "0.5\n"
      "\n"
      "  0   # undamped\n"
      "1e2\r\n");
  EXPECT_EQ(hooke::io::readLinkValues(in, "net.damping", 3, "damping"),
            (std::vector<double>{0.5, 0, 100}));
}

TEST(ReadLinkValues, RejectsBadFiles) {
  EXPECT_TRUE(mentions(dampingError("", 2), {"net.damping: ", "number of damping values"}));
  EXPECT_TRUE(
      mentions(dampingError("# c\n3\n1\n1\n1\n", 2),
               {"net.damping:2: ", "lists 3 damping values but the scene has 2 links", "'3'"}));
  EXPECT_TRUE(
      mentions(dampingError("1\n1\n", 2),
               {"net.damping:1: ", "lists 1 damping value but the scene has 2 links", "'1'"}));
  EXPECT_TRUE(mentions(dampingError("2.0\n", 2),
                       {"net.damping:1: ", "number of damping values is not an integer", "'2.0'"}));
  EXPECT_TRUE(mentions(dampingError("2\n1\n", 2),
                       {"net.damping:2: ", "expected 2 damping values, file ends after 1"}));
  EXPECT_TRUE(mentions(dampingError("1\n1\n2\n", 1),
                       {"net.damping:3: ", "extra data after the 1 damping value", "'2'"}));
  EXPECT_TRUE(mentions(dampingError("2\n1\n1 2\n", 2),
                       {"net.damping:3: ", "exactly 1 damping value", "not 2", "'1 2'"}));
  EXPECT_TRUE(mentions(dampingError("2\n1\nlots\n", 2),
                       {"net.damping:3: ", "damping is not a number", "'lots'"}));
  EXPECT_TRUE(mentions(dampingError("2\n1\nnan\n", 2),
                       {"net.damping:3: ", "damping is not finite", "'nan'"}));
  EXPECT_TRUE(mentions(dampingError("2\n-0.1\n1\n", 2),
                       {"net.damping:2: ", "damping is negative", "'-0.1'"}));
}

// The effects' files are read a chunk at a time (RecordReader), each error naming the path.
TEST(RecordReader, NamesThePathOfEachFileItReads) {
  const std::string dir = ::testing::TempDir();
  const std::string anchorPath = dir + "hooke_test_net.anchor";
  std::ofstream(anchorPath) << "2\n0\n1\n";
  using Kind = hooke::io::RecordReader::Kind;
  EXPECT_TRUE(mentions(inputErrorOf([&] {
                         hooke::io::RecordReader reader(anchorPath, Kind::Anchors, 1, nullptr);
                         double anchor[2];
                         reader.read(2, anchor);
                       }),
                       {anchorPath + ":3: ", "out of range [0, 1)", "'1'"}));
  const std::string missing = dir + "hooke_test_no_such_file.anchor";
  for (const auto kind : {Kind::Anchors, Kind::PointLoads, Kind::Targets, Kind::Beams,
                          Kind::Damping, Kind::MassivePoints})
    EXPECT_TRUE(mentions(inputErrorOf([&] { hooke::io::RecordReader(missing, kind, 2, nullptr); }),
                         {missing, "cannot open"}));
}

// What RecordReader, by which rank 0 reads an effect's file of records a chunk at a time,
// makes of a file: the records (a repeated target's left out as its caller does, IBAMR keeping a
// node's first), the warnings, in order, or the error.
struct Streamed {
  std::vector<double> records;
  hooke::io::Warnings warnings;
  std::string error;
};

Streamed streamed(const std::string& path, hooke::io::RecordReader::Kind kind,
                  std::int64_t numNodes) {
  using Reader = hooke::io::RecordReader;
  Streamed out;
  try {
    Reader reader(path, kind, numNodes, &out.warnings);
    const int width = reader.width();
    std::vector<Reader::Repeat> repeats;
    std::map<std::int64_t, long> firstLine;
    std::map<std::int64_t, std::size_t> placeOf;  // a massive point's record, by node
    for (std::int64_t done = 0; done < reader.count(); done += 2) {
      const std::int64_t n = std::min<std::int64_t>(2, reader.count() - done);
      std::vector<double> chunk(width * n);
      reader.read(n, chunk.data());
      for (std::int64_t r = 0; r < n; ++r) {
        const double* record = &chunk[width * r];
        if (kind == Reader::Kind::Targets) {
          const auto node = static_cast<std::int64_t>(record[0]);
          const auto line = static_cast<long>(record[3]);
          if (const auto [first, isNew] = firstLine.emplace(node, line); !isNew) {
            repeats.push_back({done + r, node, 0, line, first->second});
            continue;
          }
        }
        if (kind == Reader::Kind::MassivePoints) {
          // A later line replaces the node's point in place; the repeat names the last line.
          const auto node = static_cast<std::int64_t>(record[0]);
          const auto line = static_cast<long>(record[3]);
          const auto [last, isNew] = firstLine.emplace(node, line);
          if (!isNew) {
            repeats.push_back({done + r, node, 0, line, last->second});
            last->second = line;
            std::copy(record + 1, record + 3, &out.records[placeOf[node] + 1]);
            continue;
          }
          placeOf[node] = out.records.size();
        }
        // A target's line is for its repeat's warning, compared with the warnings.
        out.records.insert(
            out.records.end(), record,
            record +
                (kind == Reader::Kind::Targets || kind == Reader::Kind::MassivePoints ? 3 : width));
      }
    }
    const auto shown = std::min<std::size_t>(repeats.size(), hooke::io::kWarningsShown);
    reader.finish(std::vector<Reader::Repeat>(repeats.begin(), repeats.begin() + shown),
                  static_cast<std::int64_t>(repeats.size()));
  } catch (const InputError& e) {
    out = Streamed{{}, {}, e.what()};
  }
  return out;
}

TEST(RecordReader, ReadsTheEffectsFilesAsTheWholeFileReadersDo) {
  using Kind = hooke::io::RecordReader::Kind;
  const std::string path = ::testing::TempDir() + "hooke_test_records.txt";
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  int compared = 0;
  const auto expectSame = [&](const Streamed& whole, Kind kind, std::int64_t numNodes) {
    const Streamed chunks = streamed(path, kind, numNodes);
    EXPECT_EQ(chunks.error, whole.error);
    EXPECT_EQ(chunks.warnings, whole.warnings);
    EXPECT_EQ(chunks.records, whole.records);
    ++compared;
  };
  const auto wholeOf = [&](auto read) {
    Streamed whole;
    try {
      std::ifstream in(path);
      read(in, whole);
    } catch (const InputError& e) {
      whole.error = e.what();
      whole.records.clear();
      whole.warnings.clear();
    }
    return whole;
  };
  for (const std::string text : {"4 # anchors\n3\n\t0\r\n# again\n3   # again\n\n+1\n", "0\n", "",
                                 "2 0 1\n0 1 # two\n2\n# more\n1\n", "3\n0\n\n1\n# end\n",
                                 "2\n0\n3\n", "1\n-1\n", "1\n1.5\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 for (const auto node : hooke::io::readAnchors(in, path, 4, &whole.warnings))
                   whole.records.push_back(static_cast<double>(node));
               }),
               Kind::Anchors, 4);
  }
  for (const std::string text :
       {"# loads\n3\n\n2 0 0 -9.81 # node 2\n0\t1.5e2 -0.25 0\r\n2 1 2 3\n", "\n1.0\n",
        "2\n0 1 2 3\n", "1\n0 1 2 3\n1 1 1 1\n", "1\n0 1 2\n", "1\n0 1 2N 3\n", "1\n0 1 2 nan\n",
        "2\n0 0 0 0\n3 0 0 1\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 const auto loads = hooke::io::readPointLoads(in, path, 3);
                 for (std::size_t l = 0; l < loads.nodes.size(); ++l) {
                   whole.records.push_back(static_cast<double>(loads.nodes[l]));
                   whole.records.insert(whole.records.end(), &loads.forces[3 * l],
                                        &loads.forces[3 * l] + 3);
                 }
               }),
               Kind::PointLoads, 3);
  }
  for (const std::string text :
       {"3 targets\n1 10\n# c\n2 10 0 7 % IBAMR ignores the 7\n\n1 20 1\n0 5\n",
        "# IBAMR target points\n3\n4 1e3 # eta = 0\n\n0\t25 0.5\r\n2 0 0\n",
        "6\n1 1\n1 2\n1 3\n1 4\n1 5\n0 6\n", "2\n0 1\n", "1\n0\n", "1\n0 -5 1\n", "1\n0 5 -1e-3\n",
        "1\n3 5\n", "1\nx 5\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 const auto targets = hooke::io::readTargets(in, path, 5, &whole.warnings);
                 for (std::size_t t = 0; t < targets.nodes.size(); ++t)
                   whole.records.insert(whole.records.end(),
                                        {static_cast<double>(targets.nodes[t]),
                                         targets.stiffness[t], targets.damping[t]});
               }),
               Kind::Targets, 5);
  }
  for (const std::string text :
       {"3 # beams\n0 1 2 1.5 # idx\n1 2 3 2 0.1 -0.2 ! 2-D\n4 3 2 0 0.5 0.25 -1\n",
        "2\n0 1 2 1 0 0 0 9\n1 2 3 1\n4 3 2 1\n", "1\n0 1 2\n", "1\n0 1 5 1\n", "1\n0 1 2 -1\n",
        "1\n0 1 2 1 0.5\n", "1\n1 1 2 1\n", "1\n0 1 2 1 0 0 nan\n", "2\n0 1 2 1\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 const auto beams = hooke::io::readBeams(in, path, 5, &whole.warnings);
                 for (std::size_t b = 0; b < beams.rigidity.size(); ++b) {
                   for (int a = 0; a < 3; ++a)
                     whole.records.push_back(static_cast<double>(beams.nodes[3 * b + a]));
                   whole.records.push_back(beams.rigidity[b]);
                   whole.records.insert(whole.records.end(), &beams.curvature[3 * b],
                                        &beams.curvature[3 * b] + 3);
                 }
               }),
               Kind::Beams, 5);
  }
  for (const std::string text :
       {"# dashpot damping per link\n3\n0.5\n\n  0   # undamped\n1e2\r\n", "", "# c\n4\n1\n",
        "1\n1\n", "2.0\n", "3\n1\n1\n", "3\n1\n1\n1\n2\n", "3\n1\n1 2\n1\n", "3\n1\nlots\n1\n",
        "3\n1\n-0.1\n1\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 whole.records = hooke::io::readLinkValues(in, path, 3, "damping");
               }),
               Kind::Damping, 3);
  }
  for (const std::string text :
       {"4 # massive points\n0 1 2\n2 0.5 0 # no spring\n\n0 3 4 % replaces the first\n0 5 6\n",
        "7\n1 1 1\n1 2 2\n1 3 3\n1 4 4\n1 5 5\n1 6 6\n1 7 7\n", "2\n0 1 2 9\n1 1 1\n# end\n",
        "1\n0 1\n", "1\n0 -1 1\n", "1\n0 1 -1\n", "1\n3 1 1\n", "1\n0 nan 1\n", "3\n0 1 1\n",
        "1\n0 1 1\n2 2 2\n"}) {
    write(text);
    expectSame(wholeOf([&](std::istream& in, Streamed& whole) {
                 const auto points = hooke::io::readMassivePoints(in, path, 3, &whole.warnings);
                 for (std::size_t p = 0; p < points.nodes.size(); ++p)
                   whole.records.insert(whole.records.end(), {static_cast<double>(points.nodes[p]),
                                                              points.mass[p], points.stiffness[p]});
               }),
               Kind::MassivePoints, 3);
  }
  EXPECT_EQ(compared, 54);
}

}  // namespace
