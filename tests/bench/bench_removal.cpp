// One piece judged as the greedy removal judges it (Google Benchmark): the
// removal runs checkPiece hundreds of times per pattern, and the largest
// piece of each round bounds its wall time. The stages apart: cutting the
// piece out of the mesh, the whole check, and the check of a piece joined to
// a big one whose factor is known (a trial next to the body piece).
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

// The half capsule as a trial that joins a neighbour to the big piece it
// starts from (CutFrom::inside): range(1) 0, a disk of radius 0.15 on the
// half's rim (a short seam, as a limb or a crumb joins the body); 1, the
// strip 0 < x <= 0.3 (a whole ring of seam). In case 1 the big piece is
// about half of the trial, which then orders itself afresh, as in
// BM_CheckPiece: started from the factor it took 14.8 and 27.3 ms against
// 12.4 and 20.1 ms.
void BM_CheckPieceFromInside(benchmark::State& state) {
  const HalfCapsule half(static_cast<int>(state.range(0)));
  const bool ring = state.range(1) == 1;
  const SourceMesh source = sourceMesh(half.mesh);
  std::vector<int> big;
  for (int f : half.faces) {
    const auto& t = half.mesh.triangles[f];
    const Eigen::Vector3d c = (half.mesh.positions[t[0]] + half.mesh.positions[t[1]] + half.mesh.positions[t[2]]) / 3;
    const bool neighbour = ring ? c.x() <= 0.3 : (c - Eigen::Vector3d(0, 0.5, 0)).norm() < 0.15;
    if (!neighbour) big.push_back(f);
  }
  const Patch bigPatch = cutPiece(half.mesh, half.topo, big, half.seam);
  const FlatteningProblem bigProblem(bigPatch.mesh, bigPatch.boundary[0],
                                     {&source, &bigPatch.globalFace, &bigPatch.globalVertex, nullptr, true});
  const std::shared_ptr<const InteriorFactor> inside = bigProblem.interiorFactor();
  if (!inside) {
    state.SkipWithError("the big piece is too small to order itself");
    return;
  }
  PieceVerdict verdict;
  for (auto _ : state) {
    verdict = checkPiece(half.mesh, half.topo, half.faces, half.seam, 0.05, 0.1, 0.0, &source, inside.get());
    benchmark::DoNotOptimize(verdict.ok);
  }
  state.counters["faces"] = static_cast<double>(half.faces.size());
  state.counters["inside_rows"] = inside->ldlt.size();
  state.SetLabel(verdict.ok ? "passes" : verdict.reason);
}

}  // namespace

BENCHMARK(BM_CutPiece)->Arg(15)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CheckPiece)->Arg(15)->Arg(30)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CheckPieceFromInside)->Args({30, 0})->Args({40, 0})->Args({30, 1})->Args({40, 1})->Unit(benchmark::kMicrosecond);
