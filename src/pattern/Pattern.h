// Pattern: the document model of a sewing pattern, in millimetres. Every
// output (pattern.json, VTK files, later SVG/PDF/DXF) is drawn from it.
// Field meanings follow DESIGN.md section 5.
#pragma once

#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace plush {

struct PatternPlacement {
  int sheet = 0;
  double x = 0.0, y = 0.0;     // mm; placed = rotate(vertex, rotationDeg) + (x, y)
  double rotationDeg = 0.0;
};

struct PatternPiece {
  std::string id, name;
  std::string mirrorOf;                       // empty: none
  std::vector<int> faces;                     // input face ids
  std::vector<Eigen::Vector2d> vertices2d;    // mm
  std::vector<int> vertexSource;              // input vertex id, -1 for added vertices
  std::vector<Eigen::Vector3d> vertices3d;    // input position * mm_per_unit
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise in 2D
  std::vector<int> triangleFaces;             // per triangle: the input face it lies in
  std::vector<int> outline;                   // piece vertex indices, counter-clockwise
  std::vector<Eigen::Vector2d> cutOutline;    // sew line offset by the allowance; empty: none yet
  PatternPlacement placement;
  double areaChange = 0.0;                    // |A2D - A3D| / A3D
  int flippedTriangles = 0;
};

struct PatternSeamSide {
  int piece = 0;              // index into Pattern::pieces
  int outlineFrom = 0;        // outline index of the side's first vertex
  int outlineTo = 0;          // outline index of its last vertex (the side runs forward, wrapping)
  double length2d = 0.0;      // mm
};

struct PatternSeam {
  std::string id;
  std::string type;           // structural, segmentation, texture, dart
  double length3d = 0.0;      // mm
  std::vector<PatternSeamSide> sides;
};

struct Pattern {
  std::string meshName;
  int inputVertices = 0, inputFaces = 0;
  double mmPerUnit = 1.0;
  std::map<std::string, double> parameters;   // written as numbers in "parameters"
  std::vector<PatternPiece> pieces;
  std::vector<PatternSeam> seams;
  double maxAreaChange = 0.0, maxSeamMismatch = 0.0, seamLengthMm = 0.0;
  double meanSeamCost = 0.0;                  // length-weighted mean W along the seams
  // Zig-zag: seam length over the length of the same seams pulled taut on
  // the surface, for the candidates as found on the mesh edges (before
  // smoothing) and for the seams shipped (after).
  double candidateZigZagRatio = 1.0, zigZagRatio = 1.0;
  std::map<std::string, double> seconds;      // per stage; empty: left out of the JSON
};

}  // namespace plush
