#include "mesh/AlphaWrap.h"

#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"
#include "mesh/SurfaceMeshConversion.h"
#include "mesh/UnionFind.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace plush {
namespace {

using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using TrianglePrimitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, TrianglePrimitive>>;

Point toPoint(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

std::vector<Triangle> trianglesOf(const TriMesh& mesh) {
  std::vector<Triangle> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    out.emplace_back(toPoint(mesh.positions[t[0]]), toPoint(mesh.positions[t[1]]), toPoint(mesh.positions[t[2]]));
  return out;
}

// Each open boundary loop of `mesh` closed by a fan from its vertices'
// centroid, appended to the mesh (the fan's faces labelled as the face
// beside each edge; `label` grows with them). The fan may be crooked or cut
// through the surface: it is only a wall the carving ball cannot pass, so
// the wrap closes the hole as a patch instead of entering it, at any alpha.
// Returns the number of loops; `widest` gets the widest loop's diameter.
int closeHolesWithFans(TriMesh& mesh, std::vector<int>& label, double& widest) {
  const MeshTopology topo = buildTopology(mesh);
  UnionFind loops(mesh.numVertices());
  std::vector<int> boundary;
  for (int e = 0; e < topo.numEdges(); ++e)
    if (topo.edgeFaces[e].size() == 1) {
      boundary.push_back(e);
      loops.unite(topo.edges[e][0], topo.edges[e][1]);
    }
  std::vector<Eigen::Vector3d> sum(mesh.numVertices(), Eigen::Vector3d::Zero());
  std::vector<int> count(mesh.numVertices(), 0), centre(mesh.numVertices(), -1);
  std::vector<char> seen(mesh.numVertices(), 0);
  for (int e : boundary)
    for (int v : topo.edges[e])
      if (!seen[v]) {
        seen[v] = 1;
        sum[loops.find(v)] += mesh.positions[v];
        ++count[loops.find(v)];
      }
  int holes = 0;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (count[v] > 0) ++holes;
  std::vector<double> radius(mesh.numVertices(), 0.0);
  for (int e : boundary) {
    const int root = loops.find(topo.edges[e][0]);
    if (centre[root] < 0) {
      centre[root] = mesh.numVertices();
      mesh.positions.push_back(sum[root] / count[root]);
    }
    const Eigen::Vector3d& c = mesh.positions[centre[root]];
    for (int v : topo.edges[e]) radius[root] = std::max(radius[root], (mesh.positions[v] - c).norm());
    const Eigen::Vector3d& a = mesh.positions[topo.edges[e][0]];
    if ((mesh.positions[topo.edges[e][1]] - a).cross(c - a).norm() <= 1e-12) continue;  // in line with the centre
    mesh.triangles.push_back({topo.edges[e][0], topo.edges[e][1], centre[root]});
    label.push_back(label[topo.edgeFaces[e][0]]);
  }
  widest = 0.0;
  for (double r : radius) widest = std::max(widest, 2.0 * r);
  return holes;
}

// The largest connected piece of `mesh` (by area), compacted; the others
// counted in `figures`.
TriMesh largestPiece(const TriMesh& mesh, WrapFigures& figures) {
  const MeshTopology topo = buildTopology(mesh);
  std::vector<int> piece;
  const int pieces = faceComponents(topo, mesh.numTriangles(), piece);
  std::vector<double> area(pieces, 0.0);
  for (int f = 0; f < mesh.numTriangles(); ++f) area[piece[f]] += triangleArea(mesh, f);
  const int kept = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
  double total = 0.0;
  for (double a : area) total += a;
  figures.droppedPieces = pieces - 1;
  figures.droppedArea = total > 0.0 ? 1.0 - area[kept] / total : 0.0;
  if (pieces == 1) return mesh;
  return std::move(splitFaces(mesh, piece, pieces)[kept]);
}

}  // namespace

WrapResult wrapSurface(const TriMesh& soup, const std::string& sourceName, const WrapOptions& options) {
  // The box of the vertices faces use; CGAL sees the soup at unit diagonal
  // (exact predicates on coordinates of any size would reach GMP).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& t : soup.triangles)
    for (int v : t) {
      const Eigen::Vector3d& p = soup.positions[v];
      if (!p.allFinite()) {
        std::ostringstream s;
        s << sourceName << ": vertex " << v << " has a non-finite coordinate (" << p.transpose()
          << "), so the mesh cannot be wrapped";
        throw InvalidInput(s.str());
      }
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double diagonal = soup.triangles.empty() ? 0.0 : (hi - lo).norm();
  if (std::isinf(diagonal))
    throw InvalidInput(sourceName + ": its coordinates are too large to wrap (the bounding box's diagonal overflows)");
  const Eigen::Vector3d centre = 0.5 * (lo + hi);

  TriMesh unit;  // the faces with an area, at unit diagonal
  std::vector<int> unitFace;  // per face of unit: the soup's
  WrapResult result;
  WrapFigures& figures = result.figures;
  if (diagonal > 0.0) {
    unit.positions.reserve(soup.positions.size());
    for (const Eigen::Vector3d& p : soup.positions)
      unit.positions.push_back(p.allFinite() ? Eigen::Vector3d((p - centre) / diagonal) : Eigen::Vector3d::Zero());
    for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
      const auto& t = soup.triangles[f];
      const double doubleArea = (unit.positions[t[1]] - unit.positions[t[0]])
                                    .cross(unit.positions[t[2]] - unit.positions[t[0]])
                                    .norm();
      if (doubleArea > 1e-12) {
        unit.triangles.push_back(t);
        unitFace.push_back(static_cast<int>(f));
      } else
        ++figures.skippedFaces;
    }
  }
  if (unit.triangles.empty())
    throw InvalidInput(sourceName + ": there is no surface to wrap: none of its " +
                       std::to_string(soup.triangles.size()) + " faces has an area (" +
                       std::to_string(soup.positions.size()) + " vertices)");

  const int inputFaces = unit.numTriangles();  // the faces after are the holes' fans
  std::vector<int> unitLabel;
  for (int f : unitFace) unitLabel.push_back(soup.faceLabel.size() == soup.triangles.size() ? soup.faceLabel[f] : 0);
  figures.holes = closeHolesWithFans(unit, unitLabel, figures.largestHole);
  figures.alpha = options.alpha > 0.0 ? options.alpha : kWrapAlpha;
  figures.offset = options.offset > 0.0 ? options.offset : figures.alpha * kWrapOffsetPerAlpha;

  std::vector<Point> points;
  points.reserve(unit.positions.size());
  for (const Eigen::Vector3d& p : unit.positions) points.push_back(toPoint(p));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(unit.triangles.size());
  for (const auto& t : unit.triangles) faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, figures.alpha, figures.offset, wrap);
  if (wrap.number_of_faces() == 0)
    throw SolverFailure("the alpha wrap of " + sourceName + " is empty (alpha " + std::to_string(figures.alpha) + ")");
  // The wrap's triangles follow its grid (slivers beside large ones); an
  // even edge length is what the fields and the flattening need.
  const double edge = std::min(kWrapEdgeLength, 1.2 * figures.alpha);
  PMP::isotropic_remeshing(CGAL::faces(wrap), edge, wrap, CGAL::parameters::number_of_iterations(3));
  wrap.collect_garbage();
  const TriMesh whole = fromSurfaceMesh(wrap);
  TriMesh mesh = largestPiece(whole, figures);

  // Labels and deviation from the input's faces.
  const std::vector<Triangle> input = trianglesOf(unit);
  TriangleTree inputTree(input.begin(), input.end());
  inputTree.accelerate_distance_queries();
  mesh.faceLabel.resize(mesh.numTriangles());
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto nearest = inputTree.closest_point_and_primitive(toPoint(triangleCentroid(mesh, f)));
    mesh.faceLabel[f] = unitLabel[static_cast<std::size_t>(nearest.second - input.begin())];
  }
  // A wrap vertex nearest a hole's fan is on the patch over the hole, not
  // beside the input's surface: its distance is not a deviation.
  double sum = 0.0;
  int beside = 0;
  for (const Eigen::Vector3d& p : mesh.positions) {
    const auto nearest = inputTree.closest_point_and_primitive(toPoint(p));
    if (nearest.second - input.begin() >= inputFaces) {
      ++figures.patchVertices;
      continue;
    }
    const double d = (p - Eigen::Vector3d(nearest.first.x(), nearest.first.y(), nearest.first.z())).norm();
    sum += d;
    ++beside;
    figures.largestDeviation = std::max(figures.largestDeviation, d);
  }
  figures.meanDeviation = sum / std::max(1, beside);

  for (Eigen::Vector3d& p : mesh.positions) p = p * diagonal + centre;
  mesh.sourceFace.resize(mesh.numTriangles());
  for (int f = 0; f < mesh.numTriangles(); ++f) mesh.sourceFace[f] = f;
  mesh.sourceVertex.resize(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v) mesh.sourceVertex[v] = v;
  result.mesh = std::move(mesh);
  return result;
}

std::string describeWrap(const WrapFigures& wrap) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "wrapped (alpha " << 100.0 * wrap.alpha << " %, offset "
    << 100.0 * wrap.offset << " % of the diagonal) into a closed surface " << 100.0 * wrap.meanDeviation
    << " % of the diagonal from the input on average, at most " << 100.0 * wrap.largestDeviation
    << " %";
  if (wrap.holes > 0)
    s << "; " << wrap.holes << (wrap.holes == 1 ? " hole" : " holes") << " (the widest " << 100.0 * wrap.largestHole
      << " % of the diagonal) closed by patches";
  if (wrap.droppedPieces > 0)
    s << "; left out: " << wrap.droppedPieces << (wrap.droppedPieces == 1 ? " piece" : " pieces")
      << " apart from the model (" << 100.0 * wrap.droppedArea << " % of the area; pattern "
      << (wrap.droppedPieces == 1 ? "it" : "them") << " from a file of " << (wrap.droppedPieces == 1 ? "its" : "their")
      << " own)";
  if (wrap.skippedFaces > 0)
    s << "; " << wrap.skippedFaces << (wrap.skippedFaces == 1 ? " face" : " faces") << " without area skipped";
  return s.str();
}

}  // namespace plush
