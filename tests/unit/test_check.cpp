// The input check, orientation, normalisation and hole filling.
#include "Shapes.h"
#include "mesh/Errors.h"
#include "mesh/MeshCheck.h"
#include "mesh/MeshOrient.h"
#include "mesh/MeshReader.h"
#include "mesh/Prepare.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>

using namespace plush;

namespace {
bool hasProblem(const MeshCheckReport& r, const std::string& kind, Severity severity) {
  for (const auto& p : r.problems)
    if (p.kind == kind && p.severity == severity) return true;
  return false;
}

double signedVolume(const TriMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6;
  return v;
}

TriMesh twoTetrahedra() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {4, 6, 5}, {4, 5, 7}, {4, 7, 6}, {5, 6, 7}};
  return m;
}
}  // namespace

TEST(MeshCheck, ClosedSphereIsUsableWithGenusZero) {
  const MeshCheckReport r = checkMesh(shapes::icosphere(3), "sphere");
  EXPECT_FALSE(r.hasFatal()) << r.text();
  EXPECT_EQ(r.genus(), 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.selfIntersections, 0);
}

TEST(MeshCheck, TorusHasGenusOne) {
  const MeshCheckReport r = checkMesh(shapes::torus(2, 0.5, 40, 20), "torus");
  EXPECT_FALSE(r.hasFatal()) << r.text();
  EXPECT_EQ(r.genus(), 1);
}

TEST(MeshCheck, EmptyMeshIsRefused) {
  const MeshCheckReport r = checkMesh(TriMesh{}, "empty.off");
  EXPECT_TRUE(hasProblem(r, "empty", Severity::Fatal));
  EXPECT_NE(r.refusal().find("empty.off"), std::string::npos);
}

TEST(MeshCheck, NonFiniteCoordinateIsRefusedWithTheVertex) {
  TriMesh m = shapes::icosphere(1);
  m.positions[7].y() = std::nan("");
  const MeshCheckReport r = checkMesh(m, "nan.off");
  EXPECT_TRUE(hasProblem(r, "non-finite", Severity::Fatal));
  EXPECT_NE(r.refusal().find("vertex 7"), std::string::npos) << r.refusal();
}

// Coordinates of 1e80 crashed the skeleton (SIGFPE in GMP) though the check
// called the mesh usable (issue 39): beyond +-1e12 it is refused, naming a
// vertex, and prepareMesh throws before any CGAL call; 1e11 is still a mesh.
TEST(MeshCheck, CoordinatesBeyondTheRangeAreRefusedWithAVertex) {
  for (double scale : {1e80, 1e150, 1e13}) {
    TriMesh m = shapes::icosphere(2);
    for (auto& p : m.positions) p *= scale;
    const MeshCheckReport r = checkMesh(m, "huge.off");
    EXPECT_TRUE(hasProblem(r, "coordinate-range", Severity::Fatal)) << scale;
    EXPECT_NE(r.refusal().find("huge.off: its coordinates reach"), std::string::npos) << r.refusal();
    EXPECT_NE(r.refusal().find("e.g. vertex 0"), std::string::npos) << r.refusal();
    EXPECT_THROW(prepareMesh(m, "huge.off"), InvalidInput);
  }
  TriMesh big = shapes::icosphere(2);
  for (auto& p : big.positions) p *= 1e11;
  EXPECT_FALSE(checkMesh(big, "big.off").hasFatal());
}

TEST(MeshCheck, OpenMeshIsRefusedUnlessHolesMayBeFilled) {
  TriMesh m = shapes::icosphere(3);
  m.triangles.erase(m.triangles.begin() + 10);
  m.triangles.erase(m.triangles.begin() + 200);
  const MeshCheckReport refused = checkMesh(m, "open.off");
  EXPECT_TRUE(hasProblem(refused, "open-boundary", Severity::Fatal));
  EXPECT_EQ(refused.boundaryLoops, 2);
  EXPECT_EQ(refused.boundaryEdges, 6);
  EXPECT_NE(refused.refusal().find("--fill-holes"), std::string::npos);
  CheckOptions fill;
  fill.fillHoles = true;
  EXPECT_FALSE(checkMesh(m, "open.off", fill).hasFatal());
}

TEST(MeshCheck, SeveralComponentsAreRefused) {
  const MeshCheckReport r = checkMesh(twoTetrahedra(), "two.off");
  EXPECT_TRUE(hasProblem(r, "several-components", Severity::Fatal));
  EXPECT_EQ(r.components, 2);
}

TEST(MeshCheck, NonManifoldEdgeIsRefusedWithTheEdge) {
  TriMesh m = twoTetrahedra();
  m.positions.push_back({0.5, 0.5, -1});
  m.triangles.push_back({0, 1, 8});  // a third face on edge 0-1
  const MeshCheckReport r = checkMesh(m, "nm.off");
  EXPECT_TRUE(hasProblem(r, "non-manifold-edge", Severity::Fatal));
  EXPECT_NE(r.refusal().find("edge 0-1"), std::string::npos) << r.refusal();
}

TEST(MeshCheck, NonManifoldVertexIsRefused) {
  // Two tetrahedra sharing vertex 0 only.
  TriMesh m = twoTetrahedra();
  for (auto& t : m.triangles)
    for (int& v : t)
      if (v == 4) v = 0;
  for (auto& p : m.positions) p.x() = p.x() > 4 ? p.x() - 5 + 0 : p.x();
  m.positions[5] = {-1, 0, 0};
  m.positions[6] = {0, -1, 0};
  m.positions[7] = {0, 0, -1};
  const MeshCheckReport r = checkMesh(m, "bowtie.off");
  EXPECT_TRUE(hasProblem(r, "non-manifold-vertex", Severity::Fatal)) << r.text();
}

TEST(MeshCheck, DegenerateFaceIsRefused) {
  TriMesh m = shapes::icosphere(2);
  m.triangles[3][1] = m.triangles[3][0];
  EXPECT_TRUE(hasProblem(checkMesh(m, "deg.off"), "degenerate-face", Severity::Fatal));
}

TEST(MeshCheck, SelfIntersectionIsAWarning) {
  TriMesh m = shapes::icosphere(2);
  TriMesh other = shapes::icosphere(2);
  const int offset = m.numVertices();
  for (auto p : other.positions) m.positions.push_back(p + Eigen::Vector3d(0.5, 0, 0));
  for (auto t : other.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const MeshCheckReport r = checkMesh(m, "overlap.off");
  EXPECT_TRUE(hasProblem(r, "self-intersection", Severity::Warning)) << r.text();
  EXPECT_GT(r.selfIntersections, 0);
}

TEST(MeshOrient, RandomFlipsAndInsideOutAreRepaired) {
  TriMesh m = shapes::icosphere(3);
  const double volume = signedVolume(m);
  ASSERT_GT(volume, 0);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // inside out
  for (std::size_t f = 0; f < m.triangles.size(); f += 7) std::swap(m.triangles[f][1], m.triangles[f][2]);
  EXPECT_GT(orientOutward(m, "sphere"), 0);
  EXPECT_NEAR(signedVolume(m), volume, 1e-12);
  EXPECT_EQ(orientOutward(m, "sphere"), 0);
}

TEST(MeshOrient, MoebiusBandIsNotOrientable) {
  TriMesh m;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, twist = a / 2;
    const Eigen::Vector3d c(std::cos(a), std::sin(a), 0);
    const Eigen::Vector3d d = std::cos(twist) * c + std::sin(twist) * Eigen::Vector3d::UnitZ();
    m.positions.push_back(c + 0.3 * d);
    m.positions.push_back(c - 0.3 * d);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    // The last quad reconnects with the sides swapped: that is the twist.
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    m.triangles.push_back({a, b, d});
    m.triangles.push_back({a, d, c});
  }
  EXPECT_THROW(orientOutward(m, "moebius"), InvalidInput);
}

TEST(Prepare, NormalisesToUnitDiagonalAndKeepsSources) {
  TriMesh m = shapes::ellipsoid(3, 30, 10, 10);
  for (auto& p : m.positions) p += Eigen::Vector3d(100, -50, 7);
  const PreparedMesh prepared = prepareMesh(m, "e.off");
  Eigen::Vector3d lo = prepared.mesh.positions[0], hi = lo;
  for (const auto& p : prepared.mesh.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  EXPECT_NEAR((hi - lo).norm(), 1.0, 1e-12);
  EXPECT_LT(((hi + lo) / 2).norm(), 1e-3);
  EXPECT_NEAR(prepared.transform.scale, 1.0 / std::sqrt(60.0 * 60 + 20 * 20 + 20 * 20), 1e-3);
  ASSERT_EQ(prepared.mesh.sourceFace.size(), m.triangles.size());
  for (int f = 0; f < m.numTriangles(); ++f) EXPECT_EQ(prepared.mesh.sourceFace[f], f);
  for (int v = 0; v < m.numVertices(); ++v)
    EXPECT_LT((prepared.transform.toOriginal(prepared.mesh.positions[v]) - m.positions[v]).norm(), 1e-9);
}

TEST(Prepare, RefusalNamesTheFileAndTheProblem) {
  try {
    prepareMesh(twoTetrahedra(), "two.off");
    FAIL() << "no refusal";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("two.off"), std::string::npos);
    EXPECT_NE(message.find("2 connected components"), std::string::npos) << message;
  }
}

TEST(Prepare, FillHolesClosesTheSurface) {
  TriMesh m = shapes::icosphere(3);
  // A cap off: a hole wide enough that its patch gets vertices of its own.
  m.triangles.erase(std::remove_if(m.triangles.begin(), m.triangles.end(),
                                   [&](const std::array<int, 3>& t) {
                                     return m.positions[t[0]].z() > 0.8 || m.positions[t[1]].z() > 0.8 ||
                                            m.positions[t[2]].z() > 0.8;
                                   }),
                    m.triangles.end());
  PrepareOptions options;
  options.fillHoles = true;
  const PreparedMesh prepared = prepareMesh(m, "open.off", options);
  EXPECT_EQ(prepared.holes.holes, 1);
  EXPECT_GT(prepared.holes.addedVertices, 0);
  const MeshCheckReport after = checkMesh(prepared.mesh, "filled");
  EXPECT_FALSE(after.hasFatal()) << after.text();
  EXPECT_EQ(after.boundaryEdges, 0);
  // The patches' faces and vertices number on from the input's, as in the
  // closed surface the pattern refers to (filled.obj).
  const int inputFaces = static_cast<int>(m.triangles.size());
  int added = 0;
  for (int s : prepared.mesh.sourceFace) added += s >= inputFaces;
  EXPECT_EQ(added, prepared.holes.addedTriangles);
  EXPECT_GE(added, 1);
  ASSERT_EQ(prepared.filledFaces.size(), m.triangles.size() + added);
  ASSERT_EQ(prepared.filledPositions.size(), m.positions.size() + prepared.holes.addedVertices);
  for (int f = 0; f < inputFaces; ++f) {  // the input's faces as they were (orientation outward)
    std::vector<int> a = prepared.filledFaces[f];
    std::vector<int> b(m.triangles[f].begin(), m.triangles[f].end());
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << f;
  }
  for (int t = 0; t < prepared.mesh.numTriangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = prepared.mesh.sourceVertex[prepared.mesh.triangles[t][k]];
      ASSERT_GE(v, 0);
      EXPECT_NEAR((prepared.filledPositions[v] -
                   prepared.transform.toOriginal(prepared.mesh.positions[prepared.mesh.triangles[t][k]])).norm(),
                  0.0, 1e-9);
    }
}

// filled.obj gives each polygon as read, from the corner the reader fanned
// it from (a quad that is not flat fanned from another corner has another
// area), turned outward where the input was turned in.
TEST(Prepare, FilledSurfaceKeepsThePolygonsFromTheirFansCorner) {
  const std::string off =
      "OFF\n8 5 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1.3\n"
      // a box open at x = 1, every face turned in; vertex 7 lifted, so two quads are not flat
      "4 0 1 3 2\n4 4 6 7 5\n4 0 4 5 1\n4 2 3 7 6\n4 0 2 6 4\n";
  const TriMesh m = readMeshFromMemory(off, "off", "box.off");
  PrepareOptions options;
  options.fillHoles = true;
  const PreparedMesh prepared = prepareMesh(m, "box.off", options);
  ASSERT_GE(prepared.filledFaces.size(), 6u);
  const std::vector<std::vector<int>> outward = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}};
  for (int f = 0; f < 5; ++f) EXPECT_EQ(prepared.filledFaces[f], outward[f]) << f;
  for (std::size_t f = 5; f < prepared.filledFaces.size(); ++f) EXPECT_EQ(prepared.filledFaces[f].size(), 3u);
  EXPECT_EQ(prepared.filledPositions.size(), 8u + prepared.holes.addedVertices);
}

TEST(Prepare, DropsUnreferencedVerticesAndKeepsSourceVertex) {
  TriMesh m = shapes::icosphere(2);
  m.positions.insert(m.positions.begin(), Eigen::Vector3d(9, 9, 9));
  for (auto& t : m.triangles)
    for (int& v : t) ++v;
  const PreparedMesh prepared = prepareMesh(m, "extra.off");
  EXPECT_EQ(prepared.droppedVertices, 1);
  EXPECT_EQ(prepared.mesh.numVertices(), m.numVertices() - 1);
  EXPECT_EQ(prepared.mesh.sourceVertex[0], 1);
}
