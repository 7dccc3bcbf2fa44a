// A nearly symmetric shape made exactly symmetric about its mirror plane,
// and the seams and pieces on it mirrored, on shapes made in code whose
// plane is known.
#include "Shapes.h"
#include "fields/MirrorPlane.h"
#include "mesh/MeshTopology.h"
#include "mesh/Primitives.h"
#include "mesh/SymmetricSurface.h"
#include "seams/MirroredSeams.h"
#include "seams/Pieces.h"
#include "seams/SeamGraph.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plush;

namespace {

// A capsule along z with a nose towards +y, one side (x < 0) swollen by up
// to 1 % of its size: nearly symmetric about x = 0, not exactly.
TriMesh lopsidedCapsule() {
  TriMesh mesh = shapes::starShaped(
      [](const Eigen::Vector3d& p) {
        return std::min(capsuleDistance(p, {0, 0, -0.6}, {0, 0, 0.6}, 0.5),
                        capsuleDistance(p, {0, 0, 0}, {0, 0.75, 0.4}, 0.25));
      },
      1.5, 0.08);
  for (Eigen::Vector3d& p : mesh.positions)
    if (p.x() < 0) p.x() *= 1.0 + 0.02 * std::max(0.0, -p.x());
  return mesh;
}

}  // namespace

TEST(SymmetricSurface, MakesANearlySymmetricShapeExactlySymmetric) {
  const TriMesh mesh = lopsidedCapsule();
  const MirrorPlane plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.0};
  std::string why;
  const std::optional<SymmetricSurface> surface = symmetricSurface(mesh, plane, &why);
  ASSERT_TRUE(surface.has_value()) << why;
  const TriMesh& s = surface->mesh;
  const MirrorSymmetry& symmetry = surface->symmetry;
  ASSERT_EQ(s.numVertices(), 2 * symmetry.halfVertices + symmetry.planeVertices);
  ASSERT_EQ(surface->polygons.size(), 2u * symmetry.halfFaces);
  // Every vertex's image is its mirror image; those on the plane are their own.
  for (int v = 0; v < s.numVertices(); ++v) {
    const int image = symmetry.mirrorVertex(v);
    EXPECT_LT((s.positions[image] - plane.mirrored(s.positions[v])).norm(), 1e-12) << v;
    EXPECT_EQ(symmetry.mirrorVertex(image), v);
    if (image == v) {
      EXPECT_LT(std::abs(plane.signedDistance(s.positions[v])), 1e-12) << v;
    }
  }
  // Every face's image is the same corners mirrored, turned the other way.
  for (int f = 0; f < symmetry.halfFaces; ++f) {
    const std::vector<int>& polygon = surface->polygons[f];
    const std::vector<int>& image = surface->polygons[symmetry.mirrorFace(f)];
    ASSERT_EQ(polygon.size(), image.size());
    for (std::size_t k = 0; k < polygon.size(); ++k)
      EXPECT_EQ(image[polygon.size() - 1 - k], symmetry.mirrorVertex(polygon[k]));
    for (int v : polygon) EXPECT_GE(plane.signedDistance(s.positions[v]), -1e-12);
  }
  // A closed surface, and as large as the swollen side's mirror makes it:
  // twice the area of the half in front.
  const MeshTopology topo = buildTopology(s);
  for (int e = 0; e < topo.numEdges(); ++e) ASSERT_EQ(topo.edgeFaces[e].size(), 2u) << e;
  double front = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (triangleCentroid(mesh, f).x() > 0) front += triangleArea(mesh, f);
  EXPECT_NEAR(surfaceArea(s) / (2.0 * front), 1.0, 0.01);
  // Vertices moved onto the plane moved little.
  EXPECT_LT(surface->largestMoved, 0.1 * meanEdgeLength(mesh));
}

TEST(SymmetricSurface, RefusesASurfaceLyingInThePlane) {
  // A tetrahedron with one face in the plane x = 0.
  TriMesh tetrahedron;
  tetrahedron.positions = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  tetrahedron.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const MirrorPlane plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.0};
  std::string why;
  EXPECT_FALSE(symmetricSurface(tetrahedron, plane, &why).has_value());
  EXPECT_NE(why.find("lies in the mirror plane"), std::string::npos) << why;
}

TEST(MirroredSeams, TheHalfsSeamsAndTheirImagesCutMirroredPieces) {
  const MirrorPlane plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.0};
  const std::optional<SymmetricSurface> surface = symmetricSurface(lopsidedCapsule(), plane);
  ASSERT_TRUE(surface.has_value());
  SmoothedSeamMesh seams;
  seams.mesh = surface->mesh;
  seams.topo = buildTopology(seams.mesh);
  // Seams on both sides that do not mirror each other: half a ring at
  // z = -0.4 on the front half, one at z = 0.3 on the back half.
  seams.kinds.assign(seams.topo.numEdges(), 0);
  seams.w.assign(seams.topo.numEdges(), 1.0);
  // Seam edges: those between triangles on either side of the ring heights.
  for (int e = 0; e < seams.topo.numEdges(); ++e) {
    const auto& faces = seams.topo.edgeFaces[e];
    const Eigen::Vector3d c0 = triangleCentroid(seams.mesh, faces[0]), c1 = triangleCentroid(seams.mesh, faces[1]);
    const bool front = c0.x() > 0 && c1.x() > 0, back = c0.x() < 0 && c1.x() < 0;
    const double ring = front ? -0.4 : back ? 0.3 : 99;
    if ((c0.z() - ring) * (c1.z() - ring) < 0) seams.kinds[e] = kStructural;
  }
  for (int e : edgesBetweenHalves(seams.mesh, seams.topo, surface->symmetry)) seams.kinds[e] |= kStructural | kLocked;
  std::string why;
  const std::optional<MirroredSeamMesh> mirrored = mirrorSeams(seams, surface->symmetry, &why);
  ASSERT_TRUE(mirrored.has_value()) << why;
  const SmoothedSeamMesh& m = mirrored->seams;
  // Every seam edge's image is a seam edge of the same kind.
  for (int e = 0; e < m.topo.numEdges(); ++e) EXPECT_EQ(m.kinds[mirrored->mirrorEdge[e]], m.kinds[e]) << e;
  // The front ring and its image, and the centre seam: four pieces, each the
  // mirror of another of the same area; the back's own ring is gone.
  const PieceSet pieces = findPieces(m.topo, m.mesh.numTriangles(), m.kinds);
  ASSERT_EQ(pieces.count(), 4);
  for (int t = 0; t < mirrored->halfTriangles; ++t) {
    const int image = t + mirrored->halfTriangles;
    EXPECT_NE(pieces.facePiece[t], pieces.facePiece[image]);
    EXPECT_NEAR(triangleArea(m.mesh, t), triangleArea(m.mesh, image), 1e-15);
    EXPECT_LT((triangleCentroid(m.mesh, image) - plane.mirrored(triangleCentroid(m.mesh, t))).norm(), 1e-12);
  }
}
