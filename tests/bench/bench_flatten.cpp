// The length-preserving flattening of one piece (Google Benchmark): the
// removal's developability test runs it thousands of times per pattern,
// and relaxes the interior (ARAP) of those that fold or stretch too much.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Patch.h"

#include <benchmark/benchmark.h>

using namespace plush;

namespace {

// Half a capsule cut along its axis, edges 1/range(0) long: about 1.5k
// vertices at 15, 10k at 40.
void BM_FlattenLengthPreserving(benchmark::State& state) {
  const double edge = 1.0 / static_cast<double>(state.range(0));
  const Patch half =
      shapes::facesWhere(shapes::capsule(1.0, 0.5, edge), [](const Eigen::Vector3d& c) { return c.x() > 0; });
  Flattening flat;
  for (auto _ : state) {
    flat = flattenLengthPreserving(half.mesh, half.boundary[0]);
    benchmark::DoNotOptimize(flat.uv.data());
  }
  state.counters["vertices"] = half.mesh.numVertices();
}

// One ARAP step on the same pieces, through the flattening's factorisation:
// what each step adds to a check that needs it.
void BM_ArapStep(benchmark::State& state) {
  const double edge = 1.0 / static_cast<double>(state.range(0));
  const Patch half =
      shapes::facesWhere(shapes::capsule(1.0, 0.5, edge), [](const Eigen::Vector3d& c) { return c.x() > 0; });
  const FlatteningProblem problem(half.mesh, half.boundary[0]);
  const Flattening start = problem.extend(closeCurve(problem.boundaryLengths(), problem.boundaryTangents()));
  std::vector<Eigen::Vector2d> uv;
  for (auto _ : state) {
    uv = start.uv;
    problem.relaxInterior(uv, 1);
    benchmark::DoNotOptimize(uv.data());
  }
  state.counters["vertices"] = half.mesh.numVertices();
}

}  // namespace

BENCHMARK(BM_FlattenLengthPreserving)->Arg(15)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArapStep)->Arg(15)->Arg(40)->Unit(benchmark::kMillisecond);
