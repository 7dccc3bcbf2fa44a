// One piece judged as the greedy removal judges it (Google Benchmark): the
// removal runs checkPiece hundreds of times per pattern, and the largest
// piece of each round bounds its wall time. The stages apart: cutting the
// piece out of the mesh, and the whole check.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "mesh/MeshTopology.h"
#include "seams/Pieces.h"
#include "seams/SeamRemoval.h"

#include <benchmark/benchmark.h>

using namespace plush;

namespace {

// Half of a capsule (edges 1/range(0) long: about 1.5k vertices at 15, 10k
// at 40) as a piece of the whole capsule: the piece ends where its faces do.
// Its caps make it fail on its area change (25 %), as most trials do.
struct HalfCapsule {
  TriMesh mesh;
  MeshTopology topo;
  std::vector<int> faces;
  std::vector<std::uint8_t> seam;
  explicit HalfCapsule(int range) : mesh(shapes::capsule(1.0, 0.5, 1.0 / range)), topo(buildTopology(mesh)) {
    for (int f = 0; f < mesh.numTriangles(); ++f) {
      const auto& t = mesh.triangles[f];
      if ((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]).x() > 0) faces.push_back(f);
    }
    seam.assign(topo.numEdges(), 0);
  }
};

void BM_CutPiece(benchmark::State& state) {
  const HalfCapsule half(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Patch patch = cutPiece(half.mesh, half.topo, half.faces, half.seam);
    benchmark::DoNotOptimize(patch.boundary.data());
  }
  state.counters["faces"] = static_cast<double>(half.faces.size());
}

void BM_CheckPiece(benchmark::State& state) {
  const HalfCapsule half(static_cast<int>(state.range(0)));
  const SourceMesh source = sourceMesh(half.mesh);
  PieceVerdict verdict;
  for (auto _ : state) {
    verdict = checkPiece(half.mesh, half.topo, half.faces, half.seam, 0.05, 0.1, 0.0, &source);
    benchmark::DoNotOptimize(verdict.ok);
  }
  state.counters["faces"] = static_cast<double>(half.faces.size());
  state.counters["passes"] = verdict.ok ? 1 : 0;
  state.SetLabel(verdict.ok ? "passes" : verdict.reason);
}

}  // namespace

BENCHMARK(BM_CutPiece)->Arg(15)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CheckPiece)->Arg(15)->Arg(40)->Unit(benchmark::kMicrosecond);
