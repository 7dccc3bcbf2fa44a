// Seam straightening and refinement along curves, on shapes whose shortest
// paths are known (flat grids, a box, a prism) and on real Dijkstra seams.
#include "Shapes.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"
#include "mesh/Prepare.h"
#include "mesh/RefineAlongCurves.h"
#include "parts/StructureLine.h"
#include "seams/SeamGraph.h"
#include "seams/SeamStraightening.h"
#include "seams/ShortestPaths.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <tuple>

using namespace plush;

namespace {

// A segment along a vertex path (all of one kind).
SeamSegment segmentAlong(const TriMesh& m, const MeshTopology& topo, const std::vector<int>& path,
                         std::uint8_t kinds = kStructural) {
  SeamSegment s;
  s.vertices = path;
  s.kinds = kinds;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const int e = edgeBetween(topo, path[i], path[i + 1]);
    EXPECT_GE(e, 0) << "not an edge path at " << i;
    s.edges.push_back(e);
    s.length += (m.positions[path[i]] - m.positions[path[i + 1]]).norm();
  }
  return s;
}

// Vertex path of a topology edge chain that ends at `end` (as ShortestPaths returns them).
std::vector<int> chainVertices(const MeshTopology& topo, const std::vector<int>& edges, int end) {
  std::vector<int> path{end};
  for (int e : edges) path.push_back(topo.edges[e][0] == path.back() ? topo.edges[e][1] : topo.edges[e][0]);
  return path;
}

double triangleArea(const TriMesh& m, const std::array<int, 3>& t) {
  return 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
}

double totalArea(const TriMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) a += triangleArea(m, t);
  return a;
}

double smallestAngle(const TriMesh& m, const std::array<int, 3>& t) {
  double best = M_PI;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d u = m.positions[t[(k + 1) % 3]] - m.positions[t[k]];
    const Eigen::Vector3d v = m.positions[t[(k + 2) % 3]] - m.positions[t[k]];
    best = std::min(best, std::atan2(u.cross(v).norm(), u.dot(v)));
  }
  return best;
}

struct RefinementQuality {
  double minAngleDegrees = 180;  // over refined triangles that are not input triangles
  double minAreaRatio = 1;       // child / parent, same triangles
  int cutFaces = 0;
};

// Everything the refined mesh promises, checked from the outside.
void checkRefinement(const TriMesh& input, const std::vector<SeamSegment>& segments, const StraightenedSeams& r,
                     bool closed, RefinementQuality& q) {
  const TriMesh& out = r.mesh;
  const int nv = input.numVertices();
  EXPECT_EQ(out.numVertices(), nv + static_cast<int>(r.newVertexEdge.size()));
  EXPECT_EQ(r.newVertexT.size(), r.newVertexEdge.size());
  for (int v = 0; v < nv; ++v) EXPECT_EQ(out.positions[v], input.positions[v]) << "vertex " << v << " moved";
  for (size_t i = 0; i < r.newVertexEdge.size(); ++i) {
    const auto e = r.newVertexEdge[i];
    const double t = r.newVertexT[i];
    EXPECT_LT(e[0], e[1]);
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0);
    EXPECT_LT((out.positions[nv + i] - ((1 - t) * input.positions[e[0]] + t * input.positions[e[1]])).norm(), 1e-12);
  }
  ASSERT_EQ(out.sourceVertex.size(), out.positions.size());
  for (int v = 0; v < out.numVertices(); ++v)
    EXPECT_EQ(out.sourceVertex[v], v < nv ? (input.sourceVertex.empty() ? v : input.sourceVertex[v]) : -1);
  ASSERT_EQ(r.parentTriangle.size(), out.triangles.size());
  ASSERT_EQ(out.faceLabel.size(), out.triangles.size());
  ASSERT_EQ(out.sourceFace.size(), out.triangles.size());

  // Area per parent, orientation of each child, quality of the cut faces.
  std::vector<double> childArea(input.numTriangles(), 0.0);
  std::vector<int> children(input.numTriangles(), 0);
  for (int f = 0; f < out.numTriangles(); ++f) ++children[r.parentTriangle[f]];
  for (int f = 0; f < out.numTriangles(); ++f) {
    const int p = r.parentTriangle[f];
    const auto& t = out.triangles[f];
    const auto& pt = input.triangles[p];
    const double area = triangleArea(out, t);
    EXPECT_GT(area, 0.0) << "degenerate triangle " << f;
    childArea[p] += area;
    const Eigen::Vector3d n = (out.positions[t[1]] - out.positions[t[0]]).cross(out.positions[t[2]] - out.positions[t[0]]);
    const Eigen::Vector3d np =
        (input.positions[pt[1]] - input.positions[pt[0]]).cross(input.positions[pt[2]] - input.positions[pt[0]]);
    EXPECT_GT(n.dot(np), 0.0) << "triangle " << f << " flipped against its parent";
    EXPECT_EQ(out.faceLabel[f], input.faceLabel.empty() ? 0 : input.faceLabel[p]);
    EXPECT_EQ(out.sourceFace[f], input.sourceFace.empty() ? p : input.sourceFace[p]);
    if (children[p] > 1) {
      q.minAngleDegrees = std::min(q.minAngleDegrees, smallestAngle(out, t) * 180 / M_PI);
      q.minAreaRatio = std::min(q.minAreaRatio, area / triangleArea(input, pt));
    }
  }
  for (int p = 0; p < input.numTriangles(); ++p) {
    EXPECT_NEAR(childArea[p], triangleArea(input, input.triangles[p]), 1e-12 * (1 + triangleArea(input, input.triangles[p])));
    q.cutFaces += children[p] > 1;
  }
  const double a0 = totalArea(input), a1 = totalArea(out);
  EXPECT_NEAR(a1, a0, 1e-9 * a0);

  // Manifold, consistently oriented, same Euler characteristic.
  const MeshTopology t0 = buildTopology(input), t1 = buildTopology(out);
  std::set<std::pair<int, int>> halfEdges;
  for (const auto& t : out.triangles)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(halfEdges.insert({t[k], t[(k + 1) % 3]}).second) << "half-edge twice";
  if (closed) {
    for (int e = 0; e < t1.numEdges(); ++e) EXPECT_EQ(t1.edgeFaces[e].size(), 2u) << "edge " << e;
  }
  EXPECT_EQ(out.numVertices() - t1.numEdges() + out.numTriangles(),
            input.numVertices() - t0.numEdges() + input.numTriangles());

  // Paths: edge paths of the refined mesh with the same ends, meeting only at end nodes.
  EXPECT_EQ(r.paths.size(), segments.size());
  std::map<int, std::vector<std::pair<int, bool>>> uses;  // vertex -> (segment, is an end)
  for (size_t s = 0; s < segments.size(); ++s) {
    const auto& path = r.paths[s];
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), segments[s].vertices.front());
    EXPECT_EQ(path.back(), segments[s].vertices.back());
    for (size_t i = 0; i + 1 < path.size(); ++i)
      EXPECT_GE(edgeBetween(t1, path[i], path[i + 1]), 0) << "segment " << s << " step " << i << " is no edge";
    const bool loop = path.front() == path.back();
    for (size_t i = 0; i + (loop ? 1 : 0) < path.size(); ++i)
      uses[path[i]].push_back({static_cast<int>(s), i == 0 || i + 1 == path.size()});
    if (!r.straightened[s]) {
      EXPECT_EQ(path, segments[s].vertices);
    }
  }
  for (const auto& [v, list] : uses)
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = i + 1; j < list.size(); ++j)
        EXPECT_TRUE(list[i].second && list[j].second && list[i].first != list[j].first)
            << "segments " << list[i].first << " and " << list[j].first << " meet at vertex " << v;
  double after = 0;
  for (size_t s = 0; s < segments.size(); ++s)
    for (size_t i = 0; i + 1 < r.paths[s].size(); ++i)
      after += (out.positions[r.paths[s][i]] - out.positions[r.paths[s][i + 1]]).norm();
  EXPECT_NEAR(after, r.lengthAfter, 1e-9 * (1 + after));
  EXPECT_LE(r.lengthAfter, r.lengthBefore + 1e-12);
}

RefinementQuality expectValidRefinement(const TriMesh& input, const std::vector<SeamSegment>& segments,
                                        const StraightenedSeams& r, bool closed = true) {
  RefinementQuality q;
  checkRefinement(input, segments, r, closed, q);
  return q;
}

// Planar grid of nx x ny cells of size w x h, split along the anti-diagonal
// (p10, p01), counter-clockwise seen from +z.
TriMesh planarGrid(int nx, int ny, double w, double h) {
  TriMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.positions.emplace_back(i * w, j * h, 0.0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Deterministic jitter in [-amount, amount] for vertex i (a small LCG).
double jitter(int i, double amount) {
  std::uint32_t x = 2654435761u * static_cast<std::uint32_t>(i + 1);
  x ^= x >> 13;
  x *= 1274126177u;
  x ^= x >> 16;
  return amount * (2.0 * (x & 0xffff) / 65535.0 - 1.0);
}

// The staircase (a, a) -> (a+1, a) -> (a+1, a+1) -> ... -> (b, b) in grid
// coordinates. Its turn vertices are pushed to the outside of their turns
// (the diagonal ones up-left, the others down-right, by delta cells), so the
// straight line from (a, a) to (b, b) lies in the staircase's corridor.
std::vector<std::pair<int, int>> staircase(int a, int b) {
  std::vector<std::pair<int, int>> steps{{a, a}};
  for (int k = a; k < b; ++k) {
    steps.push_back({k + 1, k});
    steps.push_back({k + 1, k + 1});
  }
  return steps;
}

Eigen::Vector2d staircaseOffset(int i, int j, int a, int b, double delta) {
  if (i == j && i > a && i < b) return {-delta, delta};
  if (i == j + 1 && j >= a && j < b) return {delta, -delta};
  return {0, 0};
}

// Closed box [0, n]^3 with every side an n x n grid split like planarGrid.
TriMesh gridBox(int n) {
  TriMesh m;
  std::map<std::tuple<int, int, int>, int> index;
  auto vertex = [&](const Eigen::Vector3i& p) {
    auto [it, inserted] = index.emplace(std::make_tuple(p.x(), p.y(), p.z()), m.numVertices());
    if (inserted) m.positions.push_back(p.cast<double>());
    return it->second;
  };
  const Eigen::Vector3i X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1), O(0, 0, 0);
  // (origin, U, V) with U x V pointing out of the box.
  const std::vector<std::array<Eigen::Vector3i, 3>> sides = {
      {Eigen::Vector3i(0, 0, n), X, Y}, {Eigen::Vector3i(n, 0, 0), Y, Z}, {O, Z, Y},
      {Eigen::Vector3i(0, n, 0), Z, X}, {O, X, Z},                      {O, Y, X}};
  for (const auto& [origin, u, v] : sides)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto at = [&](int di, int dj) { return vertex(origin + (i + di) * u + (j + dj) * v); };
        m.triangles.push_back({at(0, 0), at(1, 0), at(0, 1)});
        m.triangles.push_back({at(1, 0), at(1, 1), at(0, 1)});
      }
  return m;
}

// Closed prism: `sectors` x `rings` side cells of radius 1 and height `height`
// (side cells split like planarGrid, U around, V up), capped by fans.
TriMesh prism(int sectors, int rings, double height) {
  TriMesh m;
  for (int j = 0; j <= rings; ++j)
    for (int s = 0; s < sectors; ++s) {
      const double a = 2 * M_PI * s / sectors;
      m.positions.emplace_back(std::cos(a), std::sin(a), height * j / rings);
    }
  auto id = [&](int s, int j) { return j * sectors + (s % sectors); };
  for (int j = 0; j < rings; ++j)
    for (int s = 0; s < sectors; ++s) {
      m.triangles.push_back({id(s, j), id(s + 1, j), id(s, j + 1)});
      m.triangles.push_back({id(s + 1, j), id(s + 1, j + 1), id(s, j + 1)});
    }
  const int bottom = m.numVertices(), top = bottom + 1;
  m.positions.emplace_back(0, 0, 0);
  m.positions.emplace_back(0, 0, height);
  for (int s = 0; s < sectors; ++s) {
    m.triangles.push_back({bottom, id(s + 1, 0), id(s, 0)});
    m.triangles.push_back({top, id(s, rings), id(s + 1, rings)});
  }
  return m;
}

// Largest distance of the path's vertices from the line through its ends.
double distanceFromChord(const TriMesh& m, const std::vector<int>& path) {
  const Eigen::Vector3d a = m.positions[path.front()], d = (m.positions[path.back()] - a).normalized();
  double worst = 0;
  for (int v : path) {
    const Eigen::Vector3d p = m.positions[v] - a;
    worst = std::max(worst, (p - p.dot(d) * d).norm());
  }
  return worst;
}

int nearestVertex(const TriMesh& m, const Eigen::Vector3d& p) {
  int best = 0;
  for (int v = 1; v < m.numVertices(); ++v)
    if ((m.positions[v] - p).squaredNorm() < (m.positions[best] - p).squaredNorm()) best = v;
  return best;
}

// `count` vertices spread by farthest-point sampling (Euclidean), from vertex 0.
std::vector<int> spreadVertices(const TriMesh& m, int count) {
  std::vector<int> chosen{0};
  std::vector<double> distance(m.numVertices(), INFINITY);
  while (static_cast<int>(chosen.size()) < count) {
    int best = 0;
    for (int v = 0; v < m.numVertices(); ++v) {
      distance[v] = std::min(distance[v], (m.positions[v] - m.positions[chosen.back()]).norm());
      if (distance[v] > distance[best]) best = v;
    }
    chosen.push_back(best);
  }
  return chosen;
}

// Seams as a designer's pipeline makes them: shortest edge paths between the
// sources, split into segments at junctions and sources.
std::vector<SeamSegment> dijkstraSeams(const TriMesh& m, const MeshTopology& topo, const std::vector<int>& sources) {
  const auto w = edgeLengths(m, topo);
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  for (const auto& path : allPairsShortestPaths(topo, w, sources))
    for (int e : path) kinds[e] = kStructural;
  return seamSegments(m, topo, kinds, w, sources);
}

// Seams as a tree: each source joins the seams so far by its shortest edge
// path to them, so segments are long, as on a real pattern.
std::vector<SeamSegment> treeSeams(const TriMesh& m, const MeshTopology& topo, const std::vector<int>& sources) {
  const auto w = edgeLengths(m, topo);
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  const std::vector<char> allowed(m.numVertices(), 1);
  std::vector<int> tree{sources[0]};
  std::vector<char> inTree(m.numVertices(), 0);
  inTree[sources[0]] = 1;
  for (size_t i = 1; i < sources.size(); ++i) {
    if (inTree[sources[i]]) continue;
    for (int e : shortestPathBetweenSets(topo, w, {sources[i]}, tree, allowed, kinds)) {
      kinds[e] = kStructural;
      for (int v : topo.edges[e])
        if (!inTree[v]) {
          inTree[v] = 1;
          tree.push_back(v);
        }
    }
  }
  return seamSegments(m, topo, kinds, w, sources);
}

PreparedMesh loadSample(const std::string& name) {
  return prepareMesh(readMesh(std::string(PLUSH_SAMPLES_DIR) + "/" + name), name);
}

bool sampleExists(const std::string& name) {
  return std::filesystem::exists(std::string(PLUSH_SAMPLES_DIR) + "/" + name);
}

}  // namespace

TEST(Straighten, StaircaseOnAFlatGridBecomesTheStraightSegment) {
  const int n = 12, a = 1, b = 10;
  const double w = 1.3, h = 0.7, delta = 0.2;
  TriMesh grid = planarGrid(n, n, w, h);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d d = staircaseOffset(i, j, a, b, delta);
      grid.positions[j * (n + 1) + i] += Eigen::Vector3d(d.x() * w, d.y() * h, 0);
    }
  const MeshTopology topo = buildTopology(grid);
  std::vector<int> path;
  for (const auto& [i, j] : staircase(a, b)) path.push_back(j * (n + 1) + i);
  const std::vector<SeamSegment> segments{segmentAlong(grid, topo, path)};
  const double distance = (grid.positions[path.back()] - grid.positions[path.front()]).norm();

  StraightenOptions exact;
  exact.snap = 0;
  const StraightenedSeams r = straightenSeams(grid, topo, segments, exact);
  ASSERT_TRUE(r.straightened[0]);
  EXPECT_NEAR(r.lengthAfter, distance, 1e-9);
  EXPECT_LT(distanceFromChord(r.mesh, r.paths[0]), 1e-9) << "new vertices off the straight line";
  EXPECT_GT(r.newVertexEdge.size(), 10u);
  expectValidRefinement(grid, segments, r, false);

  // With snapping the curve may pass through vertices near the line: a little longer.
  const StraightenedSeams snapped = straightenSeams(grid, topo, segments);
  ASSERT_TRUE(snapped.straightened[0]);
  EXPECT_GE(snapped.lengthAfter, distance - 1e-12);
  EXPECT_LT(snapped.lengthAfter, distance * 1.02);
  expectValidRefinement(grid, segments, snapped, false);
}

TEST(Straighten, StaircaseOnAFlatSideOfAClosedBox) {
  const int n = 10, a = 1, b = 9;
  const double delta = 0.2;
  TriMesh box = gridBox(n);
  std::vector<int> path;
  for (const auto& [i, j] : staircase(a, b)) path.push_back(nearestVertex(box, Eigen::Vector3d(i, j, n)));
  for (auto& p : box.positions)
    if (p.z() == n) {
      const Eigen::Vector2d d = staircaseOffset(int(p.x()), int(p.y()), a, b, delta);
      p += Eigen::Vector3d(d.x(), d.y(), 0);
    }
  const MeshTopology topo = buildTopology(box);
  const std::vector<SeamSegment> segments{segmentAlong(box, topo, path)};
  StraightenOptions exact;
  exact.snap = 0;
  const StraightenedSeams r = straightenSeams(box, topo, segments, exact);
  ASSERT_TRUE(r.straightened[0]);
  EXPECT_NEAR(r.lengthAfter, (b - a) * std::sqrt(2.0), 1e-9);
  EXPECT_LT(distanceFromChord(r.mesh, r.paths[0]), 1e-9);
  expectValidRefinement(box, segments, r);
}

TEST(Straighten, StaircaseOnAPrismSideBecomesTheUnrolledLine) {
  // The side of a prism unrolls into a flat grid of cells 2 sin(pi / S) wide:
  // the straightened staircase is the straight line there (a helix, up to the
  // chords of the circle).
  const int sectors = 24, rings = 12, steps = 9;
  const double height = 3.0, cellHeight = height / rings, delta = 0.2;
  TriMesh p = prism(sectors, rings, height);
  auto id = [&](int s, int j) { return j * sectors + (s % sectors); };
  const int s0 = 3, j0 = 1;
  for (int j = 0; j <= rings; ++j)
    for (int s = 0; s < sectors; ++s)
      p.positions[id(s, j)].z() += staircaseOffset(s - s0, j - j0, 0, steps, delta).y() * cellHeight;
  const MeshTopology topo = buildTopology(p);
  std::vector<int> path;
  for (const auto& [i, j] : staircase(0, steps)) path.push_back(id(s0 + i, j0 + j));
  const std::vector<SeamSegment> segments{segmentAlong(p, topo, path)};
  StraightenOptions exact;
  exact.snap = 0;
  const StraightenedSeams r = straightenSeams(p, topo, segments, exact);
  ASSERT_TRUE(r.straightened[0]);
  const double cellWidth = 2 * std::sin(M_PI / sectors);
  const double unrolled = std::hypot(steps * cellWidth, steps * cellHeight);
  EXPECT_NEAR(r.lengthAfter, unrolled, 1e-9);
  const double helix = std::hypot(steps * 2 * M_PI / sectors, steps * cellHeight);
  EXPECT_NEAR(r.lengthAfter, helix, 0.005 * helix);
  expectValidRefinement(p, segments, r);
}

TEST(Straighten, DijkstraPathOnACapsuleSideBecomesAHelix) {
  const double halfLength = 1.0, radius = 0.4;
  const TriMesh capsule = shapes::capsule(halfLength, radius, 0.05);
  const MeshTopology topo = buildTopology(capsule);
  const double turn = 1.4, z0 = -0.7, z1 = 0.7;
  const int a = nearestVertex(capsule, Eigen::Vector3d(radius, 0, z0));
  const int b = nearestVertex(capsule, Eigen::Vector3d(radius * std::cos(turn), radius * std::sin(turn), z1));
  const auto paths = allPairsShortestPaths(topo, edgeLengths(capsule, topo), {a, b});
  const std::vector<SeamSegment> segments{segmentAlong(capsule, topo, chainVertices(topo, paths[0], b))};
  const StraightenedSeams r = straightenSeams(capsule, topo, segments);
  ASSERT_TRUE(r.straightened[0]);
  // The geodesic between the two vertices on the ideal cylinder.
  const Eigen::Vector3d pa = capsule.positions[a], pb = capsule.positions[b];
  const double angle = std::abs(std::atan2(pb.y(), pb.x()) - std::atan2(pa.y(), pa.x()));
  const double helix = std::hypot(radius * angle, pb.z() - pa.z());
  EXPECT_NEAR(r.lengthAfter, helix, 0.01 * helix);
  EXPECT_LT(r.lengthAfter, r.lengthBefore);
  expectValidRefinement(capsule, segments, r);
  StraightenOptions flip;
  flip.flipAtBends = true;
  const StraightenedSeams f = straightenSeams(capsule, topo, segments, flip);
  EXPECT_LE(f.lengthAfter, r.lengthAfter + 1e-12);
  EXPECT_NEAR(f.lengthAfter, helix, 0.01 * helix);
  expectValidRefinement(capsule, segments, f);
}

TEST(Straighten, IcosphereDijkstraSeamsGiveAValidRefinement) {
  const TriMesh sphere = shapes::icosphere(4, 1.0);
  const MeshTopology topo = buildTopology(sphere);
  const auto segments = dijkstraSeams(sphere, topo, spreadVertices(sphere, 7));
  ASSERT_GE(segments.size(), 6u);
  const StraightenedSeams r = straightenSeams(sphere, topo, segments);
  EXPECT_LT(r.lengthAfter, r.lengthBefore);
  const RefinementQuality q = expectValidRefinement(sphere, segments, r);
  EXPECT_GT(q.minAreaRatio, 0.0);
}

TEST(Straighten, BearDijkstraSeamsGiveAValidRefinement) {
  if (!sampleExists("bear.off")) GTEST_SKIP() << "bear.off missing: run ./run.sh samples";
  const TriMesh bear = loadSample("bear.off").mesh;
  const MeshTopology topo = buildTopology(bear);
  const auto sources = spreadVertices(bear, 40);
  const auto segments = treeSeams(bear, topo, sources);
  ASSERT_GE(segments.size(), 40u);

  for (bool flip : {false, true}) {
    StraightenOptions options;
    options.flipAtBends = flip;
    const StraightenedSeams r = straightenSeams(bear, topo, segments, options);
    EXPECT_LT(r.lengthAfter, r.lengthBefore);
    EXPECT_GT(zigZagRatio(r), 1.03);
    expectValidRefinement(bear, segments, r);

    // Same input, same output.
    const StraightenedSeams again = straightenSeams(bear, topo, segments, options);
    EXPECT_EQ(again.mesh.triangles, r.mesh.triangles);
    EXPECT_EQ(again.mesh.positions, r.mesh.positions);
    EXPECT_EQ(again.paths, r.paths);
  }
}

TEST(Straighten, BearDenseSeamNetworkStaysValid) {
  // All shortest paths between 12 spread vertices: hundreds of short segments
  // crowding each other near the sources, many conflicts to resolve.
  if (!sampleExists("bear.off")) GTEST_SKIP() << "bear.off missing: run ./run.sh samples";
  const TriMesh bear = loadSample("bear.off").mesh;
  const MeshTopology topo = buildTopology(bear);
  const auto segments = dijkstraSeams(bear, topo, spreadVertices(bear, 12));
  ASSERT_GE(segments.size(), 100u);
  for (bool flip : {false, true}) {
    StraightenOptions options;
    options.flipAtBends = flip;
    const StraightenedSeams r = straightenSeams(bear, topo, segments, options);
    EXPECT_LT(r.lengthAfter, r.lengthBefore);
    expectValidRefinement(bear, segments, r);
  }
}

TEST(Straighten, SegmentsLeavingANodeAtANarrowAngle) {
  // A jittered grid, so shortest edge paths zig-zag around the straight line.
  const int n = 40;
  TriMesh grid = planarGrid(n, n, 1.0, 1.0);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) grid.positions[id(i, j)] += Eigen::Vector3d(jitter(2 * id(i, j), 0.3), jitter(2 * id(i, j) + 1, 0.3), 0);
  const MeshTopology topo = buildTopology(grid);
  const auto w = edgeLengths(grid, topo);
  const int node = id(3, 3);
  // Two targets 5 degrees apart seen from the node; the second path avoids the first.
  const int t1 = id(37, 30), t2 = id(36, 33);
  std::vector<char> allowed(grid.numVertices(), 1);
  const std::vector<std::uint8_t> none(topo.numEdges(), 0);
  const auto p1 = chainVertices(topo, shortestPathBetweenSets(topo, w, {t1}, {node}, allowed, none), node);
  ASSERT_EQ(p1.back(), t1);
  for (int v : p1) allowed[v] = v == node;
  const auto p2 = chainVertices(topo, shortestPathBetweenSets(topo, w, {t2}, {node}, allowed, none), node);
  ASSERT_EQ(p2.back(), t2);
  const std::vector<SeamSegment> segments{segmentAlong(grid, topo, p1), segmentAlong(grid, topo, p2)};
  const double straight = (grid.positions[t1] - grid.positions[node]).norm() + (grid.positions[t2] - grid.positions[node]).norm();
  for (double snap : {0.0, 0.15}) {
    StraightenOptions options;
    options.snap = snap;
    const StraightenedSeams r = straightenSeams(grid, topo, segments, options);
    EXPECT_TRUE(r.straightened[0] || r.straightened[1]);
    EXPECT_LT(r.lengthAfter, r.lengthBefore);
    EXPECT_LT(r.lengthAfter, 1.06 * straight);  // the second path is pushed around the first
    expectValidRefinement(grid, segments, r, false);
  }
}

TEST(Straighten, ClosedLoopKeepsItsStartVertex) {
  const TriMesh sphere = shapes::icosphere(4, 1.0);
  const MeshTopology topo = buildTopology(sphere);
  const auto w = edgeLengths(sphere, topo);
  // A loop from two paths between vertices a quarter turn apart, the second avoiding the first.
  const int a = nearestVertex(sphere, Eigen::Vector3d(1, 0, 0.3).normalized());
  const int b = nearestVertex(sphere, Eigen::Vector3d(0, 1, -0.3).normalized());
  std::vector<char> allowed(sphere.numVertices(), 1);
  const std::vector<std::uint8_t> none(topo.numEdges(), 0);
  const auto e1 = shortestPathBetweenSets(topo, w, {b}, {a}, allowed, none);
  for (int v : chainVertices(topo, e1, a)) allowed[v] = v == a || v == b;
  // Forbid the first path's edges too, so the way back is a different chain.
  std::vector<std::uint8_t> used(topo.numEdges(), 0);
  for (int e : e1) used[e] = 1;
  const auto e2 = shortestPathBetweenSets(topo, w, {a}, {b}, allowed, used);
  ASSERT_FALSE(e2.empty());
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  for (int e : e1) kinds[e] = kStructural;
  for (int e : e2) kinds[e] = kStructural;
  const auto segments = seamSegments(sphere, topo, kinds, w, {});
  ASSERT_EQ(segments.size(), 1u);
  ASSERT_EQ(segments[0].vertices.front(), segments[0].vertices.back());
  const StraightenedSeams r = straightenSeams(sphere, topo, segments);
  ASSERT_TRUE(r.straightened[0]);
  EXPECT_LT(r.lengthAfter, r.lengthBefore);
  EXPECT_EQ(r.paths[0].front(), segments[0].vertices.front());
  EXPECT_EQ(r.paths[0].back(), segments[0].vertices.front());
  expectValidRefinement(sphere, segments, r);
}

TEST(Straighten, TextureSeamsStayOnTheirEdges) {
  const TriMesh sphere = shapes::icosphere(3, 1.0);
  const MeshTopology topo = buildTopology(sphere);
  const int a = 0, b = nearestVertex(sphere, Eigen::Vector3d(0.3, -0.9, 0.2).normalized());
  const auto paths = allPairsShortestPaths(topo, edgeLengths(sphere, topo), {a, b});
  const auto path = chainVertices(topo, paths[0], b);
  const std::vector<SeamSegment> texture{segmentAlong(sphere, topo, path, kTexture)};
  const StraightenedSeams kept = straightenSeams(sphere, topo, texture);
  EXPECT_FALSE(kept.straightened[0]);
  EXPECT_EQ(kept.paths[0], path);
  EXPECT_EQ(kept.mesh.triangles, sphere.triangles);
  EXPECT_TRUE(kept.newVertexEdge.empty());
  EXPECT_DOUBLE_EQ(zigZagRatio(kept), 1.0);
  expectValidRefinement(sphere, texture, kept);

  StraightenOptions moveTexture;
  moveTexture.keepTexture = false;
  const StraightenedSeams moved = straightenSeams(sphere, topo, texture, moveTexture);
  EXPECT_TRUE(moved.straightened[0]);
  EXPECT_LT(moved.lengthAfter, moved.lengthBefore);
  expectValidRefinement(sphere, texture, moved);
}

TEST(Straighten, ConflictsFoundBetweenCurves) {
  // Two chords crossing inside one triangle, and a curve through another's vertex.
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  const MeshTopology topo = buildTopology(m);
  const int e01 = edgeBetween(topo, 0, 1), e12 = edgeBetween(topo, 1, 2), e02 = edgeBetween(topo, 0, 2);
  auto at = [&](int e, int from, double s) {  // point at s from vertex `from` along e
    return SurfaceCurvePoint{-1, e, topo.edges[e][0] == from ? s : 1 - s};
  };
  SurfaceCurve c1{{{0, -1, 0}, at(e12, 1, 0.5)}, {0}};  // from corner 0 to the middle of 1-2
  SurfaceCurve c2{{at(e01, 0, 0.5), {2, -1, 0}}, {0}};  // from the middle of 0-1 to corner 2
  SurfaceCurve c3{{at(e01, 0, 0.3), at(e02, 0, 0.3)}, {0}};  // cuts corner 0 off: crosses c1 only
  // c1 and c2 cross, and c1 crosses c3.
  const auto conflicts = findCurveConflicts(m, topo, {c1, c2, c3});
  EXPECT_EQ(conflicts, (std::vector<std::pair<int, int>>{{0, 1}, {0, 2}}));
  SurfaceCurve alongSide{{{0, -1, 0}, at(e01, 0, 0.5)}, {0}};  // runs along side 0-1: degenerate
  EXPECT_EQ(findCurveConflicts(m, topo, {alongSide}), (std::vector<std::pair<int, int>>{{0, 0}}));
}

// Structure lines (parts/StructureLine): part boundaries as splines on the surface.

TEST(StructureLine, CatmullRomInterpolatesItsControlPoints) {
  const Eigen::Vector3d p0(0, 0, 0), p1(1, 0, 0), p2(2, 1, 0), p3(3, 1, 1);
  EXPECT_LT((catmullRomPoint(p0, p1, p2, p3, 0.0) - p1).norm(), 1e-12);
  EXPECT_LT((catmullRomPoint(p0, p1, p2, p3, 1.0) - p2).norm(), 1e-12);
  // Evenly spaced points on a line give the line, evenly.
  const Eigen::Vector3d d(0.3, -0.2, 0.5);
  EXPECT_LT((catmullRomPoint(0 * d, 1 * d, 2 * d, 3 * d, 0.25) - 1.25 * d).norm(), 1e-12);
}

TEST(StructureLine, ChordHeightKeepsTheCornersOfAnLShapedChain) {
  const int n = 20;
  const TriMesh grid = planarGrid(n, n, 1.0, 1.0);
  std::vector<int> straight, corner;
  for (int i = 0; i <= n; ++i) straight.push_back(i);             // along the bottom row
  for (int i = 0; i <= 10; ++i) corner.push_back(i);              // 10 right ...
  for (int j = 1; j <= 10; ++j) corner.push_back(j * (n + 1) + 10);  // ... then 10 up
  // Straight: control points by arc length alone, every 5 edges.
  EXPECT_EQ(chordHeightControlPoints(grid, straight), (std::vector<int>{0, 5, 10, 15, 20}));
  // The corner is 3.5 edges off the chord of its interval: it becomes a control point.
  const std::vector<int> controls = chordHeightControlPoints(grid, corner);
  EXPECT_NE(std::find(controls.begin(), controls.end(), 10), controls.end());
  EXPECT_EQ(controls.front(), 0);
  EXPECT_EQ(controls.back(), 20);
}

TEST(StructureLine, JaggedPartBoundaryOnASphereBecomesItsCircle) {
  // Two parts of a sphere split by a tilted plane: the boundary on the mesh
  // edges is a staircase around the circle where the plane cuts the sphere.
  const TriMesh sphere = shapes::icosphere(4, 1.0);
  const MeshTopology topo = buildTopology(sphere);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  const double offset = 0.3;
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    const bool a = triangleCentroid(sphere, faces[0]).dot(normal) > offset;
    const bool b = triangleCentroid(sphere, faces[1]).dot(normal) > offset;
    if (a != b) kinds[e] = kSegmentation;
  }
  const auto segments = seamSegments(sphere, topo, kinds, edgeLengths(sphere, topo), {});
  ASSERT_EQ(segments.size(), 1u);
  const double circle = 2 * M_PI * std::sqrt(1 - offset * offset);
  const double edge = shapes::meanEdgeLength(sphere);

  StraightenOptions options;
  options.structureLineKinds = kSegmentation;
  const StraightenedSeams r = straightenSeams(sphere, topo, segments, options);
  ASSERT_TRUE(r.straightened[0]);
  ASSERT_TRUE(r.structureLine[0]);
  expectValidRefinement(sphere, segments, r);
  // On the edges the boundary is far longer than the circle; the structure
  // line is within a few per cent of it (inscribed, so a little shorter) and
  // stays close to the plane, on the surface.
  EXPECT_GT(r.lengthBefore, 1.15 * circle);
  EXPECT_NEAR(r.lengthAfter, circle, 0.02 * circle);
  EXPECT_GT(zigZagRatio(r), 1.15);
  // Distance from the plane, mean and largest, along the line and along the
  // chain (the loop's first vertex stays on the chain, so the largest is
  // bounded by the chain's).
  auto offPlane = [&](const TriMesh& m, const std::vector<int>& path) {
    double sum = 0, largest = 0;
    for (int v : path) {
      const double d = std::abs(m.positions[v].dot(normal) - offset);
      sum += d, largest = std::max(largest, d);
    }
    return std::pair<double, double>(sum / path.size(), largest);
  };
  const auto [lineMean, lineLargest] = offPlane(r.mesh, r.paths[0]);
  const auto [chainMean, chainLargest] = offPlane(sphere, segments[0].vertices);
  EXPECT_LT(lineMean, 0.5 * chainMean);
  EXPECT_LE(lineLargest, chainLargest);
  EXPECT_LT(lineLargest, 0.75 * edge);
  for (int v : r.paths[0]) EXPECT_NEAR(r.mesh.positions[v].norm(), 1.0, 0.02) << "vertex " << v << " off the sphere";

  // Without the option the same boundary is pulled taut instead.
  const StraightenedSeams taut = straightenSeams(sphere, topo, segments);
  EXPECT_TRUE(taut.straightened[0]);
  EXPECT_FALSE(taut.structureLine[0]);
}
