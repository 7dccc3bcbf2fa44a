// Independent checker of pattern.json (DESIGN.md section 5): everything is
// recomputed from the JSON geometry and the input mesh; the JSON's own
// "metrics" and "length_*" fields are never read.
//
// Reading of the contract (where DESIGN.md leaves room):
// - "faces" are input face ids as the readers number them (sourceFace: the
//   polygon's index in the file). A polygon split into k triangles may be
//   listed by up to k pieces, since a seam may run along a fan diagonal; a
//   triangle input face must be listed exactly once, and no piece may list an
//   id twice. The area check (1 %) catches double coverage that ids cannot.
// - source.faces is that polygon count (max id + 1), source.vertices the
//   reader's vertex count; both must match the input mesh.
// - Outline edge k joins outline[k] and outline[(k + 1) % n]. A seam side from
//   outline_from = i to outline_to = j covers the edges i, i+1, ..., j-1 (mod n),
//   i.e. both end vertices are included; i == j means the whole outline (a
//   closed seam, e.g. a cap), since an empty side means nothing.
// - Both outlines are counter-clockwise and both sides run in outline order,
//   so two sewn sides traverse the shared 3D curve in opposite directions:
//   side 1's start meets side 2's end and side 1's end side 2's start. The
//   same-direction pairing is a violation that says it was found.
// - A seam with one side has no partner to compare (no pairing checks).
// - Beyond the list: the two sides of a seam are one cut in one mesh,
//   so their 3D lengths must agree to 1e-4; piece and seam ids are unique.
// - Placed pieces that merely touch count as overlapping: a cutter needs a gap.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace plush::check {

struct PatternReport {
  // Each one line: what is wrong, with the piece/seam id and a number.
  std::vector<std::string> violations;
  int pieces = 0, seams = 0;
  // Over pieces, |A2D - A3D| / A3D from vertices_2d / vertices_3d and triangles.
  double maxAreaChange = 0;
  // Over seams, |a - b| / max(a, b) of the two sides' 2D lengths from vertices_2d.
  double maxSeamMismatch = 0;
  // Sum over seams of length_3d, recomputed from vertices_3d along the first side.
  double seamLengthMm = 0;
  // Of the input mesh, * mm_per_unit^2.
  double surfaceAreaMm2 = 0;
  bool ok() const { return violations.empty(); }
};

/// `pattern`: the parsed pattern.json; `inputMeshPath`: the input mesh file the
/// pattern was made from (read with plush::readMesh).
/// Checks: format/version/units and the structure of every key (a missing key
/// or a wrong type is a violation, never a crash); the pieces cover every input
/// face and the surface area (1 %); vertices_3d = input position * mm_per_unit
/// (1e-3 of the mesh diagonal); triangles counter-clockwise in 2D; each piece a
/// disk whose outline is exactly its triangles' boundary loop, counter-clockwise
/// and simple; area change <= h (parameters.h, default 0.05); every outline
/// edge in exactly one seam side; sewn sides meet at the same 3D end points
/// (1e-6 of the diagonal) and have 2D lengths within 0.5 %; placed pieces on a
/// sheet do not overlap (cut_outline if non-empty, else the outline; placed =
/// rotate by rotation_deg counter-clockwise about the origin, then + (x, y));
/// no piece zero-area or a needle (kZeroAreaShare, kNeedleShare).
/// Never throws on any JSON value; an unreadable mesh is a violation.
PatternReport checkPattern(const nlohmann::json& pattern, const std::string& inputMeshPath);

/// A piece is refused as zero-area when its 2D area is under this share of
/// the input's surface (at 300 mm the teddy's floor is 0.015 mm^2), and as a
/// needle when 2 area / perimeter (half a strip's width) is under this share
/// of the square root of the surface (the teddy's: 0.08 mm). Pieces too
/// narrow to sew (under twice the allowance across) are far above both.
inline constexpr double kZeroAreaShare = 1e-7;
inline constexpr double kNeedleShare = 2e-4;

}  // namespace plush::check
