#include "fields/ExtremePoints.h"

#include <algorithm>
#include <cmath>

namespace plush {

std::vector<ExtremePoint> findExtremePoints(const MeshTopology& topo, const Eigen::VectorXd& u,
                                            const ExtremePointOptions& options) {
  const int n = static_cast<int>(u.size());
  std::vector<ExtremePoint> found;
  std::vector<int> mark;
  for (int v = 0; v < n; ++v) {
    // A tip shrinks the metric (u < 0), a saddle region stretches it (u > 0);
    // a dip of u inside a stretched region (the corner between two limbs) is
    // not a protrusion, so minima must be negative and maxima positive.
    if (std::abs(u[v]) < options.minMagnitude) continue;
    bool isMin = u[v] < 0, isMax = u[v] > 0;
    for (int w : ringNeighbourhood(topo, v, 2, mark)) {
      if (u[w] <= u[v]) isMin = false;
      if (u[w] >= u[v]) isMax = false;
      if (!isMin && !isMax) break;
    }
    if (isMin || isMax) found.push_back({v, u[v], isMin});
  }
  std::sort(found.begin(), found.end(), [](const ExtremePoint& a, const ExtremePoint& b) {
    return std::abs(a.value) > std::abs(b.value);
  });
  const int limit = options.maxCount > 0
                        ? options.maxCount
                        : std::min(kDefaultMaxExtremePoints, static_cast<int>(std::floor(std::sqrt(double(n)))));
  if (static_cast<int>(found.size()) > limit) found.resize(limit);
  return found;
}

}  // namespace plush
