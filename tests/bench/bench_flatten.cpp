// The length-preserving flattening of one piece (Google Benchmark): the
// removal's developability test runs it thousands of times per pattern.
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

}  // namespace

BENCHMARK(BM_FlattenLengthPreserving)->Arg(15)->Arg(40)->Unit(benchmark::kMillisecond);
