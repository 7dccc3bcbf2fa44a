// Where to click for a seam edit in tests: on the candidate seam lines (the
// pipeline's candidates port), the point farthest from every final seam,
// as a person restoring a removed candidate would click it; on a seam, the
// point farthest from another.
#pragma once

#include <vtkCell.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace plush::testing {

/// The midpoint of a candidate line cell farthest from every final seam.
inline std::array<double, 3> removedCandidatePoint(vtkPolyData* candidates, vtkPolyData* seams) {
  std::array<double, 3> best{0, 0, 0};
  double bestDistance = -1;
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
    if (nearest > bestDistance) bestDistance = nearest, best = {mid[0], mid[1], mid[2]};
  }
  return best;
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
