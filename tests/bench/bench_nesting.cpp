// Nesting many pieces on the fabric (Google Benchmark): the layout stage of
// a pattern with many pieces (the cheese's 93, a template pattern's 59) was
// mostly libnest2d starting a thread per piece for every no-fit polygon.
#include "pattern/Nesting.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace plush;

namespace {

// `count` star-shaped outlines of 5 to 12 lobes, 50 to 175 mm across, the
// same every run.
std::vector<std::vector<Eigen::Vector2d>> lobedShapes(int count) {
  std::vector<std::vector<Eigen::Vector2d>> shapes;
  for (int i = 0; i < count; ++i) {
    const int lobes = 5 + i % 8;
    const double radius = 20.0 + 50.0 * ((i * 37) % 100) / 100.0;
    std::vector<Eigen::Vector2d> outline;
    for (int k = 0; k < 48; ++k) {
      const double a = 2.0 * M_PI * k / 48;
      const double r = radius * (1.0 + 0.25 * std::cos(lobes * a));
      outline.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    shapes.push_back(std::move(outline));
  }
  return shapes;
}

void BM_NestShapes(benchmark::State& state) {
  const auto shapes = lobedShapes(static_cast<int>(state.range(0)));
  NestOptions options;
  options.widthMm = 1100.0;
  options.rotations = NestRotations::Fixed;
  options.fixedRotationDeg.assign(shapes.size(), 0.0);
  NestResult result;
  for (auto _ : state) {
    result = nestShapes(shapes, options);
    benchmark::DoNotOptimize(result.lengthMm);
  }
  state.counters["shapes"] = static_cast<double>(shapes.size());
  state.counters["fabric_use"] = result.use;
}

}  // namespace

BENCHMARK(BM_NestShapes)->Arg(10)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(2);
