// Meshes read as networks (io/mesh_files): each cell's edges once, lumped measures that add up
// to the mesh's length, area or volume, and every malformed file refused with its line.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "hooke/core/error.hpp"
#include "hooke/io/mesh_files.hpp"

namespace {

using hooke::io::lumpedMeasure;
using hooke::io::readMeshFile;

/// `text` written to a file named `name` in the test's folder; its path.
std::string meshFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

/// Succeeds when `message` contains `part`, and shows the whole message otherwise.
::testing::AssertionResult mentions(const std::string& message, const std::string& part) {
  if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not mention '" << part << "'";
}

std::string errorOf(const std::string& path) {
  try {
    const auto mesh = readMeshFile(path);
    lumpedMeasure(mesh, mesh.positions, path);
  } catch (const hooke::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

const char* kVtkHeader = "# vtk DataFile Version 3.0\nmesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";

// The unit cube split into five tetrahedra (a corner cut off at each of four corners, and the
// middle one), with one of its faces also given as two triangles, as mesh generators write the
// boundary beside the volume.
std::string cubeVtk() {
  return std::string(kVtkHeader) +
         "POINTS 8 float\n0 0 0  1 0 0  1 1 0  0 1 0\n0 0 1  1 0 1  1 1 1  0 1 1\n"
         "CELLS 7 31\n4 0 1 3 4\n4 1 2 3 6\n4 1 4 5 6\n4 3 4 6 7\n4 1 3 4 6\n"
         "3 0 1 2\n3 0 2 3\nCELL_TYPES 7\n10\n10\n10\n10\n10\n5\n5\n";
}

TEST(MeshFiles, ATetrahedralCubeHasItsEdgesOnceAndItsVolumeLumped) {
  const auto mesh = readMeshFile(meshFile("cube.vtk", cubeVtk()));
  ASSERT_EQ(mesh.positions.size(), 24u);
  // 12 cube edges, 6 face diagonals of the five-tetrahedron split, and the triangles' diagonal
  // (0, 2), which no tetrahedron has.
  ASSERT_EQ(mesh.edges.size(), 2u * 19u);
  for (std::size_t e = 0; e + 2 < mesh.edges.size(); e += 2) {
    EXPECT_LT(mesh.edges[e], mesh.edges[e + 1]);
    EXPECT_TRUE(mesh.edges[e] < mesh.edges[e + 2] ||
                (mesh.edges[e] == mesh.edges[e + 2] && mesh.edges[e + 1] < mesh.edges[e + 3]));
  }
  EXPECT_EQ(mesh.cellDimension, 3);
  const auto share = lumpedMeasure(mesh, mesh.positions, "cube.vtk");
  EXPECT_NEAR(std::accumulate(share.begin(), share.end(), 0.0), 1.0, 1e-15);
  // The corners of the middle tetrahedron (volume 1/3) carry more than the other four.
  EXPECT_NEAR(share[0], 1.0 / 24, 1e-15);
  EXPECT_NEAR(share[1], 3.0 / 24 + 1.0 / 12, 1e-15);
  // Scaled positions give a scaled volume.
  std::vector<double> doubled = mesh.positions;
  for (double& x : doubled) x *= 2;
  const auto big = lumpedMeasure(mesh, doubled, "cube.vtk");
  EXPECT_NEAR(std::accumulate(big.begin(), big.end(), 0.0), 8.0, 1e-14);
}

TEST(MeshFiles, AnObjSquareOfTrianglesWithIndicesOfEveryForm) {
  const auto path = meshFile("square.obj",
                             "# a unit square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
                             "vn 0 0 1\ng square\nf 1/1/1 2/1/1 3//1\nf -4 -2 -1  # relative\n");
  const auto mesh = readMeshFile(path);
  EXPECT_EQ(mesh.edges, (std::vector<std::int64_t>{0, 1, 0, 2, 0, 3, 1, 2, 2, 3}));
  EXPECT_EQ(mesh.cellDimension, 2);
  const auto share = lumpedMeasure(mesh, mesh.positions, path);
  EXPECT_EQ(share, (std::vector<double>{1.0 / 3, 1.0 / 6, 1.0 / 3, 1.0 / 6}));
}

TEST(MeshFiles, PolyDataLinesLumpTheirLength) {
  const auto path = meshFile("rod.vtk",
                             "# vtk DataFile Version 3.0\nrod\nASCII\n"
                             "DATASET POLYDATA\nPOINTS 3 double\n0 0 0 2 0 0 2 3 0\n"
                             "LINES 1 4\n3 0 1 2\nPOINT_DATA 3\n");
  const auto mesh = readMeshFile(path);
  EXPECT_EQ(mesh.edges, (std::vector<std::int64_t>{0, 1, 1, 2}));
  const auto share = lumpedMeasure(mesh, mesh.positions, path);
  EXPECT_EQ(share, (std::vector<double>{5.0 / 3, 5.0 / 3, 5.0 / 3}));
}

TEST(MeshFiles, MalformedMeshesAreRefusedWithTheirLine) {
  const std::string cube = cubeVtk();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = cube;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_TRUE(mentions(errorOf(meshFile("range.vtk", with("4 3 4 6 7", "4 3 4 6 8"))),
                       "range.vtk:12: point index 8 is out of range [0, 8)"));
  EXPECT_TRUE(mentions(errorOf(meshFile("type.vtk", with("10\n5\n5\n", "10\n5\n11\n"))),
                       "VTK cell type 11 is not one Hooke reads"));
  EXPECT_TRUE(mentions(errorOf(meshFile("nan.vtk", with("1 0 0  1 1 0", "1 nan 0  1 1 0"))),
                       "nan.vtk:6: a coordinate is not finite (found: 'nan')"));
  EXPECT_TRUE(mentions(errorOf(meshFile("binary.vtk", with("ASCII", "BINARY"))), "binary.vtk:3:"));
  EXPECT_TRUE(mentions(errorOf(meshFile("count.vtk", with("CELL_TYPES 7", "CELL_TYPES 6"))),
                       "CELL_TYPES lists 6 types for 7 CELLS"));
  EXPECT_TRUE(mentions(errorOf(meshFile("short.vtk", with("4 1 3 4 6\n", "3 1 3 4\n"))),
                       "a tetrahedron has 4 points, not 3"));
  EXPECT_TRUE(
      mentions(errorOf(meshFile("flat.vtk", with("4 1 3 4 6", "4 0 1 2 3"))), "has zero volume"));
  EXPECT_TRUE(mentions(
      errorOf(meshFile("hex.vtk", std::string(kVtkHeader) +
                                      "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 "
                                      "1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
                                      "CELL_TYPES 1\n12\n")),
      "other than tetrahedra"));
  EXPECT_TRUE(
      mentions(errorOf(meshFile("lonely.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\n")),
               "point 3 belongs to no cell"));
  EXPECT_TRUE(mentions(errorOf(meshFile("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
                       "zero.obj:4: expected a vertex index"));
  EXPECT_TRUE(mentions(errorOf(meshFile("ahead.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n")),
                       "ahead.obj:3: vertex index 3 is out of range: 2 vertices so far"));
  EXPECT_TRUE(mentions(errorOf(meshFile("mesh.stl", "solid x\n")), "legacy VTK file (.vtk) or a"));
}

}  // namespace
