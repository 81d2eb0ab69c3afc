// Meshes read as networks (io/mesh_files): each cell's edges once, lumped measures that add up
// to the mesh's length, area or volume, and every malformed file refused with its line.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>
#include <utility>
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
         "CELLS 7 33\n4 0 1 3 4\n4 1 2 3 6\n4 1 4 5 6\n4 3 4 6 7\n4 1 3 4 6\n"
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

// The same cube in Gmsh's two ASCII formats, its nodes tagged 10, 20, ... 80 and the sections
// Hooke skips (physical names, entities) present.
std::string cubeMsh22() {
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"cube\"\n"
         "$EndPhysicalNames\n$Nodes\n8\n10 0 0 0\n20 1 0 0\n30 1 1 0\n40 0 1 0\n"
         "50 0 0 1\n60 1 0 1\n70 1 1 1\n80 0 1 1\n$EndNodes\n$Elements\n7\n"
         "1 4 2 1 1 10 20 40 50\n2 4 2 1 1 20 30 40 70\n3 4 2 1 1 20 50 60 70\n"
         "4 4 2 1 1 40 50 70 80\n5 4 2 1 1 20 40 50 70\n6 2 2 2 2 10 20 30\n"
         "7 2 2 2 2 10 30 40\n$EndElements\n";
}

std::string cubeMsh41() {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"the cube\"\n"
         "$EndPhysicalNames\n$Entities\n0 0 1 1\n1 0 0 0 1 1 0 0 0\n"
         "1 0 0 0 1 1 1 1 1 0\n$EndEntities\n$Nodes\n2 8 10 80\n3 1 0 5\n10\n20\n30\n40\n50\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n3 1 0 3\n60\n70\n80\n1 0 1\n1 1 1\n0 1 1\n"
         "$EndNodes\n$Elements\n2 7 1 7\n3 1 4 5\n1 10 20 40 50\n2 20 30 40 70\n"
         "3 20 50 60 70\n4 40 50 70 80\n5 20 40 50 70\n2 1 2 2\n6 10 20 30\n7 10 30 40\n"
         "$EndElements\n";
}

TEST(MeshFiles, GmshFilesInBothFormatsReadAsTheVtkCube) {
  const auto vtk = readMeshFile(meshFile("cube.vtk", cubeVtk()));
  for (const auto& [name, text] :
       {std::pair{"cube22.msh", cubeMsh22()}, std::pair{"cube41.msh", cubeMsh41()}}) {
    const auto mesh = readMeshFile(meshFile(name, text));
    EXPECT_EQ(mesh.positions, vtk.positions) << name;
    EXPECT_EQ(mesh.edges, vtk.edges) << name;
    EXPECT_EQ(mesh.cellDimension, 3) << name;
    // The physical groups: the tetrahedra's (named), and in 2.2 the triangles' (by tag).
    const std::vector<std::int64_t> all = {0, 1, 2, 3, 4, 5, 6, 7}, bottom = {0, 1, 2, 3};
    const std::string cube = std::string(name) == "cube22.msh" ? "cube" : "the cube";
    EXPECT_EQ(mesh.groups.at(cube), all) << name;
    if (std::string(name) == "cube22.msh") {
      EXPECT_EQ(mesh.groups.at("2"), bottom);
    }
    EXPECT_EQ(lumpedMeasure(mesh, mesh.positions, name), lumpedMeasure(vtk, vtk.positions, name))
        << name;
  }
  const auto with = [](std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
  };
  EXPECT_TRUE(
      mentions(errorOf(meshFile("tag.msh", with(cubeMsh22(), "1 40 50 70 80", "1 40 50 70 90"))),
               "tag.msh:24: node 90 is not among the mesh's $Nodes"));
  EXPECT_TRUE(mentions(
      errorOf(meshFile("order.msh", with(cubeMsh22(), "6 2 2 2 2 10 20 30", "6 9 2 2 2 10 20 30"))),
      "Gmsh element type 9 is not one Hooke reads"));
  EXPECT_TRUE(mentions(errorOf(meshFile("binary.msh", with(cubeMsh41(), "4.1 0 8", "4.1 1 8"))),
                       "binary.msh:2: Hooke reads Gmsh's ASCII files"));
  EXPECT_TRUE(mentions(errorOf(meshFile("old.msh", with(cubeMsh22(), "2.2 0 8", "1.0 0 8"))),
                       "formats 2.2 and 4.1"));
  EXPECT_TRUE(mentions(errorOf(meshFile("twice.msh", with(cubeMsh41(), "60\n70", "60\n10"))),
                       "node 10 is given twice"));
  EXPECT_TRUE(
      mentions(errorOf(meshFile("quote.msh", with(cubeMsh22(), "3 1 \"cube\"", "3 1 \"cube"))),
               "a physical name's closing quote is missing"));
  // Tags up to the largest a 64-bit integer holds, following each other.
  const auto top = readMeshFile(meshFile(
      "top.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n9223372036854775805 0 0 0\n"
      "9223372036854775806 1 0 0\n9223372036854775807 0 1 0\n$EndNodes\n$Elements\n1\n"
      "1 2 0 9223372036854775807 9223372036854775805 9223372036854775806\n$EndElements\n"));
  EXPECT_EQ(top.edges, (std::vector<std::int64_t>{0, 1, 0, 2, 1, 2}));
}

// Only the groups a scene pins keep their points (a physical volume names every point); the
// others are listed, empty, so that a wrong name is told what there is.
TEST(MeshFiles, OnlyTheGroupsAskedForKeepTheirPoints) {
  const auto tagTwo = [](const std::string& name) { return name == "2"; };
  const auto gmsh = readMeshFile(meshFile("cube22.msh", cubeMsh22()), tagTwo);
  EXPECT_EQ(gmsh.groups.at("2"), (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_TRUE(gmsh.groups.at("cube").empty());
  EXPECT_EQ(gmsh.edges, readMeshFile(meshFile("cube22.msh", cubeMsh22())).edges);
  const auto obj = readMeshFile(
      meshFile("groups.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng a b\nf 1 2 3\ng b\nf 1 3 4\n"),
      [](const std::string& name) { return name == "b"; });
  EXPECT_TRUE(obj.groups.at("a").empty());
  EXPECT_EQ(obj.groups.at("b"), (std::vector<std::int64_t>{0, 1, 2, 3}));
  // A group named only after its elements cannot be told apart from an unnamed one as they
  // come: asked for, it is refused rather than found empty.
  std::string late = cubeMsh22();
  const std::string names = "$PhysicalNames\n1\n3 1 \"cube\"\n$EndPhysicalNames\n";
  late.erase(late.find(names), names.size());
  late += names;
  const auto path = meshFile("late.msh", late);
  EXPECT_EQ(readMeshFile(path).groups.at("cube").size(), 8u);
  try {
    readMeshFile(path, [](const std::string& name) { return name == "cube"; });
    ADD_FAILURE() << "a group named after its elements was taken";
  } catch (const hooke::InputError& e) {
    EXPECT_TRUE(mentions(e.what(), "the group 'cube' is named in $PhysicalNames after its"));
  }
}

TEST(MeshFiles, VtkFiveOneOffsetsReadAsTheOlderLayout) {
  const auto vtk = readMeshFile(meshFile("cube.vtk", cubeVtk()));
  const auto mesh = readMeshFile(
      meshFile("cube51.vtk",
               "# vtk DataFile Version 5.1\nmesh\nASCII\nDATASET UNSTRUCTURED_GRID\n"
               "POINTS 8 float\n0 0 0  1 0 0  1 1 0  0 1 0\n0 0 1  1 0 1  1 1 1  0 1 1\n"
               "METADATA\nINFORMATION 0\n\nCELLS 8 26\nOFFSETS vtktypeint64\n"
               "0 4 8 12 16 20 23 26\nCONNECTIVITY vtktypeint64\n0 1 3 4 1 2 3 6 1 4 5 6 "
               "3 4 6 7 1 3 4 6 0 1 2 0 2 3\nCELL_TYPES 7\n10\n10\n10\n10\n10\n5\n5\n"));
  EXPECT_EQ(mesh.edges, vtk.edges);
  EXPECT_EQ(lumpedMeasure(mesh, mesh.positions, "cube51.vtk"),
            lumpedMeasure(vtk, vtk.positions, "cube.vtk"));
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
  // Each segment's length shared by its two ends.
  EXPECT_EQ(share, (std::vector<double>{1.0, 2.5, 1.5}));
}

// A grid of n^3 points, each cube cut into the six tetrahedra around its diagonal (Kuhn's),
// gives more than 2^20 edges of cells, so the reader makes its list unique on the way: the
// mesh's edges are still each once and sorted, as many as the grid has (its lines, one diagonal
// a square, one a cube), and the lumped volumes add up to the cube's.
TEST(MeshFiles, ALargeGridOfTetrahedraHasEachEdgeOnce) {
  constexpr int n = 34;
  const auto at = [](int i, int j, int k) { return std::to_string((i * n + j) * n + k); };
  std::string text = std::string(kVtkHeader) + "POINTS " + std::to_string(n * n * n) + " double\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        text += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "\n";
  constexpr int kCubes = (n - 1) * (n - 1) * (n - 1);
  text += "CELLS " + std::to_string(6 * kCubes) + " " + std::to_string(30 * kCubes) + "\n";
  const int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                           {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j)
      for (int k = 0; k + 1 < n; ++k)
        for (const auto& tet : kTets) {
          text += "4";
          for (const int corner : tet)  // a corner's bits: its offsets in i, j and k
            text += " " + at(i + (corner & 1), j + ((corner >> 1) & 1), k + (corner >> 2));
          text += "\n";
        }
  text += "CELL_TYPES " + std::to_string(6 * kCubes) + "\n";
  for (int c = 0; c < 6 * kCubes; ++c) text += "10\n";
  const auto mesh = readMeshFile(meshFile("grid.vtk", text));
  ASSERT_GT(36 * kCubes, 1 << 20);
  const std::size_t lines = 3 * n * n * (n - 1), squares = 3 * n * (n - 1) * (n - 1);
  EXPECT_EQ(mesh.edges.size(), 2 * (lines + squares + kCubes));
  bool sorted = true;
  for (std::size_t e = 2; e < mesh.edges.size(); e += 2)
    sorted = sorted && std::make_pair(mesh.edges[e - 2], mesh.edges[e - 1]) <
                           std::make_pair(mesh.edges[e], mesh.edges[e + 1]);
  EXPECT_TRUE(sorted);
  const auto share = lumpedMeasure(mesh, mesh.positions, "grid.vtk");
  EXPECT_NEAR(std::accumulate(share.begin(), share.end(), 0.0), kCubes, 1e-9 * kCubes);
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
  EXPECT_TRUE(mentions(
      errorOf(meshFile("short.vtk", with("4 1 3 4 6\n3 0 1 2", "3 1 3 4\n3 0 1 2")
                                        .replace(cube.find("CELLS 7 33"), 10, "CELLS 7 32"))),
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
               "point 3 (counting from 0) belongs to no cell"));
  EXPECT_TRUE(mentions(errorOf(meshFile("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
                       "zero.obj:4: expected a vertex index"));
  EXPECT_TRUE(mentions(errorOf(meshFile("ahead.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n")),
                       "ahead.obj:3: vertex index 3 is out of range: 2 vertices so far"));
  EXPECT_TRUE(mentions(errorOf(meshFile("size.vtk", with("CELLS 7 33", "CELLS 7 32"))),
                       "the cells hold 33 numbers, the list's size says 32"));
  EXPECT_TRUE(mentions(errorOf(meshFile("untyped.vtk", cube.substr(0, cube.find("CELL_TYPES")))),
                       "untyped.vtk:15: CELLS without CELL_TYPES"));
  EXPECT_TRUE(mentions(errorOf(meshFile("huge.vtk", with("POINTS 8", "POINTS 4000000000000"))),
                       "huge.vtk:5: the file says 4000000000000 points, more than its"));
  // The bytes its lines hold, each with its newline: a last line without one, and a byte-order
  // mark, are counted as they are read.
  const std::string huge = with("POINTS 8", "POINTS 4000000000000");
  const auto bytes = [](std::size_t n) { return " " + std::to_string(n) + " bytes can hold"; };
  EXPECT_TRUE(mentions(errorOf(meshFile("huge.vtk", huge)), bytes(huge.size())));
  EXPECT_TRUE(
      mentions(errorOf(meshFile("cut.vtk", huge.substr(0, huge.size() - 1))), bytes(huge.size())));
  EXPECT_TRUE(mentions(errorOf(meshFile("bom.vtk", "\xef\xbb\xbf" + huge)), bytes(huge.size())));
  EXPECT_TRUE(mentions(errorOf(meshFile("mesh.stl", "solid x\n")),
                       "legacy VTK file (.vtk), a Gmsh file (.msh) or a"));
}

}  // namespace
