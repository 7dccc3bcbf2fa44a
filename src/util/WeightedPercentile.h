// Percentiles by weight (area): the figures of the maker metrics and of the
// stuffed toy. Header-only, so that plushsimulate, which plushcore links,
// has it too.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace plush {

/// The smallest value v such that the items with value <= v hold `share`
/// of the weight; 0 for no items.
inline double weightedPercentile(std::vector<std::pair<double, double>> valueAndWeight, double share) {
  if (valueAndWeight.empty()) return 0.0;
  std::sort(valueAndWeight.begin(), valueAndWeight.end());
  double total = 0.0;
  for (const auto& [value, weight] : valueAndWeight) total += weight;
  double covered = 0.0;
  for (const auto& [value, weight] : valueAndWeight) {
    covered += weight;
    if (covered >= share * total) return value;
  }
  return valueAndWeight.back().first;
}

/// The same of `values` weighted by `weights` (one each).
inline double weightedPercentile(const std::vector<double>& values, const std::vector<double>& weights, double share) {
  std::vector<std::pair<double, double>> paired;
  paired.reserve(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) paired.emplace_back(values[k], weights[k]);
  return weightedPercentile(std::move(paired), share);
}

}  // namespace plush
