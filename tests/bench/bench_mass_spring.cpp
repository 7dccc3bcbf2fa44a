// Mass-spring flattening of 10k-vertex pieces, one level (Arg 1) against the
// automatic hierarchy (Arg 0), default options otherwise (Google Benchmark).
// The counters say what each reached: the energies should agree, so the
// times compare the cost of the same result.
#include "Shapes.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/MassSpringFlattening.h"
#include "flatten/Patch.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>

using namespace plush;

namespace {

struct Piece {
  Patch patch;
  std::vector<Eigen::Vector2d> start;
  Eigen::VectorXd lengths;  // wanted boundary lengths (empty: the 3D ones)
};

// Half a capsule cut along its axis (a half tube with quarter-sphere ends,
// about 10k vertices), started from its length-preserving flattening with the
// closed lengths kept, as the pattern would call it.
const Piece& capsuleHalf() {
  static const Piece piece = [] {
    Piece p;
    p.patch = shapes::facesWhere(shapes::capsule(1.0, 0.5, 0.025), [](const Eigen::Vector3d& c) { return c.x() > 0; });
    const auto& loop = p.patch.boundary[0];
    p.start = flattenLengthPreserving(p.patch.mesh, loop).uv;
    p.lengths.resize(loop.size());
    for (std::size_t k = 0; k < loop.size(); ++k)
      p.lengths[k] = (p.start[loop[(k + 1) % loop.size()]] - p.start[loop[k]]).norm();
    return p;
  }();
  return piece;
}

// A flat cap of an icosphere (about 10k vertices) started stretched by 1.3 in
// x: all of the error is smooth, the case coarse levels are made for.
const Piece& stretchedFlatDisk() {
  static const Piece piece = [] {
    Piece p;
    p.patch = shapes::facesWhere(shapes::icosphere(6), [](const Eigen::Vector3d& c) { return c.z() > 0.5; });
    for (auto& x : p.patch.mesh.positions) x.z() = 0;
    for (const auto& x : p.patch.mesh.positions) p.start.emplace_back(1.3 * x.x(), x.y());
    return p;
  }();
  return piece;
}

void BM_MassSpring(benchmark::State& state, const Piece& (*make)()) {
  const Piece& piece = make();
  MassSpringOptions options;
  options.levels = static_cast<int>(state.range(0));
  MassSpringFlattening r;
  for (auto _ : state) r = flattenMassSpring(piece.patch.mesh, piece.patch.boundary[0], piece.start, piece.lengths, options);
  state.counters["vertices"] = piece.patch.mesh.numVertices();
  state.counters["levels"] = r.levels;
  state.counters["iterations"] = r.iterations;
  state.counters["energy_start"] = r.energyStart;
  state.counters["energy_end"] = r.energyEnd;
  state.counters["deformation"] = r.deformationRate;
  state.counters["area_change"] = r.areaChange;
  state.counters["flipped"] = r.flippedTriangles;
}

}  // namespace

BENCHMARK_CAPTURE(BM_MassSpring, capsule_half, &capsuleHalf)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_MassSpring, stretched_flat_disk, &stretchedFlatDisk)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);
