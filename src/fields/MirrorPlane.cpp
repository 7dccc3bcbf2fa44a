#include "fields/MirrorPlane.h"

#include "fields/Laplacian.h"
#include "mesh/Normalize.h"
#include "mesh/NearestPoints.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace plush {
namespace {
constexpr double kSamePlaneAngle = 0.175;  // radians (10 degrees)
}  // namespace

std::vector<MirrorPlane> findMirrorPlanes(const TriMesh& mesh, double maxMeanError) {
  if (mesh.numVertices() < 4 || mesh.numTriangles() == 0) return {};
  const double diagonal = boundingBoxDiagonal(mesh);
  if (!(diagonal > 0)) return {};
  const Eigen::Vector3d centroid = areaCentroid(mesh);
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const Eigen::Vector3d d = triangleCentroid(mesh, f) - centroid;
    spread += triangleArea(mesh, f) * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(spread);

  // A mirror image farther than `far` from every vertex counts as that far,
  // and so does one whose nearest vertex faces another way (the image of an
  // arm landing on the body beside it is no match).
  const double edge = meanEdgeLength(mesh);
  const NearestPoints vertices(mesh.positions);
  const std::vector<Eigen::Vector3d> normals = vertexNormals(mesh);
  const double far = 0.05 * diagonal;
  auto meanError = [&](const MirrorPlane& plane, std::vector<int>& match) {
    double sum = 0;
    for (int v = 0; v < mesh.numVertices(); ++v) {
      const Eigen::Vector3d q = plane.mirrored(mesh.positions[v]);
      const Eigen::Vector3d n = normals[v] - 2.0 * normals[v].dot(plane.normal) * plane.normal;
      match[v] = vertices.nearest(q, far);
      if (match[v] >= 0 && normals[match[v]].dot(n) < 0.5) match[v] = -1;
      if (match[v] < 0) {
        sum += far;
        continue;
      }
      // Near its match the image is as far from the surface as from the
      // match's tangent plane: vertices of a remeshed twin do not coincide.
      const Eigen::Vector3d offset = q - mesh.positions[match[v]];
      sum += offset.norm() < 2.0 * edge ? std::abs(normals[match[v]].dot(offset)) : offset.norm();
    }
    return sum / mesh.numVertices() / diagonal;
  };

  std::vector<MirrorPlane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    MirrorPlane plane;
    plane.point = centroid;
    plane.normal = axes.eigenvectors().col(axis).normalized();
    std::vector<int> match(mesh.numVertices(), -1);
    plane.meanError = meanError(plane, match);
    // Refine: a vertex and its match are mirror images, so their
    // differences give the normal and their midpoints lie on the plane.
    for (int iteration = 0; iteration < 4; ++iteration) {
      Eigen::Vector3d normal = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
      int pairs = 0;
      for (int v = 0; v < mesh.numVertices(); ++v) {
        if (match[v] < 0) continue;
        ++pairs;
        Eigen::Vector3d d = mesh.positions[v] - mesh.positions[match[v]];
        if (d.dot(plane.normal) < 0) d = -d;
        normal += d;
        point += 0.5 * (mesh.positions[v] + mesh.positions[match[v]]);
      }
      if (pairs == 0 || normal.norm() == 0) break;
      MirrorPlane next;
      next.normal = normal.normalized();
      next.point = point / pairs;
      std::vector<int> nextMatch(mesh.numVertices(), -1);
      next.meanError = meanError(next, nextMatch);
      if (!(next.meanError < plane.meanError)) break;
      plane = next;
      match.swap(nextMatch);
    }
    if (plane.meanError > maxMeanError) continue;
    // Two axes refined onto one plane count once (the better of them).
    auto same = std::find_if(planes.begin(), planes.end(), [&](const MirrorPlane& other) {
      return std::abs(other.normal.dot(plane.normal)) > std::cos(kSamePlaneAngle);
    });
    if (same == planes.end())
      planes.push_back(plane);
    else if (plane.meanError < same->meanError)
      *same = plane;
  }
  std::sort(planes.begin(), planes.end(),
            [](const MirrorPlane& a, const MirrorPlane& b) { return a.meanError < b.meanError; });
  return planes;
}

std::optional<MirrorPlane> findMirrorPlane(const TriMesh& mesh, double maxMeanError) {
  const std::vector<MirrorPlane> planes = findMirrorPlanes(mesh, maxMeanError);
  if (planes.empty()) return std::nullopt;
  return planes.front();
}

}  // namespace plush
