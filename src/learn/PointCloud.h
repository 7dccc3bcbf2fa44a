// Points sampled on a surface, as the point network reads them: positions
// and unit normals, and for training a part category per point.
#pragma once

#include <vector>

namespace plush {

struct PointCloud {
  std::vector<float> xyz;      // 3 per point
  std::vector<float> normals;  // 3 per point, unit
  std::vector<int> category;   // per point (training and evaluation); empty when unknown

  int size() const { return static_cast<int>(xyz.size() / 3); }
};

}  // namespace plush
