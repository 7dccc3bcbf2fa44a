// Length-preserving flattening on pieces whose flat shape is known.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/OverlapCheck.h"
#include "flatten/Patch.h"
#include "flatten/PolygonWidth.h"
#include "flatten/Unfolding.h"
#include "flatten/Untangle.h"
#include "mesh/Errors.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace plush;

namespace {

// Spherical cap of the unit sphere from the north pole down to polar angle
// `maxPolar`, in latitude rings: its rim is an exact regular polygon.
TriMesh sphericalCap(double maxPolar, int rings, int sectors) {
  TriMesh m;
  m.positions.emplace_back(0, 0, 1);
  for (int i = 1; i <= rings; ++i) {
    const double polar = maxPolar * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double a = 2 * M_PI * j / sectors;
      m.positions.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
    }
  }
  auto id = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) m.triangles.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

Patch wholeMesh(const TriMesh& m) {
  std::vector<int> f(m.numTriangles());
  for (int i = 0; i < m.numTriangles(); ++i) f[i] = i;
  return extractPatch(m, f);
}

std::vector<Eigen::Vector2d> outline(const Patch& p, const Flattening& f) {
  std::vector<Eigen::Vector2d> o;
  for (int v : p.boundary[0]) o.push_back(f.uv[v]);
  return o;
}

}  // namespace

TEST(Patch, HemisphereIsADiskAndSphereIsNot) {
  const TriMesh sphere = shapes::icosphere(3);
  const Patch half = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  EXPECT_TRUE(half.isDisk());
  const Patch band = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return std::abs(c.z()) < 0.5; });
  EXPECT_FALSE(band.isDisk());
  EXPECT_EQ(band.boundary.size(), 2u);
  std::vector<int> all(sphere.numTriangles());
  for (int f = 0; f < sphere.numTriangles(); ++f) all[f] = f;
  EXPECT_TRUE(extractPatch(sphere, all).boundary.empty());
}

TEST(Flatten, DevelopableTubeUnrollsIsometrically) {
  const double r = 1.0, h = 2.0, sweep = 1.5 * M_PI;
  const TriMesh tube = shapes::openTube(r, h, 60, 20, sweep);
  const Patch p = extractPatch(tube, [&] {
    std::vector<int> f(tube.numTriangles());
    for (int i = 0; i < tube.numTriangles(); ++i) f[i] = i;
    return f;
  }());
  ASSERT_TRUE(p.isDisk());
  const Flattening flat = flattenLengthPreserving(p.mesh, p.boundary[0]);
  EXPECT_LT(flat.maxBoundaryLengthChange, 1e-9);
  const FlatteningQuality q = measureFlattening(p.mesh, flat.uv);
  EXPECT_EQ(q.flippedTriangles, 0);
  EXPECT_LT(q.areaChange, 1e-9);
  // Every edge keeps its length: an isometry.
  for (const auto& t : p.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double l3 = (p.mesh.positions[a] - p.mesh.positions[b]).norm();
      ASSERT_NEAR((flat.uv[a] - flat.uv[b]).norm(), l3, 1e-9 * (1 + l3));
    }
  EXPECT_TRUE(isSimplePolygon(outline(p, flat)));
  EXPECT_GT(signedArea(outline(p, flat)), 0.0);
}

// A strip one triangle wide (every vertex on the boundary) is laid out from
// its edge lengths: with its 3D lengths it comes out isometric and
// counter-clockwise; lengths a triangle cannot have are refused.
TEST(Unfolding, AStripOfATubeLaysOutFromItsLengths) {
  const TriMesh strip = shapes::openTube(1.0, 0.3, 40, 1, 1.5 * M_PI);
  std::vector<int> all(strip.numTriangles());
  for (int i = 0; i < strip.numTriangles(); ++i) all[i] = i;
  const Patch p = extractPatch(strip, all);
  ASSERT_TRUE(p.isDisk());
  ASSERT_EQ(p.mesh.numVertices(), static_cast<int>(p.boundary[0].size()));  // no interior vertex
  const auto& loop = p.boundary[0];
  Eigen::VectorXd lengths(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k)
    lengths[k] = (p.mesh.positions[loop[(k + 1) % loop.size()]] - p.mesh.positions[loop[k]]).norm();
  const std::vector<Eigen::Vector2d> uv = unfoldFromLengths(p.mesh, loop, lengths);
  const FlatteningQuality q = measureFlattening(p.mesh, uv);
  EXPECT_EQ(q.flippedTriangles, 0);
  EXPECT_LT(q.areaChange, 1e-9);
  for (const auto& t : p.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ASSERT_NEAR((uv[a] - uv[b]).norm(), (p.mesh.positions[a] - p.mesh.positions[b]).norm(), 1e-9);
    }
  Flattening flat;
  flat.uv = uv;
  EXPECT_TRUE(isSimplePolygon(outline(p, flat)));
  lengths[0] = 10.0;  // longer than the other two sides of its triangle together
  EXPECT_THROW(unfoldFromLengths(p.mesh, loop, lengths), SolverFailure);
}

// mpi_triang.off has triangles collinear to 1e-12; the joint closing moved
// one's long side a hair past the sum of the others, and the run ended.
TEST(Unfolding, ASliverPushedJustPastFlatKeepsItsHeight) {
  TriMesh sliver;
  sliver.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-7, 0}};
  sliver.triangles = {{0, 1, 2}};
  const std::vector<int> loop{0, 1, 2};
  Eigen::VectorXd lengths(3);
  lengths << 1.0 + 1e-6, (sliver.positions[2] - sliver.positions[1]).norm(), (sliver.positions[2] - sliver.positions[0]).norm();
  const std::vector<Eigen::Vector2d> uv = unfoldFromLengths(sliver, loop, lengths);
  const FlatteningQuality q = measureFlattening(sliver, uv);
  EXPECT_EQ(q.flippedTriangles, 0);
  EXPECT_NEAR(q.area2d, 0.5e-7, 1e-9);
}

// A fan of 8 triangles in a unit square whose middle vertex was laid just
// past the right side, folding the two triangles there (as the harmonic
// extension folds a sliver): moved towards its neighbours it unfolds them,
// and the outline does not move.
TEST(Untangle, AFoldedFanUnfoldsWithItsOutlineHeld) {
  TriMesh fan;
  const double ring[8][2] = {{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}};
  std::vector<int> loop;
  for (const auto& p : ring) {
    loop.push_back(static_cast<int>(fan.positions.size()));
    fan.positions.emplace_back(p[0], p[1], 0.0);
  }
  fan.positions.emplace_back(0.5, 0.5, 0.0);
  for (int k = 0; k < 8; ++k) fan.triangles.push_back({8, k, (k + 1) % 8});
  std::vector<Eigen::Vector2d> uv;
  for (const auto& p : fan.positions) uv.emplace_back(p.x(), p.y());
  uv[8] = Eigen::Vector2d(1.05, 0.5);
  ASSERT_EQ(measureFlattening(fan, uv).flippedTriangles, 2);
  const std::vector<Eigen::Vector2d> before = uv;
  EXPECT_EQ(untangleFlips(fan, loop, uv), 0);
  EXPECT_EQ(measureFlattening(fan, uv).flippedTriangles, 0);
  for (int b : loop) EXPECT_EQ(uv[b], before[b]);
  EXPECT_LT((uv[8] - Eigen::Vector2d(0.5, 0.5)).norm(), 0.5);
}

TEST(Flatten, HemisphereBecomesTheStereographicDisk) {
  // With boundary lengths kept, the conformal flattening of a hemisphere is
  // its stereographic projection: the unit disk, area pi, rim a unit circle.
  const Patch p = wholeMesh(sphericalCap(M_PI / 2, 40, 120));
  ASSERT_TRUE(p.isDisk());
  const Flattening flat = flattenLengthPreserving(p.mesh, p.boundary[0]);
  const FlatteningQuality q = measureFlattening(p.mesh, flat.uv);
  EXPECT_EQ(q.flippedTriangles, 0);
  EXPECT_TRUE(isSimplePolygon(outline(p, flat)));
  EXPECT_LT(flat.maxBoundaryLengthChange, 0.005);
  EXPECT_NEAR(q.area2d, M_PI, 0.01 * M_PI);
  EXPECT_NEAR(q.areaChange, 0.5, 0.01);
  const auto o = outline(p, flat);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& x : o) centre += x / static_cast<double>(o.size());
  for (const auto& x : o) ASSERT_NEAR((x - centre).norm(), 1.0, 0.01);
}

TEST(Flatten, ShallowCapHasTheAreaChangeOfItsStereographicDisk) {
  // A cap of polar angle t on the unit sphere has area 2 pi (1 - cos t); the
  // flat disk with its rim's length, pi sin^2 t.
  const double t = 0.45;
  const Patch p = wholeMesh(sphericalCap(t, 30, 90));
  const Flattening flat = flattenLengthPreserving(p.mesh, p.boundary[0]);
  const FlatteningQuality q = measureFlattening(p.mesh, flat.uv);
  EXPECT_EQ(q.flippedTriangles, 0);
  const double expected = 1.0 - std::sin(t) * std::sin(t) / (2 * (1 - std::cos(t)));
  EXPECT_NEAR(q.areaChange, expected, 0.005) << "expected " << expected;
}

TEST(Flatten, JaggedHemisphereOfAnIcosphereFlattensWithoutFlips) {
  const TriMesh sphere = shapes::icosphere(4);
  const Patch p = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  ASSERT_TRUE(p.isDisk());
  const Flattening flat = flattenLengthPreserving(p.mesh, p.boundary[0]);
  EXPECT_EQ(measureFlattening(p.mesh, flat.uv).flippedTriangles, 0);
  EXPECT_TRUE(isSimplePolygon(outline(p, flat)));
  EXPECT_LT(flat.maxBoundaryLengthChange, 0.01);
}

TEST(OverlapCheck, SimpleAndCrossingPolygons) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Eigen::Vector2d> bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const std::vector<Eigen::Vector2d> spike{{0, 0}, {2, 0}, {1, 0}, {1, 1}};
  EXPECT_TRUE(isSimplePolygon(square));
  EXPECT_FALSE(isSimplePolygon(bowtie));
  EXPECT_FALSE(isSimplePolygon(spike));
  EXPECT_NEAR(signedArea(square), 1.0, 1e-15);
  EXPECT_FALSE(firstSelfCrossing(square));
  // The bow-tie's edges 0 (corner 0 to 1) and 2 (corner 2 to 3) cross.
  const auto crossing = firstSelfCrossing(bowtie);
  ASSERT_TRUE(crossing);
  EXPECT_EQ(std::minmax(crossing->first, crossing->second), std::minmax(0, 2));
  // The spike folds back: edges 0 and 1 meet along their length.
  const auto fold = firstSelfCrossing(spike);
  ASSERT_TRUE(fold);
  EXPECT_EQ(std::minmax(fold->first, fold->second), std::minmax(0, 1));
}

// The seam removal flattens its pieces with what their mesh shares
// (sourceMesh): looked-up corner angles, and the whole mesh's elimination
// order for a small piece. The flattening must be the one the piece gets
// on its own, to rounding: a small cap takes the mesh's order, a big one
// (past 2000 interior vertices) orders itself and comes out bit for bit.
TEST(Flatten, APieceCutFromItsSourceMeshFlattensAsItDoesAlone) {
  for (const int level : {4, 5}) {
    const TriMesh sphere = shapes::icosphere(level);
    const SourceMesh source = sourceMesh(sphere);
    std::vector<int> rank = source.eliminationRank;
    std::sort(rank.begin(), rank.end());
    for (int v = 0; v < sphere.numVertices(); ++v) ASSERT_EQ(rank[v], v) << "not a permutation";
    const Patch cap = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.2; });
    ASSERT_TRUE(cap.isDisk());
    const int interior = cap.mesh.numVertices() - static_cast<int>(cap.boundary[0].size());
    const Flattening alone = flattenLengthPreserving(cap.mesh, cap.boundary[0]);
    const Flattening cut =
        flattenLengthPreserving(cap.mesh, cap.boundary[0], {&source, &cap.globalFace, &cap.globalVertex});
    double apart = 0, size = 0;
    for (int v = 0; v < cap.mesh.numVertices(); ++v) {
      apart = std::max(apart, (alone.uv[v] - cut.uv[v]).norm());
      size = std::max(size, alone.uv[v].norm());
    }
    SCOPED_TRACE("level " + std::to_string(level) + ", " + std::to_string(interior) + " interior vertices");
    EXPECT_GT(size, 0.5);
    if (interior < 2000) {
      EXPECT_LT(apart, 1e-12 * size);
    } else {
      EXPECT_EQ(apart, 0.0);
      EXPECT_EQ(alone.maxBoundaryLengthChange, cut.maxBoundaryLengthChange);
    }
    EXPECT_NEAR(alone.maxBoundaryLengthChange, cut.maxBoundaryLengthChange, 1e-12);
  }
}

namespace {

// The stiffness of an n x n grid of unknowns with a fixed rim, plus a
// little on the diagonal: symmetric positive definite, with fill.
Eigen::SparseMatrix<double> gridUpper(int n) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 + 0.01 * ((i * 7 + j * 3) % 5));
      if (i + 1 < n) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
      if (j + 1 < n) t.emplace_back(id(i, j), id(i, j + 1), -1.0 - 0.1 * (i % 3));
    }
  Eigen::SparseMatrix<double> upper(n * n, n * n);
  upper.setFromTriplets(t.begin(), t.end());
  return upper;
}

}  // namespace

// PrefixLdlt solves as Eigen's LDL^T does, and started from its leading
// block's factor it computes the same factor, bit for bit, without reading
// that block's columns.
TEST(PrefixLdlt, StartedFromItsLeadingBlockItFactorisesAsFromScratch) {
  const int n = 30, m = 12 * n;  // the first 12 grid rows are the leading block
  const Eigen::SparseMatrix<double> upper = gridUpper(n);
  Eigen::MatrixXd rhs(n * n, 2);
  for (int k = 0; k < n * n; ++k) rhs.row(k) << std::sin(0.1 * k), 1.0 + (k % 7);

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> eigen(upper);
  ASSERT_EQ(eigen.info(), Eigen::Success);
  const Eigen::MatrixXd expected = eigen.solve(rhs);

  PrefixLdlt whole;
  ASSERT_TRUE(whole.factorize(upper));
  const Eigen::MatrixXd fromScratch = whole.solve(rhs);
  EXPECT_LT((fromScratch - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(whole.nonZeros(), eigen.matrixL().nestedExpression().nonZeros());

  PrefixLdlt block;
  ASSERT_TRUE(block.factorize(upper.topLeftCorner(m, m)));
  ASSERT_EQ(block.size(), m);
  Eigen::SparseMatrix<double> rest = upper;  // NaN in the leading block's columns: they must not be read
  for (int c = 0; c < m; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(rest, c); it; ++it) it.valueRef() = std::nan("");
  PrefixLdlt extended;
  ASSERT_TRUE(extended.factorize(rest, &block));
  EXPECT_EQ(extended.nonZeros(), whole.nonZeros());
  EXPECT_EQ((extended.solve(rhs) - fromScratch).cwiseAbs().maxCoeff(), 0.0);

  // A matrix that is not positive definite has a zero pivot somewhere: refused, not solved.
  Eigen::SparseMatrix<double> singular(2, 2);
  singular.insert(0, 0) = 1.0;
  singular.insert(0, 1) = 1.0;
  singular.insert(1, 1) = 1.0;
  PrefixLdlt refused;
  EXPECT_FALSE(refused.factorize(singular));
}

// The seam removal tries a big piece's neighbours joined to it: such a trial
// starts from the big piece's factor (CutFrom::inside) and flattens as it
// does on its own, to rounding; its own factor is kept for the next trial.
// A trial whose inside piece is under two thirds of it orders itself afresh.
TEST(Flatten, ADiskStartedFromTheFactorOfAPieceInsideItFlattensAsItDoesAlone) {
  const TriMesh sphere = shapes::icosphere(5);
  const SourceMesh source = sourceMesh(sphere);
  const Patch inner = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.3; });
  const Patch outer = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.2; });
  ASSERT_TRUE(inner.isDisk());
  ASSERT_TRUE(outer.isDisk());
  const int innerInterior = inner.mesh.numVertices() - static_cast<int>(inner.boundary[0].size());
  const int outerInterior = outer.mesh.numVertices() - static_cast<int>(outer.boundary[0].size());
  ASSERT_GE(innerInterior, kOwnOrderingFrom) << "the inside piece must order itself";
  ASSERT_GE(3 * innerInterior, 2 * outerInterior) << "the inside piece must be two thirds of the disk";

  const FlatteningProblem innerProblem(inner.mesh, inner.boundary[0],
                                       {&source, &inner.globalFace, &inner.globalVertex, nullptr, true});
  const std::shared_ptr<const InteriorFactor> innerFactor = innerProblem.interiorFactor();
  ASSERT_TRUE(innerFactor);
  EXPECT_EQ(innerFactor->ldlt.size(), innerInterior);

  const Flattening alone = flattenLengthPreserving(outer.mesh, outer.boundary[0]);
  const FlatteningProblem started(outer.mesh, outer.boundary[0],
                                  {&source, &outer.globalFace, &outer.globalVertex, innerFactor.get(), true});
  const Flattening cut = started.extend(closeCurve(started.boundaryLengths(), started.boundaryTangents()));
  double apart = 0, size = 0;
  for (int v = 0; v < outer.mesh.numVertices(); ++v) {
    apart = std::max(apart, (alone.uv[v] - cut.uv[v]).norm());
    size = std::max(size, alone.uv[v].norm());
  }
  EXPECT_GT(size, 0.5);
  EXPECT_LT(apart, 1e-10 * size);
  EXPECT_NEAR(alone.maxBoundaryLengthChange, cut.maxBoundaryLengthChange, 1e-12);
  const std::shared_ptr<const InteriorFactor> kept = started.interiorFactor();
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->ldlt.size(), outerInterior);
  // It did start from the inside piece: the inside's vertices keep their rows.
  for (int v = 0; v < sphere.numVertices(); ++v)
    if (innerFactor->row[v] >= 0) {
      ASSERT_EQ(kept->row[v], innerFactor->row[v]) << "vertex " << v;
    }

  // A smaller cap (z > 0.5, 60 % of the disk) is not started from.
  const Patch small = shapes::facesWhere(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.5; });
  const int smallInterior = small.mesh.numVertices() - static_cast<int>(small.boundary[0].size());
  ASSERT_GE(smallInterior, kOwnOrderingFrom);
  ASSERT_LT(3 * smallInterior, 2 * outerInterior);
  const FlatteningProblem smallProblem(small.mesh, small.boundary[0],
                                       {&source, &small.globalFace, &small.globalVertex, nullptr, true});
  const FlatteningProblem afresh(outer.mesh, outer.boundary[0],
                                 {&source, &outer.globalFace, &outer.globalVertex,
                                  smallProblem.interiorFactor().get(), true});
  const std::shared_ptr<const InteriorFactor> own = afresh.interiorFactor();
  ASSERT_TRUE(own);
  int sameRow = 0, smallRows = 0;
  for (int v = 0; v < sphere.numVertices(); ++v)
    if (smallProblem.interiorFactor()->row[v] >= 0) {
      ++smallRows;
      sameRow += own->row[v] == smallProblem.interiorFactor()->row[v];
    }
  EXPECT_LT(sameRow, smallRows / 2) << "the disk took the small cap's order";
}

// The narrowest width of a shape is its least strip across, whatever its turn.
TEST(PolygonWidth, NarrowestWidthIsTheLeastStripAcross) {
  const double turn = 0.5;  // radians
  const Eigen::Rotation2Dd rotation(turn);
  std::vector<Eigen::Vector2d> strip;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1000, 0), Eigen::Vector2d(1000, 100),
                                   Eigen::Vector2d(500, 40), Eigen::Vector2d(0, 100)})  // a notch inside
    strip.push_back(rotation * p + Eigen::Vector2d(7, -3));
  EXPECT_NEAR(narrowestWidth(strip), 100.0, 1e-9);
  // An equilateral triangle of side 2: its height, sqrt(3).
  EXPECT_NEAR(narrowestWidth({{0, 0}, {2, 0}, {1, std::sqrt(3.0)}}), std::sqrt(3.0), 1e-12);
  // A regular 60-gon of radius 1: between 2 cos(pi / 60) and 2.
  std::vector<Eigen::Vector2d> round;
  for (int k = 0; k < 60; ++k) round.emplace_back(std::cos(k * M_PI / 30), std::sin(k * M_PI / 30));
  EXPECT_NEAR(narrowestWidth(round), 2.0 * std::cos(M_PI / 60), 1e-9);
  EXPECT_EQ(narrowestWidth({{0, 0}, {1, 1}, {2, 2}}), 0.0);
  EXPECT_EQ(narrowestWidth({{0, 0}, {1, 1}}), 0.0);
}
