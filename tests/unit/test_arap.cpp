// ARAP relaxation of a flattening's interior with its outline held.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/Patch.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plush;

namespace {

// An n x n grid of unit squares in the plane z = 0, each cut into two triangles.
Patch flatGrid(int n) {
  TriMesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.positions.emplace_back(x, y, 0.0);
  auto id = [&](int x, int y) { return y * (n + 1) + x; };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      m.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
      m.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
    }
  std::vector<int> all(m.numTriangles());
  for (int f = 0; f < m.numTriangles(); ++f) all[f] = f;
  return extractPatch(m, all);
}

}  // namespace

// A flat piece is its own as-rigid-as-possible flattening: pushed out of
// shape inside a held outline, its interior goes back where it was.
TEST(ArapRefine, AFlatPiecePushedOutOfShapeSpringsBack) {
  const Patch p = flatGrid(12);
  ASSERT_TRUE(p.isDisk());
  const FlatteningProblem problem(p.mesh, p.boundary[0]);
  std::vector<Eigen::Vector2d> uv(p.mesh.numVertices()), truth(p.mesh.numVertices());
  std::vector<char> onBoundary(p.mesh.numVertices(), 0);
  for (int b : p.boundary[0]) onBoundary[b] = 1;
  for (int v = 0; v < p.mesh.numVertices(); ++v) {
    truth[v] = p.mesh.positions[v].head<2>();
    // A smooth swirl of up to 0.3 edge lengths, folding no triangle.
    const double x = truth[v].x() / 12.0, y = truth[v].y() / 12.0;
    const double bump = onBoundary[v] ? 0.0 : std::sin(M_PI * x) * std::sin(M_PI * y);
    uv[v] = truth[v] + 0.3 * bump * Eigen::Vector2d(y - 0.5, 0.5 - x);
  }
  ASSERT_EQ(measureFlattening(p.mesh, uv).flippedTriangles, 0);
  double before = 0;
  for (int v = 0; v < p.mesh.numVertices(); ++v) before = std::max(before, (uv[v] - truth[v]).norm());
  ASSERT_GT(before, 0.05);
  problem.relaxInterior(uv, 200);
  double after = 0;
  for (int v = 0; v < p.mesh.numVertices(); ++v) {
    if (onBoundary[v]) {
      ASSERT_EQ(uv[v], truth[v]) << "the outline moved";
    }
    after = std::max(after, (uv[v] - truth[v]).norm());
  }
  EXPECT_LT(after, 1e-6) << "from " << before;
}

// A cap of the unit sphere flattened with its rim's lengths loses area
// everywhere; the conformal (harmonic) interior squeezes the middle most
// (the stereographic area factor grows from the pole to the rim). ARAP
// spreads the squeeze more evenly inside the same outline, so the area
// change stays as it is (largest over smallest area ratio: 2.31 -> 1.75).
TEST(ArapRefine, SpreadsASphericalCapsSqueezeInsideTheSameOutline) {
  const TriMesh sphere = shapes::icosphere(4);
  const Patch p = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.3; });
  ASSERT_TRUE(p.isDisk());
  const FlatteningProblem problem(p.mesh, p.boundary[0]);
  const Flattening harmonic = problem.extend(closeCurve(problem.boundaryLengths(), problem.boundaryTangents()));
  std::vector<Eigen::Vector2d> relaxed = harmonic.uv;
  problem.relaxInterior(relaxed, 5);
  const FlatteningQuality h = measureFlattening(p.mesh, harmonic.uv), a = measureFlattening(p.mesh, relaxed);
  for (int b : p.boundary[0]) ASSERT_EQ(relaxed[b], harmonic.uv[b]);
  EXPECT_EQ(a.flippedTriangles, 0);
  EXPECT_NEAR(a.areaChange, h.areaChange, 1e-12);
  auto spread = [](const FlatteningQuality& q) {
    const auto [lo, hi] = std::minmax_element(q.triangleAreaRatio.begin(), q.triangleAreaRatio.end());
    return *hi / *lo;
  };
  EXPECT_LT(spread(a), 0.8 * spread(h)) << "harmonic " << spread(h) << ", ARAP " << spread(a);
  // Stopped early by its caller, it stops after that step.
  std::vector<Eigen::Vector2d> once = harmonic.uv;
  int steps = 0;
  problem.relaxInterior(once, 5, [&](const std::vector<Eigen::Vector2d>&) { return ++steps == 2; });
  EXPECT_EQ(steps, 2);
}
