// Tests of the mesh readers (src/mesh/MeshReader.h) on the fixtures in
// tests/data and on small in-memory files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "mesh/Errors.h"
#include "mesh/MeshReader.h"

#ifndef PLUSH_TEST_DATA_DIR
#error "PLUSH_TEST_DATA_DIR must be defined as the absolute path of tests/data"
#endif

namespace plush {
namespace {

std::string dataPath(const std::string& relative) {
  return std::string(PLUSH_TEST_DATA_DIR) + "/" + relative;
}

int distinctLabels(const TriMesh& mesh) {
  return static_cast<int>(std::set<int>(mesh.faceLabel.begin(), mesh.faceLabel.end()).size());
}

// Expects InvalidInput whose message contains every one of `words`.
void expectInvalid(const std::function<void()>& read, const std::vector<std::string>& words) {
  try {
    read();
    ADD_FAILURE() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    for (const auto& word : words)
      EXPECT_NE(message.find(word), std::string::npos)
          << "message '" << message << "' lacks '" << word << "'";
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message must be one line: " << message;
  }
}

void expectFileInvalid(const std::string& relative, const std::vector<std::string>& words) {
  std::vector<std::string> all = words;
  all.push_back(relative.substr(relative.rfind('/') + 1));  // the file name
  expectInvalid([&] { readMesh(dataPath(relative)); }, all);
}

TriMesh fromString(const std::string& text, const std::string& format) {
  return readMeshFromMemory(text, format, "memory." + format);
}

// Every triangle index is a valid vertex and the per-face arrays are complete.
void expectConsistent(const TriMesh& mesh) {
  ASSERT_EQ(mesh.faceLabel.size(), mesh.triangles.size());
  ASSERT_EQ(mesh.sourceFace.size(), mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int v : t) {
      EXPECT_GE(v, 0);
      EXPECT_LT(v, mesh.numVertices());
    }
}

// Signed volume: positive for a closed, outward-oriented mesh.
double signedVolume(const TriMesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
  return volume;
}

void expectTetra(const TriMesh& mesh) {
  expectConsistent(mesh);
  EXPECT_EQ(mesh.numVertices(), 4);
  EXPECT_EQ(mesh.numTriangles(), 4);
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NEAR(signedVolume(mesh), 1.0 / 6.0, 1e-12);
}

// ---- good fixtures -------------------------------------------------------------

TEST(Readers, CubeOff) {
  const TriMesh mesh = readMesh(dataPath("cube.off"));
  expectConsistent(mesh);
  EXPECT_EQ(mesh.numVertices(), 8);
  EXPECT_EQ(mesh.numTriangles(), 12);
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
  EXPECT_EQ(distinctLabels(mesh), 1);
  EXPECT_EQ(mesh.faceLabel[0], 0);
  EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-12);
}

TEST(Readers, CubeColoredOffHasTwoLabels) {
  const TriMesh mesh = readMesh(dataPath("cube_colored.off"));
  expectConsistent(mesh);
  EXPECT_EQ(mesh.numTriangles(), 12);
  EXPECT_EQ(distinctLabels(mesh), 2);
  EXPECT_EQ(mesh.faceLabel[0], 0);  // first colour seen
  EXPECT_EQ(mesh.faceLabel[3], 0);  // second quad has the same colour
  EXPECT_EQ(mesh.faceLabel[4], 1);  // sides
  EXPECT_EQ(mesh.faceLabel[11], 1);
}

TEST(Readers, TetraObjHasTwoMaterials) {
  const TriMesh mesh = readMesh(dataPath("tetra.obj"));
  expectTetra(mesh);
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{0, 0, 1, 1}));
}

TEST(Readers, TetraAsciiPly) {
  const TriMesh mesh = readMesh(dataPath("tetra_ascii.ply"));
  expectTetra(mesh);
  EXPECT_EQ(distinctLabels(mesh), 1);
}

TEST(Readers, TetraBinaryPlyFaceColours) {
  const TriMesh mesh = readMesh(dataPath("tetra_binary.ply"));
  expectTetra(mesh);
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{0, 0, 1, 1}));
}

TEST(Readers, TetraAsciiStlIsWelded) {
  const TriMesh mesh = readMesh(dataPath("tetra_ascii.stl"));
  expectTetra(mesh);
  EXPECT_EQ(distinctLabels(mesh), 1);
}

TEST(Readers, TetraBinaryStlIsWelded) {
  const TriMesh mesh = readMesh(dataPath("tetra_binary.stl"));
  expectTetra(mesh);
}

TEST(Readers, ExtensionIsCaseInsensitive) {
  const TriMesh a = readMeshFromMemory("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ".OFF", "x");
  EXPECT_EQ(a.numTriangles(), 1);
}

// ---- syntactically valid files that later checks reject ------------------------

TEST(Readers, ValidButBadMeshesAreRead) {
  const TriMesh nanMesh = readMesh(dataPath("bad/nan.off"));
  EXPECT_EQ(nanMesh.numTriangles(), 4);
  EXPECT_TRUE(std::isnan(nanMesh.positions[3].z()));
  EXPECT_EQ(readMesh(dataPath("bad/nonmanifold_edge.off")).numTriangles(), 5);
  EXPECT_EQ(readMesh(dataPath("bad/open.off")).numTriangles(), 10);
  const TriMesh two = readMesh(dataPath("bad/two_components.off"));
  EXPECT_EQ(two.numVertices(), 8);
  EXPECT_EQ(two.numTriangles(), 8);
}

// ---- in-memory variants ----------------------------------------------------------

TEST(Readers, OffKeywordAndCountsOnOneLineWithComments) {
  const TriMesh mesh = fromString(
      "# comment\nOFF 4 2 0 # counts\n\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 3\n", "off");
  EXPECT_EQ(mesh.numTriangles(), 3);
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 0, 1}));
}

TEST(Readers, OffCountsAndDataOnOneLineAreWhitespaceSeparated) {
  // OFF is whitespace-separated: the data may follow the counts on their line
  // (it was refused: "expected the OFF keyword or the counts").
  const TriMesh mesh =
      fromString("OFF 4 2 0 0 0 0 1 0 0 1 1 0 0 1 0 4 0 1 2 3 3 0 2 3\n", "off");
  expectConsistent(mesh);
  EXPECT_EQ(mesh.positions[2], Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}, {0, 2, 3}}));
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 0, 1}));
  // Counts on the keyword's line or their own, the rest wrapped anywhere,
  // comments between values.
  const TriMesh wrapped =
      fromString("OFF\n4 2 0 0 0 0 1 0 # x\n0 1 1 0 0 1\n0 4 0 1 2 3 3\n0 2 3 # end\n", "off");
  EXPECT_EQ(wrapped.positions, mesh.positions);
  EXPECT_EQ(wrapped.triangles, mesh.triangles);
  // So written, a COFF vertex has r g b a; faces have no colour.
  const TriMesh coloured = fromString(
      "COFF 4 3 0  0 0 0 1 0 0 1  1 0 0 1 0 0 1  0 1 0 0 0 1 1  0 0 1 0 0 1 1  3 0 1 2  3 1 2 3  3 2 3 0\n", "off");
  EXPECT_EQ(coloured.positions[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(coloured.faceLabel, (std::vector<int>{0, 1, 1}));
}

TEST(Readers, OffOnOneLineCutShortIsTruncated) {
  expectInvalid([] { fromString("OFF 4 4 0 0 0 0 1 0 0 0 1 0 0 0 1 3 0 2 1 3 0 1 3 3 0 3 2 3 1 2\n", "off"); },
                {"memory.off", "truncated", "4 faces", "after 3 faces"});
  expectInvalid([] { fromString("OFF 3 1 0 0 0 0 1 0 0 0 1\n", "off"); },
                {"truncated", "3 vertices", "after 2 vertices"});
  expectInvalid([] { fromString("OFF 3 1 0 0 0 0 1 0 0 0 1 0 3 0 1 x\n", "off"); },
                {"line 1", "'x'", "face 0 vertex index"});
}

TEST(Readers, LongLinesAreWalkedNotSplit) {
  // Every value is still checked, on a vertex line of OFF or OBJ too.
  std::string off = "OFF\n3 1 0\n0 0 0";
  for (int i = 0; i < 1000; ++i) off += " 1";
  off += " z\n1 0 0\n0 1 0\n3 0 1 2\n";
  expectInvalid([&] { fromString(off, "off"); }, {"line 3", "'z'", "vertex 0"});
  std::string obj = "v 0 0 0";
  for (int i = 0; i < 1000; ++i) obj += " 1";
  expectInvalid([&] { fromString(obj + " z\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj"); },
                {"line 1", "'z'", "vertex 0"});
  const TriMesh fine = fromString(obj + "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj");
  EXPECT_EQ(fine.positions[0], Eigen::Vector3d(0, 0, 0));
}

TEST(Readers, CoffVertexColoursGiveMajorityLabels) {
  // Vertices 0,1 red, 2,3 blue: (0,1,2) has two red corners, (1,2,3) and
  // (2,3,0) two blue ones.
  const TriMesh mesh = fromString(
      "COFF\n4 3 0\n0 0 0 255 0 0\n1 0 0 255 0 0\n0 1 0 0 0 255\n0 0 1 0 0 255\n"
      "3 0 1 2\n3 1 2 3\n3 2 3 0\n",
      "off");
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{0, 1, 1}));
}

TEST(Readers, ObjNegativeIndicesAndSlashForms) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1\n"
      "v 1 1 0\n"
      "f -3/-3 -1/-1 -2/-2\n"  // = 2 4 3
      "f 1//1 2//1 4//1 3//1\n";
  const TriMesh mesh = fromString(obj, "obj");
  expectConsistent(mesh);
  EXPECT_EQ(mesh.numVertices(), 4);
  ASSERT_EQ(mesh.numTriangles(), 4);
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{1, 3, 2}));
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 1, 2, 2}));
}

TEST(Readers, ObjGroupsAreLabelsWithoutMaterials) {
  const TriMesh mesh =
      fromString("v 0 0 0\nv 1 0 0\nv 0 1 0\ng a\nf 1 2 3\ng b\nf 1 3 2\ng a\nf 2 1 3\n", "obj");
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{0, 1, 0}));
}

TEST(Readers, ObjBadIndicesNameTheLine) {
  expectInvalid([] { fromString("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "obj"); },
                {"memory.obj", "line 4", "0"});
  expectInvalid([] { fromString("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "obj"); },
                {"memory.obj", "line 4", "1 face uses", "1..3", "7"});
  expectInvalid([] { fromString("v 0 0 0\nf -1 -2 -3\n", "obj"); }, {"line 2", "-2"});
  expectInvalid([] { fromString("v 0 0 0\nv 1 0 0\nf 1 2\n", "obj"); }, {"at least 3"});
  expectInvalid([] { fromString("v 0 zero 0\n", "obj"); }, {"line 1", "'zero'"});
}

TEST(Readers, PlyBinaryBigEndianFromMemory) {
  std::string ply =
      "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\n"
      "property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nelement edge 1\nproperty list uchar int junk\nproperty short w\n"
      "element face 2\nproperty int flags\nproperty list uint8 uint32 vertex_indices\n"
      "end_header\n";
  auto putBig = [&ply](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) ply.push_back(static_cast<char>(b[n - 1 - i]));  // host LE
  };
  const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const unsigned char colour[4] = {10, 10, 20, 20};
  for (int v = 0; v < 4; ++v) {
    for (double c : xyz[v]) putBig(&c, sizeof c);
    for (int k = 0; k < 3; ++k) ply.push_back(static_cast<char>(colour[v]));
  }
  // edge: a list of 2 ints and a short, all skipped
  ply.push_back(2);
  const int32_t junk[2] = {7, 8};
  for (int32_t j : junk) putBig(&j, sizeof j);
  const int16_t w = -5;
  putBig(&w, sizeof w);
  // faces: flags, then a quad and a triangle
  const uint32_t quad[4] = {0, 1, 2, 3}, tri[3] = {0, 2, 3};
  const int32_t flags = 0;
  putBig(&flags, sizeof flags);
  ply.push_back(4);
  for (uint32_t i : quad) putBig(&i, sizeof i);
  putBig(&flags, sizeof flags);
  ply.push_back(3);
  for (uint32_t i : tri) putBig(&i, sizeof i);

  const TriMesh mesh = fromString(ply, "ply");
  expectConsistent(mesh);
  EXPECT_EQ(mesh.numVertices(), 4);
  EXPECT_EQ(mesh.positions[2], Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(mesh.numTriangles(), 3);
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 0, 1}));
  // Vertex colours only: (0,1,2) has two corners of colour 10, (0,2,3) two of 20.
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{0, 1, 1}));

  // Cut inside the second face: truncated, with the number of complete faces.
  expectInvalid([&] { fromString(ply.substr(0, ply.size() - 5), "ply"); },
                {"truncated", "2 faces", "after 1 face"});
}

TEST(Readers, PlyOutOfRangeIndexCountsFaces) {
  expectInvalid(
      [] {
        fromString(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 9\n3 5 1 -1\n",
            "ply");
      },
      {"2 faces use a vertex index outside 0..2", "e.g. face 1 uses 9"});
}

TEST(Readers, StlWeldsSharedCornersOnly) {
  // Two triangles sharing an edge: 4 distinct positions, -0 welded to 0.
  const TriMesh mesh = fromString(
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\n"
      "vertex 0 1 -0\nendloop\nendfacet\nendsolid s\n",
      "stl");
  EXPECT_EQ(mesh.numVertices(), 4);
  EXPECT_EQ(mesh.numTriangles(), 2);
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{1, 3, 2}));
}

TEST(Readers, UnparsableTokenIsQuotedAndEscaped) {
  expectInvalid([] { fromString("OFF\n3 1 0\n0 0 0\n1 \x01x 0\n0 1 0\n3 0 1 2\n", "off"); },
                {"memory.off", "line 4", "'\\x01x'"});
  expectInvalid(
      [] { fromString("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 " + std::string(100, 'z') + "\n", "off"); },
      {"line 5", "zzzzzzzzzzzzzzzzzzzz...'"});
}

TEST(Readers, FacesWithFewerThanThreeVertices) {
  expectInvalid([] { fromString("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n", "off"); },
                {"face 1", "at least 3"});
}

TEST(Readers, OffOutOfRangeIndices) {
  expectInvalid(
      [] { fromString("OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n3 0 1 2\n3 9 1 2\n", "off"); },
      {"memory.off: 2 faces use a vertex index outside 0..2, e.g. face 0 uses 3"});
}

TEST(Readers, ByteOrderMarkAndCrLfAreAccepted) {
  const TriMesh mesh =
      fromString("\xEF\xBB\xBFOFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "off");
  EXPECT_EQ(mesh.numTriangles(), 1);
}

TEST(Readers, AsciiPlyHugeCountIsTruncatedNotAllocated) {
  expectInvalid(
      [] {
        fromString(
            "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n",
            "ply");
      },
      {"truncated", "1000000000000 vertices", "after 2"});
}

TEST(Readers, MissingFileAndUnknownExtension) {
  expectInvalid([] { readMesh(dataPath("does_not_exist.off")); },
                {"does_not_exist.off", "cannot open file (No such file or directory)"});
  expectInvalid([] { readMesh(dataPath("bad/random.vtp")); },
                {"random.vtp", ".off", ".obj", ".ply", ".stl"});
}

// ---- bad fixtures that the reader rejects --------------------------------------

TEST(Readers, BadFilesThrowInvalidInput) {
  expectFileInvalid("bad/empty.off", {"empty"});
  expectFileInvalid("bad/truncated.off", {"truncated", "8 vertices", "after 4 vertices"});
  expectFileInvalid("bad/random.off", {});
  expectFileInvalid("bad/random.obj", {});
  expectFileInvalid("bad/random.ply", {"not a PLY file"});
  expectFileInvalid("bad/random.stl", {"truncated"});
}

TEST(Readers, HugeHeadersThrowTruncatedWithoutAllocatingTheirCounts) {
  // (its face line reads as a 4th vertex, as the header wants more vertices)
  expectFileInvalid("bad/huge_header.off", {"truncated", "1000000000000 vertices"});
  expectFileInvalid("bad/huge_header.ply", {"truncated", "1000000000000 vertices", "after 3"});
  expectFileInvalid("bad/huge_header.stl", {"truncated", "4000000000 facets", "after 2 facets"});
  // Binary PLY: a huge list length is rejected without reading item by item.
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement face 1\n"
      "property list uint int vertex_indices\nend_header\n";
  ply += std::string("\xff\xff\xff\xff", 4) + std::string(12, '\0');
  expectInvalid([&] { fromString(ply, "ply"); }, {"truncated", "1 face but", "after 0"});
}

}  // namespace
}  // namespace plush
