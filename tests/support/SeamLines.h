// Where to click for a seam edit in tests: on the candidate seam lines (the
// pipeline's candidates port), points far from every final seam, as a
// person restoring a removed candidate would click them.
#pragma once

#include <vtkCell.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace plush::testing {

/// Midpoints of candidate line cells, farthest from the final seams first
/// (at most `count`).
inline std::vector<std::array<double, 3>> removedCandidatePoints(vtkPolyData* candidates, vtkPolyData* seams,
                                                                 std::size_t count) {
  std::vector<std::pair<double, std::array<double, 3>>> ranked;
  for (vtkIdType c = 0; c < candidates->GetNumberOfCells(); ++c) {
    vtkCell* cell = candidates->GetCell(c);
    if (cell->GetNumberOfPoints() < 2) continue;
    double a[3], b[3], mid[3];
    candidates->GetPoint(cell->GetPointId(0), a);
    candidates->GetPoint(cell->GetPointId(1), b);
    for (int k = 0; k < 3; ++k) mid[k] = 0.5 * (a[k] + b[k]);
    double nearest = std::numeric_limits<double>::infinity();
    for (vtkIdType p = 0; p < seams->GetNumberOfPoints(); ++p) {
      double q[3];
      seams->GetPoint(p, q);
      nearest = std::min(nearest, std::hypot(q[0] - mid[0], q[1] - mid[1], q[2] - mid[2]));
    }
    ranked.push_back({-nearest, {mid[0], mid[1], mid[2]}});
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < ranked.size() && out.size() < count; ++i) {
    // One per seam: skip points close to one already taken.
    bool near = false;
    for (const auto& p : out) near |= std::hypot(p[0] - ranked[i].second[0], p[1] - ranked[i].second[1], p[2] - ranked[i].second[2]) < 0.05;
    if (!near) out.push_back(ranked[i].second);
  }
  return out;
}

/// The one farthest from the final seams.
inline std::array<double, 3> removedCandidatePoint(vtkPolyData* candidates, vtkPolyData* seams) {
  const auto points = removedCandidatePoints(candidates, seams, 1);
  return points.empty() ? std::array<double, 3>{0, 0, 0} : points.front();
}

/// The point of the seam lines farthest from `from`.
inline std::array<double, 3> seamPointFarFrom(vtkPolyData* seams, const std::array<double, 3>& from) {
  std::array<double, 3> best{0, 0, 0};
  double bestDistance = -1;
  for (vtkIdType p = 0; p < seams->GetNumberOfPoints(); ++p) {
    double q[3];
    seams->GetPoint(p, q);
    const double d = std::hypot(q[0] - from[0], q[1] - from[1], q[2] - from[2]);
    if (d > bestDistance) bestDistance = d, best = {q[0], q[1], q[2]};
  }
  return best;
}

}  // namespace plush::testing
