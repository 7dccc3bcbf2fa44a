// TriMesh: the plain triangle mesh that every core algorithm works on.
//
// Kept free of CGAL so that including it is cheap; the few algorithms that
// need CGAL convert to CGAL::Surface_mesh inside their own translation unit.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace plush {

struct TriMesh {
  std::vector<Eigen::Vector3d> positions;     // one per vertex
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
  // Per-triangle data, empty or one entry per triangle.
  std::vector<int> faceLabel;   // texture/material id (0 when the file has none)
  std::vector<int> sourceFace;  // index of the face in the input file this triangle came from
  // Per-vertex, empty or one entry per vertex: index of the input vertex
  // (-1 for vertices added later, e.g. by hole filling). Readers leave it empty.
  std::vector<int> sourceVertex;

  int numVertices() const { return static_cast<int>(positions.size()); }
  int numTriangles() const { return static_cast<int>(triangles.size()); }
};

/// Fills sourceFace with 0..n-1 and faceLabel with 0 where they are empty.
void ensureFaceArrays(TriMesh& mesh);

/// Area of triangle f.
double triangleArea(const TriMesh& mesh, int f);

/// Centroid of triangle f.
Eigen::Vector3d triangleCentroid(const TriMesh& mesh, int f);

/// Total area of the triangles.
double surfaceArea(const TriMesh& mesh);

/// Area-weighted centroid of the surface (the origin for an empty mesh).
Eigen::Vector3d areaCentroid(const TriMesh& mesh);

/// The triangles of each group (faceGroup[f] in 0..groups-1) as a mesh of
/// its own: positions and triangles only, vertices in the order the group's
/// triangles first use them (a vertex two groups use is in both).
std::vector<TriMesh> splitFaces(const TriMesh& mesh, const std::vector<int>& faceGroup, int groups);

/// Mean length of the triangles' edges (each shared edge counted from both sides); 0 without triangles.
double meanEdgeLength(const TriMesh& mesh);

}  // namespace plush
