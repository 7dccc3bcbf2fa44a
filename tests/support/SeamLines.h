// Where to click for a seam edit in tests: on the candidate seam lines (the
// pipeline's candidates port), the point farthest from every final seam, as
// a person restoring a removed candidate would click it.
#pragma once

#include <vtkCell.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <limits>

namespace plush::testing {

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

}  // namespace plush::testing
