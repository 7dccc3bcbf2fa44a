// SewnSurface: the closed triangle surface a pattern makes once its seams
// and darts are sewn, with the flat rest shape of every triangle. It is what
// the stuffing simulation deforms (simulate/StaticSolve.h).
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace plush {

struct SewnSurface {
  // Per vertex. `positions` is where the solve starts: the model's shape
  // (the pieces' vertices_3d), in mm.
  std::vector<Eigen::Vector3d> positions;
  std::vector<int> vertexPiece;               // a piece the vertex lies on (the first, for a seam vertex)
  // Per piece of the pattern, per vertex of that piece: its vertex here.
  std::vector<std::vector<int>> pieceVertex;

  // Per triangle, counter-clockwise seen from outside the closed surface.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> trianglePiece;             // index into Pattern::pieces
  // The triangle's corners as cut from the fabric, in mm, in the frame of
  // its piece's grain: x along the grain line, y across it; in the order of
  // `triangles`.
  std::vector<std::array<Eigen::Vector2d, 3>> rest;
  // Edge k (corners k and k+1) was sewn: it lies on a seam or a dart, where
  // the two sides meet at a fold rather than bending as one cloth.
  std::vector<std::array<bool, 3>> sewnEdge;

  // What the sewing did (for the record and the tests).
  int mergedVertices = 0;     // seam vertices welded to the other side's vertex
  int insertedVertices = 0;   // vertices added on a side to meet the other side's
  double largestSeamMismatch = 0.0;  // |L1 - L2| / max over the seams, 2D lengths

  int numVertices() const { return static_cast<int>(positions.size()); }
  int numTriangles() const { return static_cast<int>(triangles.size()); }
};

/// Volume enclosed by the closed, outward surface `triangles` at `x`, by the
/// divergence theorem (sum of signed tetrahedra from the origin), in mm^3.
double enclosedVolume(const std::vector<Eigen::Vector3d>& x, const std::vector<std::array<int, 3>>& triangles);

/// Area of each rest (flat) triangle, mm^2.
double restArea(const std::array<Eigen::Vector2d, 3>& corners);

}  // namespace plush
