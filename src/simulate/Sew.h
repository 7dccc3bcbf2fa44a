// Sewing a pattern into one closed surface (issue 38).
//
// Every piece contributes its own flat triangles. The two sides of each seam
// (and of each dart) are stitched by arc length along their 2D outlines: the
// side's start meets the other side's end, and a point at a share s of one
// side's length meets the point at 1 - s of the other's (both sides run
// counter-clockwise around their pieces, so they run opposite when sewn).
// Where a vertex of one side lands within a small distance of a vertex of the
// other, the two are welded; where it lands on an edge, that edge is split
// there so the other side gets a vertex to weld to. The sides need not have
// their vertices one to one.
//
// The result must be one closed, consistently oriented surface; otherwise the
// pattern is refused (InvalidInput naming `source`, the problem, a count and
// an example): an outline edge on no seam side or on two, a side of zero
// length, an edge left open or shared by more than two triangles, pieces sewn
// face to back, or pieces that sew into separate surfaces. The surface is
// oriented so that its enclosed volume is positive.
#pragma once

#include "pattern/Pattern.h"
#include "simulate/SewnSurface.h"

#include <string>

namespace plush {

struct SewOptions {
  // A vertex welds to the other side's nearest vertex when their arc
  // positions differ by at most this share of the shorter adjacent edge;
  // farther, the other side's edge is split.
  double weldShareOfEdge = 0.25;
};

SewnSurface sewPattern(const Pattern& pattern, const std::string& source, const SewOptions& options = {});

}  // namespace plush
