// The input check of DESIGN.md section 4: every problem a mesh can have before
// it is patterned, each with a count and one example element.
#pragma once

#include "mesh/TriMesh.h"

#include <string>
#include <vector>

namespace plush {

enum class Severity {
  Note,     // reported, nothing to do (e.g. faces flipped to a consistent orientation)
  Warning,  // reported, the mesh is used anyway (e.g. self-intersections)
  Fatal     // the mesh is refused
};

struct MeshProblem {
  std::string kind;         // stable identifier: "empty", "non-finite", "degenerate-face", ...
  std::string description;  // "3 non-manifold edges (shared by more than two faces)"
  std::string example;      // "e.g. edge 4-9 is shared by 3 faces (3, 7, 12)"
  long long count = 0;
  Severity severity = Severity::Fatal;
  std::string hint;         // what the user can do, may be empty
};

/// Coordinates beyond +-this are refused (kind "coordinate-range").
inline constexpr double kLargestCoordinate = 1e12;

struct CheckOptions {
  bool fillHoles = false;              // open boundaries are repairable, not fatal
  bool checkSelfIntersections = true;  // the costliest check (linear: it gives up on a budget)
  // The mesh will be wrapped (mesh/AlphaWrap): what a wrap mends (holes,
  // non-manifold, degenerate faces, several components) is a note.
  bool wrap = false;
};

struct MeshCheckReport {
  std::string source;  // file name used in messages
  int vertices = 0, triangles = 0, edges = 0;
  int components = 0, boundaryLoops = 0, boundaryEdges = 0, unreferencedVertices = 0;
  int eulerCharacteristic = 0;
  long long selfIntersections = -1;  // -1: not checked
  Eigen::Vector3d bboxMin = Eigen::Vector3d::Zero(), bboxMax = Eigen::Vector3d::Zero();
  std::vector<MeshProblem> problems;

  bool hasFatal() const;
  /// Genus of a closed, connected, orientable surface: (2 - chi) / 2; -1 otherwise.
  int genus() const;
  /// Multi-line human-readable report (the output of `plushlab info`).
  std::string text() const;
  /// One paragraph naming the file and each fatal problem: the refusal message.
  std::string refusal() const;
};

/// Checks `mesh` (vertex indices in range, as the readers guarantee).
/// Linear time, whatever the vertex valences or faces per edge. The
/// self-intersection test (CGAL box intersection, run only when the
/// combinatorial checks pass) gives up, with a note, after a budget of face
/// pairs linear in the face count (findSelfIntersections).
MeshCheckReport checkMesh(const TriMesh& mesh, const std::string& sourceName,
                          const CheckOptions& options = {});

}  // namespace plush
