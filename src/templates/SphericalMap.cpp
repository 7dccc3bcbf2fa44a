#include "templates/SphericalMap.h"

#include "fields/Laplacian.h"
#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <string>

namespace plush {
namespace {

std::string edgeName(const std::array<int, 2>& e) { return std::to_string(e[0]) + "-" + std::to_string(e[1]); }

// Rejects what the flow cannot map one-to-one to the sphere, with a count and
// an example; returns the topology for the repair.
MeshTopology checkClosedGenus0(const TriMesh& mesh) {
  MeshTopology topo = buildTopology(mesh);
  int boundary = 0, nonManifold = 0, boundaryExample = -1, nonManifoldExample = -1;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const std::size_t faces = topo.edgeFaces[e].size();
    if (faces == 1 && boundary++ == 0) boundaryExample = e;
    if (faces > 2 && nonManifold++ == 0) nonManifoldExample = e;
  }
  if (boundary > 0)
    throw InvalidInput("spherical map: the mesh is not closed: " + std::to_string(boundary) +
                       " boundary edges (e.g. edge " + edgeName(topo.edges[boundaryExample]) + ")");
  if (nonManifold > 0)
    throw InvalidInput("spherical map: the mesh is not manifold: " + std::to_string(nonManifold) +
                       " edges with more than two faces (e.g. edge " +
                       edgeName(topo.edges[nonManifoldExample]) + ")");
  int unreferenced = 0, unreferencedExample = -1;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (topo.vertexFaces[v].empty() && unreferenced++ == 0) unreferencedExample = v;
  // An isolated vertex has no mass and no stiffness: the flow's matrix would be singular.
  if (unreferenced > 0)
    throw InvalidInput("spherical map: " + std::to_string(unreferenced) + " vertices are in no triangle (e.g. vertex " +
                       std::to_string(unreferencedExample) + ")");
  std::vector<int> componentOfFace;
  const int components = faceComponents(topo, mesh.numTriangles(), componentOfFace);
  if (components != 1) {
    const int example = static_cast<int>(
        std::find_if(componentOfFace.begin(), componentOfFace.end(), [](int c) { return c != 0; }) -
        componentOfFace.begin());
    throw InvalidInput("spherical map: the mesh has " + std::to_string(components) +
                       " connected components, not 1 (e.g. face " + std::to_string(example) +
                       " is not connected to face 0)");
  }
  const int chi = mesh.numVertices() - topo.numEdges() + mesh.numTriangles();
  if (chi != 2)
    throw InvalidInput("spherical map: the surface is not a sphere topologically: V - E + F = " +
                       std::to_string(mesh.numVertices()) + " - " + std::to_string(topo.numEdges()) + " + " +
                       std::to_string(mesh.numTriangles()) + " = " + std::to_string(chi) + " (genus " +
                       std::to_string((2 - chi) / 2) + "), not 2");
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
  // Inside out, every spherical triangle would come out flipped.
  if (!(volume > 0))
    throw InvalidInput("spherical map: the triangles are clockwise seen from outside (signed volume " +
                       std::to_string(volume) + " over all " + std::to_string(mesh.numTriangles()) +
                       " triangles)");
  return topo;
}

// Moves the surface's area centroid to the origin and scales it to unit area.
void centreAndScale(TriMesh& surface) {
  const double area = surfaceArea(surface);
  if (!(area > 0)) throw SolverFailure("spherical map: the flow collapsed the surface to zero area");
  const Eigen::Vector3d centroid = areaCentroid(surface);
  const double scale = 1.0 / std::sqrt(area);
  for (auto& p : surface.positions) p = (p - centroid) * scale;
}

// (max - min) / mean of the vertices' distances to the origin (the centroid after centreAndScale).
double radiusSpread(const TriMesh& surface) {
  double lo = INFINITY, hi = 0, sum = 0;
  for (const auto& p : surface.positions) {
    const double r = p.norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    sum += r;
  }
  return sum > 0 ? (hi - lo) / (sum / surface.numVertices()) : INFINITY;
}

// det(a, b, c) = a . ((b - a) x (c - a)): twice the flat triangle's area times
// the signed distance of its plane from the centre. A distance below 1e-6 is
// a flip, or a triangle stretched across half the sphere (two vertices nearly
// antipodal, where a collapsing flow leaves them with det ~ 1e-17 > 0).
constexpr double kMinPlaneDistance = 1e-6;

std::vector<int> flippedFaces(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& u) {
  std::vector<int> out;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const Eigen::Vector3d &a = u[mesh.triangles[f][0]], &b = u[mesh.triangles[f][1]], &c = u[mesh.triangles[f][2]];
    if (a.dot(b.cross(c)) <= kMinPlaneDistance * (b - a).cross(c - a).norm()) out.push_back(f);
  }
  return out;
}

// Vertices whose star does not wind once around them. Positive triangles
// alone do not make the map one-to-one: a star can wrap twice around its
// vertex (a branch point), and the sphere is then covered more than once.
// The signed corner angles, each in (-pi, pi], add up to 2 pi times the winding.
std::vector<int> foldedVertices(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& u) {
  std::vector<double> turn(mesh.numVertices(), 0.0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = u[t[k]];
      const Eigen::Vector3d tb = u[t[(k + 1) % 3]] - a.dot(u[t[(k + 1) % 3]]) * a;
      const Eigen::Vector3d tc = u[t[(k + 2) % 3]] - a.dot(u[t[(k + 2) % 3]]) * a;
      turn[t[k]] += std::atan2(a.dot(tb.cross(tc)), tb.dot(tc));
    }
  std::vector<int> out;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (std::lround(turn[v] / (2 * M_PI)) != 1) out.push_back(v);
  return out;
}

// Spherical Tutte smoothing (Gauss-Seidel, uniform weights) on the vertices
// within a few rings of flipped triangles and folded vertices; the rings grow
// every 10 sweeps when a small neighbourhood cannot untangle. Returns the
// sweeps used.
int repairFlips(const TriMesh& mesh, const MeshTopology& topo, int maxSweeps, std::vector<Eigen::Vector3d>& u) {
  std::vector<int> mark(mesh.numVertices(), -1);
  int sweep = 0;
  for (; sweep < maxSweeps; ++sweep) {
    std::vector<int> region;
    auto add = [&](int v) {
      if (mark[v] == sweep) return;
      mark[v] = sweep;
      region.push_back(v);
    };
    for (int f : flippedFaces(mesh, u))
      for (int v : mesh.triangles[f]) add(v);
    for (int v : foldedVertices(mesh, u)) add(v);
    if (region.empty()) break;
    const int rings = 1 + sweep / 10;
    for (std::size_t begin = 0, r = 0; r < static_cast<std::size_t>(rings); ++r) {
      const std::size_t end = region.size();
      for (std::size_t i = begin; i < end; ++i)
        for (int w : topo.vertexNeighbours[region[i]]) add(w);
      begin = end;
    }
    // Sorted so the sweep order, hence the result, does not depend on the flip order.
    std::sort(region.begin(), region.end());
    for (int v : region) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : topo.vertexNeighbours[v]) mean += u[w];
      const double len = mean.norm();
      if (len > 0) u[v] = mean / len;
    }
  }
  return sweep;
}

// The (theta, phi) of a unit vector; atan2 keeps theta accurate near the poles.
double polarAngle(const Eigen::Vector3d& u) { return std::atan2(std::hypot(u.x(), u.y()), u.z()); }
double azimuth(const Eigen::Vector3d& u) { return std::atan2(u.y(), u.x()); }

}  // namespace

double sphericalTriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Van Oosterom and Strackee: tan(E / 2) = det(a, b, c) / (1 + a.b + b.c + c.a).
  return 2.0 * std::atan2(a.dot(b.cross(c)), 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
}

SphericalMap sphericalMap(const TriMesh& mesh, const SphericalMapOptions& options) {
  const MeshTopology topo = checkClosedGenus0(mesh);
  const int n = mesh.numVertices();
  SphericalMap out;

  TriMesh surface;
  surface.positions = mesh.positions;
  surface.triangles = mesh.triangles;
  centreAndScale(surface);
  // C_0 stays the input's, which is what conformalizes the flow: the plain
  // flow's Laplacian of the current surface is what pinches necks into
  // singularities.
  const SparseMatrix c0 = cotanStiffness(mesh);
  SparseMatrix system = options.timeStep * c0;
  Eigen::SimplicialLDLT<SparseMatrix> solver;
  solver.analyzePattern(system);  // the pattern is C_0's at every step
  Eigen::MatrixXd x(n, 3);
  while (true) {
    out.radiusSpread = radiusSpread(surface);
    if (out.radiusSpread < options.roundness || out.flowSteps >= options.maxFlowSteps) break;
    const Eigen::VectorXd mass = vertexAreas(surface);
    system = options.timeStep * c0;
    for (int v = 0; v < n; ++v) system.coeffRef(v, v) += mass[v];
    solver.factorize(system);
    if (solver.info() != Eigen::Success)
      throw SolverFailure("spherical map: the flow step " + std::to_string(out.flowSteps + 1) +
                          " could not be factorised");
    for (int v = 0; v < n; ++v) x.row(v) = mass[v] * surface.positions[v].transpose();
    x = solver.solve(x).eval();
    if (solver.info() != Eigen::Success || !x.allFinite())
      throw SolverFailure("spherical map: the flow step " + std::to_string(out.flowSteps + 1) + " failed");
    const std::vector<Eigen::Vector3d> before = surface.positions;
    for (int v = 0; v < n; ++v) surface.positions[v] = x.row(v).transpose();
    centreAndScale(surface);
    ++out.flowSteps;
    double move = 0;
    for (int v = 0; v < n; ++v)
      move = std::max(move, (surface.positions[v].normalized() - before[v].normalized()).norm());
    if (move < options.settled) {
      out.radiusSpread = radiusSpread(surface);
      break;
    }
  }

  out.onSphere.resize(n);
  for (int v = 0; v < n; ++v) {
    const double r = surface.positions[v].norm();
    // A vertex at the centroid has no direction; the repair's smoothing gives it one.
    out.onSphere[v] = r > 0 ? Eigen::Vector3d(surface.positions[v] / r) : Eigen::Vector3d::UnitZ();
  }
  out.flippedBeforeRepair = static_cast<int>(flippedFaces(mesh, out.onSphere).size());
  out.foldedBeforeRepair = static_cast<int>(foldedVertices(mesh, out.onSphere).size());
  if (out.flippedBeforeRepair > 0 || out.foldedBeforeRepair > 0)
    out.repairSweeps = repairFlips(mesh, topo, options.maxRepairSweeps, out.onSphere);
  out.flippedTriangles = static_cast<int>(flippedFaces(mesh, out.onSphere).size());
  out.foldedVertices = static_cast<int>(foldedVertices(mesh, out.onSphere).size());

  double total = 0;
  std::vector<double> faceArea(mesh.numTriangles());
  for (int f = 0; f < mesh.numTriangles(); ++f) total += faceArea[f] = triangleArea(mesh, f);
  // Flipped or degenerate triangles have no positive share; the floor keeps
  // their log finite (and large, as it should be).
  constexpr double kMinShare = 1e-12;
  double distortion = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    const double sphereShare =
        sphericalTriangleArea(out.onSphere[t[0]], out.onSphere[t[1]], out.onSphere[t[2]]) / (4.0 * M_PI);
    const double surfaceShare = faceArea[f] / total;
    distortion += std::abs(std::log(std::max(sphereShare, kMinShare) / std::max(surfaceShare, kMinShare)));
  }
  out.areaDistortion = distortion / mesh.numTriangles();
  return out;
}

SphereLocator::SphereLocator(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& onSphere)
    : triangles_(mesh.triangles), onSphere_(onSphere) {
  if (static_cast<int>(onSphere.size()) != mesh.numVertices())
    throw InvalidInput("sphere locator: " + std::to_string(onSphere.size()) + " sphere points for " +
                       std::to_string(mesh.numVertices()) + " vertices");
  for (auto& u : onSphere_) u.normalize();
  const int nf = mesh.numTriangles();
  // About one triangle per cell on the sphere's equator, fewer towards the poles.
  rows_ = std::max(4, static_cast<int>(std::lround(std::sqrt(nf / 2.0))));
  columns_ = 2 * rows_;
  // Each triangle goes into the cells its bounding cap touches: the cap about
  // the normalised vertex mean through the farthest vertex contains the whole
  // spherical triangle while its radius is below pi / 2 (caps are convex).
  constexpr double kMargin = 1e-8;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(rows_) * columns_);
  for (int f = 0; f < nf; ++f) {
    const auto& t = triangles_[f];
    const Eigen::Vector3d sum = onSphere_[t[0]] + onSphere_[t[1]] + onSphere_[t[2]];
    double radius = M_PI;
    Eigen::Vector3d centre = Eigen::Vector3d::UnitZ();
    if (sum.norm() > 1e-12) {
      centre = sum.normalized();
      radius = 0;
      for (int v : t)
        radius = std::max(radius, std::atan2(centre.cross(onSphere_[v]).norm(), centre.dot(onSphere_[v])));
      radius += kMargin;
    }
    if (radius >= 0.5 * M_PI) {
      for (auto& cell : cells) cell.push_back(f);
      continue;
    }
    const double theta = polarAngle(centre), phi = azimuth(centre);
    const int row0 = std::clamp(static_cast<int>(std::floor((theta - radius) / M_PI * rows_)), 0, rows_ - 1);
    const int row1 = std::clamp(static_cast<int>(std::floor((theta + radius) / M_PI * rows_)), 0, rows_ - 1);
    int column0 = 0, column1 = columns_ - 1;
    if (theta - radius > 0 && theta + radius < M_PI) {
      // Longitude half-width of a cap that leaves both poles out.
      const double halfWidth = std::asin(std::min(1.0, std::sin(radius) / std::sin(theta)));
      column0 = static_cast<int>(std::floor((phi - halfWidth + M_PI) / (2 * M_PI) * columns_));
      column1 = static_cast<int>(std::floor((phi + halfWidth + M_PI) / (2 * M_PI) * columns_));
      if (column1 - column0 >= columns_) column0 = 0, column1 = columns_ - 1;
    }
    for (int row = row0; row <= row1; ++row)
      for (int column = column0; column <= column1; ++column)
        cells[static_cast<std::size_t>(row) * columns_ + (column % columns_ + columns_) % columns_].push_back(f);
  }
  cellStart_.assign(cells.size() + 1, 0);
  for (std::size_t k = 0; k < cells.size(); ++k) cellStart_[k + 1] = cellStart_[k] + static_cast<int>(cells[k].size());
  cellFaces_.reserve(cellStart_.back());
  for (const auto& cell : cells) cellFaces_.insert(cellFaces_.end(), cell.begin(), cell.end());
}

int SphereLocator::cellOf(const Eigen::Vector3d& u) const {
  const int row = std::min(rows_ - 1, static_cast<int>(polarAngle(u) / M_PI * rows_));
  const int column = static_cast<int>(std::floor((azimuth(u) + M_PI) / (2 * M_PI) * columns_)) % columns_;
  return row * columns_ + column;
}

bool SphereLocator::inside(int face, const Eigen::Vector3d& d, Eigen::Vector3d& weights) const {
  const auto& t = triangles_[face];
  const Eigen::Vector3d& a = onSphere_[t[0]];
  const Eigen::Vector3d& b = onSphere_[t[1]];
  const Eigen::Vector3d& c = onSphere_[t[2]];
  // weights[k] = det of d with the edge opposite corner k, proportional to the
  // hit's barycentric k. Each directed edge pq is always evaluated as
  // (p x q) . d, and its twin's (q x p) . d is exactly the negative, so
  // neighbouring triangles leave no gap between them.
  weights = Eigen::Vector3d(b.cross(c).dot(d), c.cross(a).dot(d), a.cross(b).dot(d));
  // The hemisphere test rejects the antipodal cone a flipped triangle's signs also accept.
  return weights.minCoeff() >= 0.0 && weights.sum() > 0.0 && (a + b + c).dot(d) > 0.0;
}

SurfacePoint SphereLocator::locate(const Eigen::Vector3d& direction) const {
  const double len = direction.norm();
  if (!(len > 0) || !std::isfinite(len)) throw InvalidInput("sphere locator: the direction is zero or not finite");
  const Eigen::Vector3d d = direction / len;
  SurfacePoint out;
  Eigen::Vector3d w;
  auto found = [&](int f) {
    out.face = f;
    out.barycentric = w / w.sum();
    return out;
  };
  const int cell = cellOf(d);
  for (int k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
    if (inside(cellFaces_[k], d, w)) return found(cellFaces_[k]);
  // Only flips (or a cap the grid missed) get here: every triangle, then the nearest.
  const int nf = static_cast<int>(triangles_.size());
  for (int f = 0; f < nf; ++f)
    if (inside(f, d, w)) return found(f);
  double best = -INFINITY;
  for (int f = 0; f < nf; ++f) {
    const auto& t = triangles_[f];
    const Eigen::Vector3d& a = onSphere_[t[0]];
    const Eigen::Vector3d& b = onSphere_[t[1]];
    const Eigen::Vector3d& c = onSphere_[t[2]];
    if ((a + b + c).dot(d) <= 0.0) continue;
    // The sine of the angle to the farthest edge circle outside which d lies: the
    // triangle that d lies least outside of.
    const Eigen::Vector3d n[3] = {b.cross(c), c.cross(a), a.cross(b)};
    double score = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const double nl = n[k].norm();
      score = std::min(score, nl > 0 ? n[k].dot(d) / nl : 0.0);
    }
    if (score > best) {
      best = score;
      out.face = f;
      Eigen::Vector3d clamped(std::max(0.0, n[0].dot(d)), std::max(0.0, n[1].dot(d)), std::max(0.0, n[2].dot(d)));
      out.barycentric =
          clamped.sum() > 0 ? Eigen::Vector3d(clamped / clamped.sum()) : Eigen::Vector3d::Constant(1.0 / 3);
    }
  }
  return out;
}

}  // namespace plush
