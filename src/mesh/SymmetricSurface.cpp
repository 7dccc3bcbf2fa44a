#include "mesh/SymmetricSurface.h"

#include "mesh/MeshTopology.h"
#include "mesh/NearestPoints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace plush {
namespace {

// Vertices this close to the plane (over their shortest edge) are moved
// onto it: a cut through a triangle next to one would leave a sliver.
constexpr double kSnapShare = 0.1;
// An edge crossing the plane within this share of its length from a corner
// moves that corner onto the plane instead.
constexpr double kCrossingSnap = 0.02;

enum Side : signed char { kBehind = -1, kOn = 0, kFront = 1 };

// Triangulates a convex polygon of 3 or 4 corners along its shorter diagonal.
void triangulate(const std::vector<int>& polygon, const std::vector<Eigen::Vector3d>& positions,
                 std::vector<std::array<int, 3>>& out) {
  if (polygon.size() == 3) {
    out.push_back({polygon[0], polygon[1], polygon[2]});
    return;
  }
  const double d02 = (positions[polygon[0]] - positions[polygon[2]]).squaredNorm();
  const double d13 = (positions[polygon[1]] - positions[polygon[3]]).squaredNorm();
  const int s = d02 <= d13 ? 0 : 1;
  out.push_back({polygon[s], polygon[s + 1], polygon[(s + 2) % 4]});
  out.push_back({polygon[s], polygon[(s + 2) % 4], polygon[(s + 3) % 4]});
}

// Per polygon of the surface (the half's, then their images): its label.
// The half's keep their faces'; an image takes the label of the face
// behind the plane nearest it, so that a left arm stays a left arm.
std::vector<int> mirroredLabels(const TriMesh& mesh, const MirrorPlane& plane, const std::vector<Side>& side,
                                const std::vector<std::vector<int>>& halfPolygons, const std::vector<int>& polygonFace,
                                const std::vector<Eigen::Vector3d>& positions) {
  const std::size_t half = halfPolygons.size();
  std::vector<int> labels(2 * half, 0);
  if (mesh.faceLabel.size() != mesh.triangles.size()) return labels;
  for (std::size_t p = 0; p < half; ++p) labels[p] = labels[p + half] = mesh.faceLabel[polygonFace[p]];
  if (std::all_of(mesh.faceLabel.begin(), mesh.faceLabel.end(), [&](int l) { return l == mesh.faceLabel[0]; }))
    return labels;
  std::vector<Eigen::Vector3d> behind;
  std::vector<int> behindFace;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    if (side[t[0]] == kBehind || side[t[1]] == kBehind || side[t[2]] == kBehind) {
      behind.push_back(triangleCentroid(mesh, f));
      behindFace.push_back(f);
    }
  }
  if (behind.empty()) return labels;
  const double edge = meanEdgeLength(mesh);
  const NearestPoints centroids(behind);
  for (std::size_t p = 0; p < half; ++p) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : halfPolygons[p]) centre += positions[v];
    centre /= static_cast<double>(halfPolygons[p].size());
    const int nearest = centroids.nearest(plane.mirrored(centre), 10.0 * edge);
    if (nearest >= 0) labels[p + half] = mesh.faceLabel[behindFace[nearest]];
  }
  return labels;
}

}  // namespace

std::optional<SymmetricSurface> symmetricSurface(const TriMesh& mesh, const MirrorPlane& plane, std::string* whyNot) {
  auto refuse = [&](const std::string& why) -> std::optional<SymmetricSurface> {
    if (whyNot) *whyNot = why;
    return std::nullopt;
  };
  const int n = mesh.numVertices();
  // Each vertex's scale: its shortest edge (small triangles at a horn's
  // tip must not all fall onto the plane).
  std::vector<double> shortest(n, std::numeric_limits<double>::infinity());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double l = (mesh.positions[a] - mesh.positions[b]).norm();
      shortest[a] = std::min(shortest[a], l);
      shortest[b] = std::min(shortest[b], l);
    }
  std::vector<double> d(n);
  std::vector<Side> side(n);
  for (int v = 0; v < n; ++v) {
    d[v] = plane.signedDistance(mesh.positions[v]);
    side[v] = std::abs(d[v]) <= kSnapShare * shortest[v] ? kOn : d[v] > 0 ? kFront : kBehind;
  }
  // An edge crossing the plane next to a corner would cut a sliver off its
  // triangles: that corner goes onto the plane instead.
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (side[a] == kOn || side[b] == kOn || side[a] == side[b]) continue;
      const double at = d[a] / (d[a] - d[b]);  // where along a -> b
      if (at < kCrossingSnap) side[a] = kOn;
      else if (at > 1.0 - kCrossingSnap) side[b] = kOn;
    }
  // A triangle with every corner moved onto the plane would lie in it: its
  // corner farthest off stays where it is (which moves no other triangle
  // into the plane).
  for (const auto& t : mesh.triangles) {
    if (side[t[0]] != kOn || side[t[1]] != kOn || side[t[2]] != kOn) continue;
    int far = t[0];
    for (int v : t)
      if (std::abs(d[v]) > std::abs(d[far])) far = v;
    if (d[far] != 0) side[far] = d[far] > 0 ? kFront : kBehind;
  }

  // The half's polygons on "half ids": vertex v of the mesh (kept or on
  // the plane) is v, a crossing of edge (a, b) is n + its number.
  std::map<std::pair<int, int>, int> crossingOf;
  std::vector<Eigen::Vector3d> crossings;
  auto crossing = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [it, added] = crossingOf.try_emplace(key, n + static_cast<int>(crossings.size()));
    if (added) {
      const Eigen::Vector3d& a = mesh.positions[key.first];
      const Eigen::Vector3d& b = mesh.positions[key.second];
      crossings.push_back(a + d[key.first] / (d[key.first] - d[key.second]) * (b - a));
    }
    return it->second;
  };
  std::vector<std::vector<int>> halfPolygons;
  std::vector<int> polygonFace;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    int front = 0, behind = 0;
    for (int v : t) front += side[v] == kFront, behind += side[v] == kBehind;
    if (front == 0 && behind == 0) return refuse("the surface lies in the mirror plane at triangle " + std::to_string(f));
    if (front == 0) continue;
    std::vector<int> polygon;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (side[a] != kBehind) polygon.push_back(a);
      if ((side[a] == kFront && side[b] == kBehind) || (side[a] == kBehind && side[b] == kFront))
        polygon.push_back(crossing(a, b));
    }
    halfPolygons.push_back(std::move(polygon));
    polygonFace.push_back(f);
  }

  // The half's boundary: edges of one polygon. Their corners lie on the
  // plane and are shared with the mirror image; a vertex on the plane off
  // the boundary (the surface touching the plane) is a vertex of the half.
  std::map<std::pair<int, int>, int> edgeUses;
  for (const auto& polygon : halfPolygons)
    for (std::size_t k = 0; k < polygon.size(); ++k) ++edgeUses[std::minmax(polygon[k], polygon[(k + 1) % polygon.size()])];
  const int ids = n + static_cast<int>(crossings.size());
  std::vector<char> onBoundary(ids, 0), used(ids, 0);
  for (const auto& [edge, uses] : edgeUses) {
    if (uses > 2) return refuse("the half is not a manifold at its edge " + std::to_string(edge.first));
    if (uses == 1) onBoundary[edge.first] = onBoundary[edge.second] = 1;
  }
  for (const auto& polygon : halfPolygons)
    for (int v : polygon) used[v] = 1;
  for (int v = 0; v < ids; ++v)
    if (onBoundary[v] && v < n && side[v] == kFront)
      return refuse("the half's boundary leaves the mirror plane at vertex " + std::to_string(v));
  if (halfPolygons.empty()) return refuse("no part of the surface lies in front of the mirror plane");

  // Numbering: the half's own vertices, then the plane's, then the mirrored.
  SymmetricSurface out;
  std::vector<int> number(ids, -1);
  std::vector<Eigen::Vector3d> halfPositions, planePositions;
  auto position = [&](int v) { return v < n ? mesh.positions[v] : crossings[v - n]; };
  for (int v = 0; v < ids; ++v)
    if (used[v] && !onBoundary[v]) number[v] = static_cast<int>(halfPositions.size()), halfPositions.push_back(position(v));
  const int half = static_cast<int>(halfPositions.size());
  for (int v = 0; v < ids; ++v)
    if (used[v] && onBoundary[v]) {
      number[v] = half + static_cast<int>(planePositions.size());
      const Eigen::Vector3d p = position(v);
      planePositions.push_back(p - plane.signedDistance(p) * plane.normal);
      out.largestMoved = std::max(out.largestMoved, std::abs(plane.signedDistance(p)));
    }
  MirrorSymmetry& symmetry = out.symmetry;
  symmetry.plane = plane;
  symmetry.halfVertices = half;
  symmetry.planeVertices = static_cast<int>(planePositions.size());
  symmetry.halfFaces = static_cast<int>(halfPolygons.size());
  TriMesh& s = out.mesh;
  s.positions = halfPositions;
  s.positions.insert(s.positions.end(), planePositions.begin(), planePositions.end());
  for (const Eigen::Vector3d& p : halfPositions) s.positions.push_back(plane.mirrored(p));

  for (auto& polygon : halfPolygons)
    for (int& v : polygon) v = number[v];
  out.polygons = halfPolygons;
  for (const auto& polygon : halfPolygons) {
    std::vector<int> image;
    for (auto it = polygon.rbegin(); it != polygon.rend(); ++it) image.push_back(symmetry.mirrorVertex(*it));
    out.polygons.push_back(std::move(image));
  }
  const std::vector<int> labels = mirroredLabels(mesh, plane, side, halfPolygons, polygonFace, s.positions);
  for (std::size_t p = 0; p < out.polygons.size(); ++p) {
    const std::size_t before = s.triangles.size();
    triangulate(out.polygons[p], s.positions, s.triangles);
    for (std::size_t t = before; t < s.triangles.size(); ++t) {
      s.sourceFace.push_back(static_cast<int>(p));
      s.faceLabel.push_back(labels[p]);
    }
  }
  for (int v = 0; v < s.numVertices(); ++v) s.sourceVertex.push_back(v);

  const MeshTopology topo = buildTopology(s);
  for (int e = 0; e < topo.numEdges(); ++e)
    if (topo.edgeFaces[e].size() != 2)
      return refuse("the mirrored halves do not close at edge " + std::to_string(topo.edges[e][0]) + "-" +
                    std::to_string(topo.edges[e][1]) + " (" + std::to_string(topo.edgeFaces[e].size()) + " faces)");
  std::vector<int> reachedFrom(s.numTriangles(), -1);  // the vertex whose fan reached the face
  for (int v = 0; v < s.numVertices(); ++v) {
    // One fan per vertex: its faces joined across its edges (in time linear
    // in its valence: a vertex may have 10^5 faces).
    const auto& faces = topo.vertexFaces[v];
    if (faces.empty()) return refuse("vertex " + std::to_string(v) + " of the symmetric surface has no face");
    std::vector<int> reached{faces[0]};
    reachedFrom[faces[0]] = v;
    for (std::size_t i = 0; i < reached.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const int g = topo.faceAcross[reached[i]][k];
        const auto& t = s.triangles[reached[i]];
        if (g < 0 || (t[k] != v && t[(k + 1) % 3] != v) || reachedFrom[g] == v) continue;
        reachedFrom[g] = v;
        reached.push_back(g);
      }
    if (reached.size() != faces.size())
      return refuse("the symmetric surface touches itself at a vertex on the mirror plane");
  }

  return out;
}

}  // namespace plush
