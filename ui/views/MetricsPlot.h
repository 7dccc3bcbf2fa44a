// MetricsPlot: a line chart of one metric against a swept parameter, one
// line per value of the other swept parameters, drawn off screen to PNG
// (needs a display: xvfb-run when there is none).
#pragma once

#include <string>
#include <vector>

namespace plush {

struct PlotLine {
  std::string name;            // "gamma=0.4"
  std::vector<double> x, y;
};

/// Writes the chart to `path` (via a temporary name); throws std::runtime_error when it cannot.
void writeMetricsPlot(const std::string& path, const std::string& title, const std::string& xName,
                      const std::string& yName, const std::vector<PlotLine>& lines, int width, int height);

}  // namespace plush
