// Internals shared by the checker's files: PatternCheck.cpp (structure,
// pieces, coverage), PatternTopology.cpp (disk and outline), PatternSeams.cpp
// (seams, placement). Not part of the checker's interface.
#pragma once

#include "PatternCheck.h"
#include "PatternGeometry.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

namespace plush::check::detail {

/// What the seam and placement checks need of one piece, as far as it parsed.
struct Piece {
  std::string label;                // its id, or "pieces[i]" when the id is unusable
  std::vector<Point2> v2;           // vertices_2d
  std::vector<Eigen::Vector3d> v3;  // vertices_3d (same count as v2, else both empty)
  std::vector<int> outline;         // empty unless every index is a valid vertex
  std::vector<Point2> cut;          // cut_outline (may be empty)
  bool placed = false;              // placement parsed
  int sheet = 0;
  double x = 0, y = 0, rotationDeg = 0;
  std::vector<int> sideCover;  // per outline edge: seam sides covering it
};

struct Context {
  PatternReport& report;
  double lengthScale = 1;  // mesh bounding-box diagonal in mm: tolerances are relative to it
  void fail(const std::string& message) { report.violations.push_back(message); }
};

// ---- JSON access that never throws ---------------------------------------------

/// `object[key]`, or null when `object` is not an object or lacks the key.
const nlohmann::json* member(const nlohmann::json& object, const char* key);
/// An integer (not a float with an integral value) that fits int64.
bool asInt(const nlohmann::json& j, int64_t& out);
/// A finite number.
bool asFinite(const nlohmann::json& j, double& out);

/// Shortest readable form of a number for messages ("0.0123", "1.5e-07").
std::string num(double value);

inline uint64_t edgeKey(int u, int v) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(u)) << 32) | static_cast<uint32_t>(v);
}
inline int edgeFrom(uint64_t key) { return static_cast<int>(key >> 32); }
inline int edgeTo(uint64_t key) { return static_cast<int>(key & 0xffffffffu); }

// ---- checks ----------------------------------------------------------------------

/// The triangles (valid, distinct indices < nv) form one manifold, consistently
/// oriented disk. Returns the directed boundary edges (edgeKey), each oriented
/// as in its triangle, i.e. with the triangle on its left.
std::unordered_set<uint64_t> checkDisk(const std::vector<std::array<int, 3>>& triangles, int nv,
                                       const std::string& who, Context& ctx);

/// piece.outline is exactly `boundary` traversed counter-clockwise, and its
/// polygon in vertices_2d is simple with positive area.
void checkOutline(const Piece& piece, const std::unordered_set<uint64_t>& boundary,
                  Context& ctx);

/// Seams: structure, coverage of outline edges, end points, 2D lengths.
/// Fills report.seams, maxSeamMismatch, seamLengthMm and Piece::sideCover.
void checkSeams(const nlohmann::json& pattern, std::vector<Piece>& pieces, Context& ctx);

/// Placed pieces on one sheet must not overlap; `what` names the placement in messages.
void checkPlacement(const std::vector<Piece>& pieces, Context& ctx, const std::string& what = "placement");

/// The sheets: the cut line the allowance outside the sew line, both sides of
/// every seam notched at the same arc lengths (0.1 mm) and 3D points (0.5 mm),
/// pieces inside the fabric, printed pieces without overlap.
void checkSheets(const nlohmann::json& pattern, const std::vector<Piece>& pieces, Context& ctx);

}  // namespace plush::check::detail
