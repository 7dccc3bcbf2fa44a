// Readers and checks on inputs large in one direction (issue 39, items 7 and
// 9): each ran in quadratic time or memory once. They run under a ctest
// TIMEOUT (tests/CMakeLists.txt) and assert results and messages, not times;
// memory is the peak resident size the step added, from /proc/self/status.
#include "CliRun.h"
#include "LargeInputs.h"
#include "Parameters.h"
#include "Shapes.h"
#include "mesh/Errors.h"
#include "mesh/MeshCheck.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshRepair.h"
#include "mesh/MeshTopology.h"
#include "mesh/NearestPoints.h"
#include "mesh/Prepare.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace plush;
using plush::testing::runCommand;

namespace {

// Peak resident memory since the last resetPeakMemory(), in bytes.
long long peakMemory() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6)) * 1024;
  return -1;
}
void resetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }

const MeshProblem* problem(const MeshCheckReport& r, const std::string& kind) {
  for (const MeshProblem& p : r.problems)
    if (p.kind == kind) return &p;
  return nullptr;
}

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("plushlab-linear-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

// ---- readers ---------------------------------------------------------------------

TEST(LinearReaders, ObjVertexLineOfTenMillionNumbersTakesNoMemoryOfItsOwn) {
  // Its numbers were split into a vector of views: 16 bytes a number, 1.5 GB
  // at its peak for a 100 MB file.
  const std::string text = plush::testing::objLongVertexLine(10000000);
  resetPeakMemory();
  const long long before = peakMemory();
  const TriMesh mesh = readMeshFromMemory(text, "obj", "long.obj");
  EXPECT_LT(peakMemory() - before, static_cast<long long>(text.size()) / 2);
  EXPECT_EQ(mesh.numVertices(), 4);
  EXPECT_EQ(mesh.numTriangles(), 4);
}

TEST(LinearReaders, FileIsReadIntoOneAllocationOfItsSize) {
  // Appended to a growing string, a file of S bytes held up to 3 S / 2 while
  // the string doubled.
  const fs::path obj = writeTemp("long.obj", plush::testing::objLongVertexLine(10000000));
  const long long size = static_cast<long long>(fs::file_size(obj));
  resetPeakMemory();
  const long long before = peakMemory();
  EXPECT_EQ(readMesh(obj.string()).numVertices(), 4);
  EXPECT_LT(peakMemory() - before, size + size / 4);
  fs::remove(obj);
}

TEST(LinearReaders, ObjFaceLineOfMillionIndicesIsReadAndRefusedAsDegenerate) {
  // Its fan's edges have a million faces each: the component walk went
  // through all of them from each face.
  const TriMesh mesh = readMeshFromMemory(plush::testing::objFaceLine(1000000), "obj", "face.obj");
  EXPECT_EQ(mesh.numTriangles(), 999998);
  const MeshCheckReport r = checkMesh(mesh, "face.obj");
  const MeshProblem* degenerate = problem(r, "degenerate-face");
  ASSERT_NE(degenerate, nullptr) << r.text();
  EXPECT_EQ(degenerate->count, 499998);  // two of every four triangles repeat corner 1
  EXPECT_EQ(r.components, 1);
}

TEST(LinearReaders, OffFaceOfMillionCornersIsReadAndChecked) {
  // The fan's centre is the smaller end of a million edges: topology looked
  // each edge up among them.
  const TriMesh mesh =
      readMeshFromMemory(plush::testing::pyramidOverOnePolygonOff(1000000), "off", "pyramid.off");
  EXPECT_EQ(mesh.numTriangles(), 999998 + 1000000);
  EXPECT_EQ(mesh.sourceFace[999997], 0);  // the base's fan is face 0
  const MeshCheckReport r = checkMesh(mesh, "pyramid.off");
  EXPECT_FALSE(r.hasFatal()) << r.text();
  EXPECT_EQ(r.genus(), 0);
  // Every fan triangle's box holds the centre: too many pairs to test.
  const MeshProblem* unchecked = problem(r, "self-intersection-unchecked");
  ASSERT_NE(unchecked, nullptr) << r.text();
  EXPECT_EQ(unchecked->severity, Severity::Note);
  EXPECT_EQ(unchecked->example, "e.g. vertex 0 is shared by 1000000 faces");
  EXPECT_EQ(r.selfIntersections, -1);
}

// ---- topology and checks --------------------------------------------------------

TEST(LinearTopology, VertexOfMillionFaces) {
  const TriMesh cone = plush::testing::doubleCone(1000000);
  const MeshTopology topo = buildTopology(cone);
  EXPECT_EQ(topo.numEdges(), 3000000);
  EXPECT_EQ(topo.vertexNeighbours[0].size(), 1000000u);
  EXPECT_EQ(topo.vertexFaces[1].size(), 1000000u);
  for (int f : {0, 1, 999999, 1999999})
    for (int k = 0; k < 3; ++k) EXPECT_GE(topo.faceAcross[f][k], 0);
}

TEST(LinearTopology, EdgesAreNumberedInOrderOfFirstAppearance) {
  // The stages downstream see the same edge numbers as before the rewrite:
  // face by face, corner by corner, a new pair of ends gets the next number.
  TriMesh m = shapes::icosphere(3);
  std::mt19937 random(7);
  std::shuffle(m.triangles.begin(), m.triangles.end(), random);
  const MeshTopology topo = buildTopology(m);
  std::map<std::pair<int, int>, int> number;
  for (int f = 0; f < m.numTriangles(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto ends = std::minmax(m.triangles[f][k], m.triangles[f][(k + 1) % 3]);
      const int e = number.emplace(ends, static_cast<int>(number.size())).first->second;
      EXPECT_EQ(topo.faceEdges[f][k], e);
      EXPECT_EQ(topo.edges[e][0], ends.first);
      EXPECT_EQ(topo.edges[e][1], ends.second);
    }
  EXPECT_EQ(topo.numEdges(), static_cast<int>(number.size()));
}

TEST(LinearCheck, EdgeOfHundredThousandFacesIsReportedWithACountAndThreeFaces) {
  // It was checked in 10 s and reported as one line of 689 KB listing them all.
  const MeshCheckReport r = checkMesh(plush::testing::book(100000), "book.off");
  const MeshProblem* edge = problem(r, "non-manifold-edge");
  ASSERT_NE(edge, nullptr) << r.text();
  EXPECT_EQ(edge->example, "e.g. edge 0-1 is shared by 100000 faces (0, 1, 2, ...)");
  std::istringstream lines(r.refusal());
  for (std::string line; std::getline(lines, line);) EXPECT_LT(line.size(), 300u) << line;
  EXPECT_LT(r.text().size(), 1000u);
  EXPECT_EQ(r.components, 1);
}

TEST(LinearCheck, CylinderWithCapsOfTwentyThousandCornersIsCheckedAndPrepared) {
  // plushlab info took 103 s on it: the self-intersection test went through
  // the 4 10^8 pairs of fan triangles, the mirror-plane search through grid
  // cells that held every rim vertex.
  const TriMesh mesh =
      readMeshFromMemory(plush::testing::cylinderWithPolygonCapsOff(20000), "off", "cylinder.off");
  const MeshCheckReport r = checkMesh(mesh, "cylinder.off");
  EXPECT_FALSE(r.hasFatal()) << r.text();
  EXPECT_EQ(r.genus(), 0);
  ASSERT_NE(problem(r, "self-intersection-unchecked"), nullptr) << r.text();
  PrepareOptions options;
  options.checkSelfIntersections = false;
  options.mirror = CentreSeamMode::Bilateral;
  const PreparedMesh prepared = prepareMesh(mesh, "cylinder.off", options);
  EXPECT_EQ(prepared.mesh.numTriangles(), mesh.numTriangles());
  EXPECT_GE(prepared.mirrorPlanes, 2);  // a cylinder has many as good as each other
}

TEST(LinearCheck, ModelOfOneMirrorPlaneAndAVertexOfManyFacesIsMadeSymmetric) {
  // The pyramid is symmetric about x = y. Its mirror-plane search and the
  // symmetric surface's fan walk (std::find among a vertex's faces) were
  // quadratic in the base polygon's corners.
  const TriMesh mesh =
      readMeshFromMemory(plush::testing::pyramidOverOnePolygonOff(200000), "off", "pyramid.off");
  PrepareOptions options;
  options.checkSelfIntersections = false;
  options.mirror = CentreSeamMode::Bilateral;
  const PreparedMesh prepared = prepareMesh(mesh, "pyramid.off", options);
  ASSERT_TRUE(prepared.symmetry.has_value()) << prepared.symmetryRefusal;
  EXPECT_NEAR(std::abs(prepared.symmetry->plane.normal.x()), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(std::abs(prepared.symmetry->plane.normal.y()), std::sqrt(0.5), 1e-6);
}

TEST(LinearCheck, SelfIntersectionTestGivesUpOnItsBudgetAndFindsWithinIt) {
  const TriMesh sphere = shapes::icosphere(3);
  const SelfIntersection all = findSelfIntersections(sphere);
  EXPECT_FALSE(all.gaveUp);
  EXPECT_EQ(all.pairs, 0);
  EXPECT_GT(all.boxPairs, 0);
  EXPECT_LE(all.boxPairs, 10LL * sphere.numTriangles());
  const SelfIntersection spent = findSelfIntersections(sphere, all.boxPairs - 1);
  EXPECT_TRUE(spent.gaveUp);
  EXPECT_EQ(spent.pairs, 0);
  // Two spheres, one through the other: pairs found, the first in face order.
  TriMesh two = sphere;
  for (const auto& p : sphere.positions) two.positions.push_back(p + Eigen::Vector3d(1, 0, 0));
  for (const auto& t : sphere.triangles)
    two.triangles.push_back({t[0] + sphere.numVertices(), t[1] + sphere.numVertices(), t[2] + sphere.numVertices()});
  const SelfIntersection crossing = findSelfIntersections(two);
  EXPECT_FALSE(crossing.gaveUp);
  EXPECT_GT(crossing.pairs, 0);
  EXPECT_LT(crossing.exampleA, sphere.numTriangles());
  EXPECT_GE(crossing.exampleB, sphere.numTriangles());
}

// ---- nearest points ----------------------------------------------------------

TEST(LinearNearestPoints, AgreesWithBruteForceOnDenseCurvesAndClouds) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3000; ++i) {  // a dense arc, a cloud, and duplicates
    const double a = 1.5 * i / 3000;
    points.emplace_back(std::cos(a), std::sin(a), 0);
    points.emplace_back(u(random), u(random), u(random));
  }
  points.insert(points.end(), 20000, Eigen::Vector3d(0.5, 0.5, 0.5));
  const NearestPoints index(points);
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector3d p(u(random), u(random), 0.3 * u(random));
    const double maxDistance = q % 2 ? 0.05 : 10.0;
    int brute = -1;
    double best = maxDistance * maxDistance;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const double d = (points[i] - p).squaredNorm();
      if (d < best || (d == best && brute < 0)) best = d, brute = i;
    }
    const int found = index.nearest(p, maxDistance);
    ASSERT_EQ(found < 0, brute < 0) << q;
    if (found >= 0) {
      EXPECT_EQ((points[found] - p).squaredNorm(), best) << q;
    }
  }
  const int duplicate = index.nearest(Eigen::Vector3d(0.5, 0.5, 0.5), 1.0);
  ASSERT_GE(duplicate, 6000);
  EXPECT_EQ(points[duplicate], Eigen::Vector3d(0.5, 0.5, 0.5));
}

// ---- the command line -----------------------------------------------------------

TEST(LinearCli, OffWithTheCountsAndTheDataOnOneLineIsRead) {
  const fs::path off = writeTemp("one-line.off", "OFF 4 4 0 0 0 0 1 0 0 0 1 0 0 0 1 3 0 2 1 3 0 1 3 3 0 3 2 3 1 2 3\n");
  const auto run = runCommand(std::string(PLUSHLAB_EXE) + " info " + off.string());
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("vertices 4, triangles 4, edges 6"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("genus 0"), std::string::npos) << run.output;
}

TEST(LinearCli, NonManifoldEdgeOfHundredThousandFacesIsOneShortLine) {
  const TriMesh pages = plush::testing::book(100000);
  std::string text = "OFF\n" + std::to_string(pages.numVertices()) + " " + std::to_string(pages.numTriangles()) + " 0\n";
  for (const auto& p : pages.positions)
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const auto& t : pages.triangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  const fs::path off = writeTemp("book.off", text);
  const auto run = runCommand(std::string(PLUSHLAB_EXE) + " info " + off.string());
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.output.find("edge 0-1 is shared by 100000 faces (0, 1, 2, ...)"), std::string::npos) << run.output;
  EXPECT_LT(run.output.size(), 2000u);
}

TEST(LinearCli, DeeplyNestedParamsJsonIsRefusedBeforeItIsParsed) {
  // 10 MB of nested arrays took 725 MB to parse and was then refused as no object.
  const fs::path params = writeTemp("nested.json", plush::testing::nestedJson(1000000));
  const auto run = runCommand(std::string(PLUSHLAB_EXE) + " pattern " + std::string(PLUSH_TEST_DATA_DIR) +
                              "/cube.off -o " + (fs::temp_directory_path() / "plushlab-linear-out").string() +
                              " --params " + params.string());
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("plushlab-linear-nested.json: arrays and objects nest 1000000 levels deep, more than "
                            "the 64 a parameter file may (e.g. from line 1 on)"),
            std::string::npos)
      << run.output;
}

TEST(LinearParameters, NestingIsCheckedWithoutParsing) {
  const std::string text = "{\"alpha\": 1, \"x\": \"[[[[\", \"seam_edits\": " + plush::testing::nestedJson(100000) + "}";
  resetPeakMemory();
  const long long before = peakMemory();
  try {
    parametersFromJson(text, "p.json");
    ADD_FAILURE() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "p.json: arrays and objects nest 100001 levels deep, more than the 64 a parameter file may "
                           "(e.g. from line 1 on)");
  }
  EXPECT_LT(peakMemory() - before, 1 << 20);
  // Brackets inside strings do not count; 64 levels are fine for the check.
  EXPECT_NO_THROW(checkJsonDepth("{\"a\": \"[[[[[[\\\"[[[\"}", "p.json"));
  EXPECT_NO_THROW(checkJsonDepth(plush::testing::nestedJson(kMaxJsonDepth), "p.json"));
  EXPECT_THROW(checkJsonDepth(plush::testing::nestedJson(kMaxJsonDepth + 1), "p.json"), InvalidInput);
}
