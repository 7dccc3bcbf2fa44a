// Inputs made in code that are large in one direction: a face of many
// corners, a vertex or an edge of many faces, a long line. They made the
// readers and checks quadratic once (issue 39, item 7); the tests and the
// benchmarks of tests/bench read and check them.
#pragma once

#include "mesh/TriMesh.h"

#include <cmath>
#include <string>

namespace plush::testing {

/// OFF text of a closed pyramid over one polygon of `corners` corners: the
/// polygon's first corner is the centre of a quarter circle, the others lie
/// on the arc (so that its fan's triangles are thin but not degenerate); the
/// apex stands over it. Vertex 0 is in corners - 2 + 2 faces.
inline std::string pyramidOverOnePolygonOff(int corners) {
  std::string s = "OFF\n" + std::to_string(corners + 1) + " " + std::to_string(corners + 1) + " 0\n0 0 0\n";
  const double quarter = std::acos(0.0);
  char line[80];
  for (int i = 0; i < corners - 1; ++i) {
    const double a = quarter * i / (corners - 2);
    std::snprintf(line, sizeof line, "%.12f %.12f 0\n", std::cos(a), std::sin(a));
    s += line;
  }
  s += "0.3 0.3 1\n";
  // The base faces down: the centre, then the arc backwards.
  s += std::to_string(corners) + " 0";
  for (int i = corners - 1; i >= 1; --i) s += " " + std::to_string(i);
  s += "\n";
  for (int k = 0; k < corners; ++k)
    s += "3 " + std::to_string(k) + " " + std::to_string((k + 1) % corners) + " " + std::to_string(corners) + "\n";
  return s;
}

/// OFF text of a closed cylinder (radius 1, height 1) whose two caps are
/// polygons of `corners` corners and whose side is `corners` quads.
inline std::string cylinderWithPolygonCapsOff(int corners) {
  std::string s = "OFF\n" + std::to_string(2 * corners) + " " + std::to_string(corners + 2) + " 0\n";
  char line[80];
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < corners; ++i) {
      const double a = 4.0 * std::acos(0.0) * i / corners;
      std::snprintf(line, sizeof line, "%.12f %.12f %d\n", std::cos(a), std::sin(a), z);
      s += line;
    }
  s += std::to_string(corners);
  for (int i = corners - 1; i >= 0; --i) s += " " + std::to_string(i);
  s += "\n" + std::to_string(corners);
  for (int i = 0; i < corners; ++i) s += " " + std::to_string(corners + i);
  s += "\n";
  for (int i = 0; i < corners; ++i) {
    const int j = (i + 1) % corners;
    s += "4 " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(corners + j) + " " +
         std::to_string(corners + i) + "\n";
  }
  return s;
}

/// A closed double cone of 2 n triangles: apexes 0 (top) and 1 (bottom),
/// each in n faces, over a rim of n vertices. Apex 0 being the smallest
/// index, it is the smaller end of n edges.
inline TriMesh doubleCone(int n) {
  TriMesh m;
  m.positions = {{0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < n; ++i) {
    const double a = 4.0 * std::acos(0.0) * i / n;
    m.positions.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 + i, b = 2 + (i + 1) % n;
    m.triangles.push_back({0, a, b});
    m.triangles.push_back({1, b, a});
  }
  ensureFaceArrays(m);
  return m;
}

/// `faces` triangles on the one edge 0-1, fanned around it like the pages
/// of a book.
inline TriMesh book(int faces) {
  TriMesh m;
  m.positions = {{0, 0, 0}, {0, 0, 1}};
  for (int i = 0; i < faces; ++i) {
    const double a = 4.0 * std::acos(0.0) * i / faces;
    m.positions.emplace_back(std::cos(a), std::sin(a), 0.5);
    m.triangles.push_back({0, 1, 2 + i});
  }
  ensureFaceArrays(m);
  return m;
}

/// OBJ text: the unit square's 4 vertices and one face line of `indices`
/// indices going round it again and again (its fan repeats corners).
inline std::string objFaceLine(int indices) {
  std::string s = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf";
  s.reserve(s.size() + 2 * static_cast<std::size_t>(indices) + 1);
  for (int i = 0; i < indices; ++i) {
    s += ' ';
    s += static_cast<char>('1' + i % 4);
  }
  return s + "\n";
}

/// OBJ text of a tetrahedron whose first vertex line goes on with `extra`
/// numbers after x y z.
inline std::string objLongVertexLine(int extra) {
  std::string s = "v 0 0 0";
  s.reserve(s.size() + 2 * static_cast<std::size_t>(extra) + 100);
  for (int i = 0; i < extra; ++i) s += " 1";
  return s + "\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

/// JSON text of `depth` arrays nested in each other.
inline std::string nestedJson(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

}  // namespace plush::testing
