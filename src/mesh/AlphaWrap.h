// AlphaWrap: any triangle soup (overlapping parts, holes, non-manifold edges
// and vertices, degenerate or duplicated faces, flipped components) wrapped
// into one closed, oriented 2-manifold with CGAL's 3D Alpha Wrapping, then
// remeshed to an even working edge length, each face labelled with the
// label of the input face nearest it (so texture and part seams survive).
#pragma once

#include "mesh/TriMesh.h"

#include <string>

namespace plush {

struct WrapOptions {
  // Shares of the input's bounding-box diagonal; 0 chooses them. alpha is
  // the carving ball's radius: hollows and gaps narrower than about twice
  // it are bridged, finer ones followed (holes are closed by patches first,
  // whatever their size). The offset is how far outside the input the wrap
  // lies.
  double alpha = 0.0;
  double offset = 0.0;
};

// The default choices, shares of the diagonal (docs/method.md, "Wrapping").
inline constexpr double kWrapAlpha = 0.01;
inline constexpr double kWrapOffsetPerAlpha = 1.0 / 30.0;
inline constexpr double kWrapEdgeLength = 0.012;    // the working edge length

// What a wrap did, for the user and pattern.json.
struct WrapFigures {
  double alpha = 0.0, offset = 0.0;  // as used, shares of the diagonal
  int holes = 0;                     // the input's open boundary loops, closed by patches
  double largestHole = 0.0;          // the widest one's diameter, share of the diagonal
  // How far the wrap is from the input, shares of the input's diagonal: its
  // vertices' distance to the input's surface, mean and largest (where it
  // bridges a gap or a hollow). Not counted: vertices on the patch over a
  // hole (nearest its fan), whose distance is the hole's, not an error.
  // Nor the other way: the faces of overlapping parts that lie inside
  // others are rightly far from the wrap.
  double meanDeviation = 0.0, largestDeviation = 0.0;
  int patchVertices = 0;
  // The wrap's separate pieces other than the largest (a part floating free
  // of the model), which are left out, and their share of the wrap's area.
  int droppedPieces = 0;
  double droppedArea = 0.0;
  int skippedFaces = 0;  // input faces with no area, which wrap nothing
};

struct WrapResult {
  // Closed, oriented outward, in the input's coordinates; faceLabel from the
  // input face nearest each face; sourceFace and sourceVertex its own ids
  // (the pattern refers to this surface, wrapped.obj).
  TriMesh mesh;
  WrapFigures figures;
};

/// Throws InvalidInput naming `sourceName` when the input has no face with
/// an area (empty, points or lines only) or a non-finite coordinate.
/// Deterministic (one thread).
WrapResult wrapSurface(const TriMesh& soup, const std::string& sourceName, const WrapOptions& options = {});

/// One line for a user: alpha, offset, deviation and what was left out.
std::string describeWrap(const WrapFigures& wrap);

}  // namespace plush
