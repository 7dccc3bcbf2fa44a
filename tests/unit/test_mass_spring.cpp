// Mass-spring flattening on pieces whose answer is known: flat and developable
// pieces go back to an isometry, a hemisphere only improves on its start.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/MassSpringFlattening.h"
#include "flatten/Patch.h"
#include "mesh/Errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

using namespace plush;

namespace {

Patch wholeMesh(const TriMesh& m) {
  return shapes::facesWhere(m, [](const Eigen::Vector3d&) { return true; });
}

// Equilateral lattice in the plane z = 0, the faces whose centroid lies in
// the disk of `radius`: a flat piece with a jagged rim.
TriMesh latticeDisk(int n, double radius) {
  TriMesh lattice;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      lattice.positions.emplace_back(2.0 * (i + 0.5 * j) / n - 1.5, std::sqrt(3.0) * j / n - 1.0, 0.0);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      lattice.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      lattice.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return shapes::facesWhere(lattice, [&](const Eigen::Vector3d& c) { return c.head<2>().norm() < radius; }).mesh;
}

// sum over edges |l2D - l3D| / sum l3D, each edge once.
double deformationRate(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  double change = 0, total = 0;
  for (const auto& [a, b] : edges) {
    const double l3 = (mesh.positions[a] - mesh.positions[b]).norm();
    change += std::abs((uv[a] - uv[b]).norm() - l3);
    total += l3;
  }
  return change / total;
}

Eigen::VectorXd loopLengths(const std::vector<int>& loop, const std::vector<Eigen::Vector2d>& uv) {
  const int nb = static_cast<int>(loop.size());
  Eigen::VectorXd out(nb);
  for (int k = 0; k < nb; ++k) out[k] = (uv[loop[(k + 1) % nb]] - uv[loop[k]]).norm();
  return out;
}

double maxRelativeError(const Eigen::VectorXd& got, const Eigen::VectorXd& wanted) {
  return ((got - wanted).array().abs() / wanted.array()).maxCoeff();
}

// The hemisphere z > 0 of an icosphere, with its length-preserving flattening.
struct Hemisphere {
  Patch patch;
  Flattening start;
};

Hemisphere hemisphere(int level) {
  Hemisphere h{shapes::facesWhere(shapes::icosphere(level), [](const Eigen::Vector3d& c) { return c.z() > 0; }), {}};
  h.start = flattenLengthPreserving(h.patch.mesh, h.patch.boundary[0]);
  return h;
}

}  // namespace

TEST(MassSpring, FlatDiskStretchedReturnsToAnIsometry) {
  const Patch p = wholeMesh(latticeDisk(48, 0.8));
  ASSERT_TRUE(p.isDisk());
  std::vector<Eigen::Vector2d> start;
  for (const auto& x : p.mesh.positions) start.emplace_back(1.3 * x.x(), x.y());
  EXPECT_GT(deformationRate(p.mesh, start), 0.1);
  const MassSpringFlattening r = flattenMassSpring(p.mesh, p.boundary[0], start, Eigen::VectorXd());
  EXPECT_GT(r.levels, 1);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(r.deformationRate, 1e-3);
  EXPECT_LT(r.areaChange, 1e-3);
  EXPECT_NEAR(r.deformationRate, deformationRate(p.mesh, r.uv), 1e-12);
  EXPECT_LT(r.energyEnd, 1e-6 * r.energyStart);
}

TEST(MassSpring, CutCylinderUnrollsIsometrically) {
  const Patch p = wholeMesh(shapes::openTube(1.0, 2.0, 60, 20, 1.5 * M_PI));
  ASSERT_TRUE(p.isDisk());
  // The isometric unrolling, then sheared and stretched (still without flips).
  std::vector<Eigen::Vector2d> start = flattenLengthPreserving(p.mesh, p.boundary[0]).uv;
  for (auto& u : start) u = Eigen::Vector2d(1.3 * u.x() + 0.1 * std::sin(u.y()), u.y());
  ASSERT_EQ(measureFlattening(p.mesh, start).flippedTriangles, 0);
  EXPECT_GT(deformationRate(p.mesh, start), 0.1);
  const MassSpringFlattening r = flattenMassSpring(p.mesh, p.boundary[0], start, Eigen::VectorXd());
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(r.deformationRate, 1e-3);
  EXPECT_LT(r.areaChange, 1e-3);
}

TEST(MassSpring, HemisphereImprovesOnItsStartAndKeepsTheSeamLengths) {
  const Hemisphere h = hemisphere(4);
  const auto& mesh = h.patch.mesh;
  const auto& loop = h.patch.boundary[0];
  // As the pattern does: the closed lengths that the start already has.
  const Eigen::VectorXd wanted = loopLengths(loop, h.start.uv);
  const MassSpringFlattening r = flattenMassSpring(mesh, loop, h.start.uv, wanted);
  EXPECT_LE(r.energyEnd, r.energyStart);
  EXPECT_LT(r.energyEnd, 0.5 * r.energyStart);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_EQ(measureFlattening(mesh, r.uv).flippedTriangles, 0);
  EXPECT_LT(maxRelativeError(loopLengths(loop, r.uv), wanted), 1e-3);
  EXPECT_LE(r.deformationRate, deformationRate(mesh, h.start.uv));
  EXPECT_NEAR(r.areaChange, measureFlattening(mesh, r.uv).areaChange, 1e-12);
}

TEST(MassSpring, EmptyLengthsMeanThe3DLengths) {
  // A start whose rim is 2 % too long: the result has the 3D lengths back.
  const Hemisphere h = hemisphere(4);
  const auto& mesh = h.patch.mesh;
  const auto& loop = h.patch.boundary[0];
  std::vector<Eigen::Vector2d> start = h.start.uv;
  for (auto& u : start) u *= 1.02;
  Eigen::VectorXd lengths3d(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k)
    lengths3d[k] = (mesh.positions[loop[(k + 1) % loop.size()]] - mesh.positions[loop[k]]).norm();
  EXPECT_GT(maxRelativeError(loopLengths(loop, start), lengths3d), 0.01);
  const MassSpringFlattening r = flattenMassSpring(mesh, loop, start, Eigen::VectorXd());
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(maxRelativeError(loopLengths(loop, r.uv), lengths3d), 1e-3);
  EXPECT_LE(r.energyEnd, r.energyStart);
}

TEST(MassSpring, MultilevelAndSingleLevelReachTheSameEnergy) {
  const Hemisphere h = hemisphere(5);
  ASSERT_GT(h.patch.mesh.numVertices(), 4000);
  const auto& loop = h.patch.boundary[0];
  const Eigen::VectorXd wanted = loopLengths(loop, h.start.uv);
  MassSpringOptions single;
  single.levels = 1;
  single.maxIterationsPerLevel = 2000;
  MassSpringOptions multi = single;
  multi.levels = 0;
  const MassSpringFlattening a = flattenMassSpring(h.patch.mesh, loop, h.start.uv, wanted, single);
  const MassSpringFlattening b = flattenMassSpring(h.patch.mesh, loop, h.start.uv, wanted, multi);
  EXPECT_EQ(a.levels, 1);
  EXPECT_GE(b.levels, 3);
  EXPECT_NEAR(b.energyEnd, a.energyEnd, 0.01 * a.energyEnd);
  EXPECT_EQ(a.flippedTriangles, 0);
  EXPECT_EQ(b.flippedTriangles, 0);
  EXPECT_LT(maxRelativeError(loopLengths(loop, b.uv), wanted), 1e-3);
}

TEST(MassSpring, BadInputThrows) {
  const Patch p = wholeMesh(latticeDisk(10, 0.8));
  const auto& loop = p.boundary[0];
  std::vector<Eigen::Vector2d> start;
  for (const auto& x : p.mesh.positions) start.emplace_back(x.x(), x.y());
  EXPECT_NO_THROW(flattenMassSpring(p.mesh, loop, start, Eigen::VectorXd()));
  std::vector<Eigen::Vector2d> shorter(start.begin(), start.end() - 1);
  EXPECT_THROW(flattenMassSpring(p.mesh, loop, shorter, Eigen::VectorXd()), InvalidInput);
  EXPECT_THROW(flattenMassSpring(p.mesh, loop, start, Eigen::VectorXd::Ones(loop.size() + 1)), InvalidInput);
  Eigen::VectorXd negative = Eigen::VectorXd::Ones(loop.size());
  negative[0] = -1;
  EXPECT_THROW(flattenMassSpring(p.mesh, loop, start, negative), InvalidInput);
  std::vector<int> reversed(loop.rbegin(), loop.rend());
  EXPECT_THROW(flattenMassSpring(p.mesh, reversed, start, Eigen::VectorXd()), InvalidInput);
  std::vector<Eigen::Vector2d> mirrored = start;
  for (auto& u : mirrored) u.x() = -u.x();
  EXPECT_THROW(flattenMassSpring(p.mesh, loop, mirrored, Eigen::VectorXd()), InvalidInput);
}
