// The alpha wrap (mesh/AlphaWrap) on shapes whose wrapped surface is known:
// it is closed, lies at its offset outside the input, closes holes, keeps the
// labels of the faces it covers, and leaves out a piece floating apart.
#include "mesh/AlphaWrap.h"
#include "mesh/Errors.h"
#include "mesh/MeshCheck.h"
#include "mesh/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>

namespace plush {
namespace {

// `b` appended to `a`, its faces labelled `label` (a's keep theirs, 0 if none).
void append(TriMesh& a, const TriMesh& b, int label) {
  a.faceLabel.resize(a.triangles.size(), 0);
  const int offset = a.numVertices();
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) {
    for (int& v : t) v += offset;
    a.triangles.push_back(t);
    a.faceLabel.push_back(label);
  }
}

TriMesh moved(TriMesh mesh, const Eigen::Vector3d& by) {
  for (auto& p : mesh.positions) p += by;
  return mesh;
}

void expectClosedAndConnected(const TriMesh& mesh) {
  const MeshCheckReport report = checkMesh(mesh, "wrap", {false, true});
  EXPECT_FALSE(report.hasFatal()) << report.refusal();
  EXPECT_EQ(report.components, 1);
  EXPECT_EQ(report.boundaryEdges, 0);
  EXPECT_EQ(report.selfIntersections, 0);
}

TEST(AlphaWrap, ASphereWithAHoleIsWrappedClosedAtItsOffset) {
  TriMesh sphere = icosphere(4);
  TriMesh open;
  open.positions = sphere.positions;
  for (const auto& t : sphere.triangles) {
    const Eigen::Vector3d c = (sphere.positions[t[0]] + sphere.positions[t[1]] + sphere.positions[t[2]]) / 3.0;
    if (c.z() > 0.98) continue;  // a hole about 0.4 wide at the top
    open.triangles.push_back(t);
    open.faceLabel.push_back(c.z() > 0 ? 1 : 0);
  }
  ASSERT_LT(open.triangles.size(), sphere.triangles.size());
  const WrapResult wrap = wrapSurface(open, "sphere.off");
  expectClosedAndConnected(wrap.mesh);
  const double diagonal = 2.0 * std::sqrt(3.0);
  EXPECT_EQ(wrap.figures.holes, 1);
  EXPECT_NEAR(wrap.figures.largestHole * diagonal, 2.0 * std::sqrt(1.0 - 0.98 * 0.98), 0.1);
  // Outside the sphere at about the offset; across the hole, a cap at most
  // the sphere's sag (0.02) below it.
  const double offset = wrap.figures.offset * diagonal;
  for (const auto& p : wrap.mesh.positions) {
    EXPECT_GT(p.norm(), 1.0 - 0.03) << p.transpose();
    EXPECT_LT(p.norm(), 1.0 + offset + 0.01) << p.transpose();
  }
  EXPECT_LT(wrap.figures.largestDeviation, 0.01);  // beside the surface; the patch is counted apart
  EXPECT_GT(wrap.figures.patchVertices, 0);
  EXPECT_NEAR(wrap.figures.meanDeviation * diagonal, offset, 0.5 * offset);
  // Labels: the upper half's faces are 1, the lower half's 0.
  ASSERT_EQ(wrap.mesh.faceLabel.size(), wrap.mesh.triangles.size());
  for (int f = 0; f < wrap.mesh.numTriangles(); ++f) {
    const double z = triangleCentroid(wrap.mesh, f).z();
    if (std::abs(z) > 0.1) {
      EXPECT_EQ(wrap.mesh.faceLabel[f], z > 0 ? 1 : 0) << "face " << f;
    }
  }
}

TEST(AlphaWrap, OverlappingSpheresBecomeTheSurfaceOfTheirUnion) {
  TriMesh soup;
  append(soup, moved(icosphere(4), {-0.5, 0, 0}), 0);
  append(soup, moved(icosphere(4), {0.5, 0, 0}), 1);
  const WrapResult wrap = wrapSurface(soup, "spheres.off");
  expectClosedAndConnected(wrap.mesh);
  const MeshCheckReport report = checkMesh(wrap.mesh, "wrap", {false, false});
  EXPECT_EQ(report.genus(), 0);
  // Every vertex at the offset from the union: the nearer sphere's surface
  // outside both (the crease where they meet is rounded over by alpha).
  const double diagonal = Eigen::Vector3d(4, 2, 2).norm();
  const double offset = wrap.figures.offset * diagonal;
  for (const auto& p : wrap.mesh.positions) {
    const double d = std::min((p - Eigen::Vector3d(-0.5, 0, 0)).norm(), (p - Eigen::Vector3d(0.5, 0, 0)).norm()) - 1.0;
    EXPECT_GT(d, -0.002) << p.transpose();  // nothing inside the union (but for the polyhedron's sag)
    EXPECT_LT(d, offset + 0.01 * diagonal) << p.transpose();
  }
  for (int f = 0; f < wrap.mesh.numTriangles(); ++f) {
    const double x = triangleCentroid(wrap.mesh, f).x();
    if (std::abs(x) > 0.7) {
      EXPECT_EQ(wrap.mesh.faceLabel[f], x > 0 ? 1 : 0) << "face " << f;
    }
  }
  EXPECT_EQ(wrap.figures.droppedPieces, 0);
}

TEST(AlphaWrap, APieceFloatingApartIsLeftOutAndCounted) {
  TriMesh soup = icosphere(3);
  append(soup, moved(icosphere(2, 0.2), {3, 0, 0}), 1);
  const WrapResult wrap = wrapSurface(soup, "floating.off");
  expectClosedAndConnected(wrap.mesh);
  EXPECT_EQ(wrap.figures.droppedPieces, 1);
  EXPECT_NEAR(wrap.figures.droppedArea, 0.04 / 1.04, 0.01);  // area ratio r^2 / (R^2 + r^2)
  for (const auto& p : wrap.mesh.positions) EXPECT_LT(p.norm(), 1.1);
}

TEST(AlphaWrap, DegenerateAndFlippedFacesWrapAsTheSurfaceTheyBound) {
  TriMesh soup = icosphere(3);
  for (std::size_t f = 0; f < soup.triangles.size(); f += 2) std::swap(soup.triangles[f][1], soup.triangles[f][2]);
  soup.triangles.push_back({0, 0, 1});  // a repeated corner
  soup.positions.push_back(0.5 * (soup.positions[1] + soup.positions[2]));
  soup.triangles.push_back({1, 2, soup.numVertices() - 1});  // collinear
  soup.triangles.push_back(soup.triangles[5]);                // duplicated
  const WrapResult wrap = wrapSurface(soup, "messy.off");
  expectClosedAndConnected(wrap.mesh);
  EXPECT_EQ(wrap.figures.skippedFaces, 2);
  EXPECT_LT(wrap.figures.largestDeviation, 0.01);
}

TEST(AlphaWrap, NothingToWrapIsRefusedNamingTheFile) {
  auto refusal = [](const TriMesh& mesh) {
    try {
      wrapSurface(mesh, "thing.obj");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  TriMesh empty;
  EXPECT_NE(refusal(empty).find("thing.obj: there is no surface to wrap"), std::string::npos) << refusal(empty);
  TriMesh lines;
  lines.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  lines.triangles = {{0, 1, 2}, {0, 0, 1}};
  EXPECT_NE(refusal(lines).find("none of its 2 faces has an area"), std::string::npos) << refusal(lines);
  TriMesh nan = icosphere(1);
  nan.positions[3].x() = NAN;
  EXPECT_NE(refusal(nan).find("vertex 3 has a non-finite coordinate"), std::string::npos) << refusal(nan);
}

}  // namespace
}  // namespace plush
