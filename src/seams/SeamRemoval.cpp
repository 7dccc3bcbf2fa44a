#include "seams/SeamRemoval.h"

#include "flatten/BoundaryFirstFlattening.h"
#include "seams/removal/GreedyRemoval.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <memory>

namespace plush {

SeamRemovalStats removeSeamsGreedily(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds,
                                     const SeamRemovalOptions& options) {
  const SourceMesh source = sourceMesh(mesh);
  if (options.pruneDarts) pruneDanglingSeams(topo, kinds);
  const int cutsAdded = makePiecesDevelopable(mesh, topo, w, kinds, options, &source);
  // One removal per order, side by side on the threads (each removal alone
  // keeps fewer than 2 threads busy: it judges ahead what it may not need),
  // and the one with the shortest seams is kept; the first on a tie.
  std::vector<double> exponents = options.lengthExponents.empty() ? std::vector<double>{1.5} : options.lengthExponents;
  if (mesh.numTriangles() > options.moreOrdersUpToTriangles) exponents.resize(1);
  const int orders = static_cast<int>(exponents.size());
  SeamRemovalOptions each = options;
  each.threads = std::max(1, options.threads / orders);
  std::vector<std::unique_ptr<removal::GreedyRemoval>> runs(orders);
  parallelFor(orders, options.threads, [&](int k) {
    runs[k] = std::make_unique<removal::GreedyRemoval>(mesh, topo, w, nodes, kinds, each, source, exponents[k]);
    runs[k]->toFixedPoint(false);
    runs[k]->finish();
  });
  int best = 0;
  if (orders > 1) {
    const std::vector<double> lengths = edgeLengths(mesh, topo);
    for (int k = 1; k < orders; ++k)
      if (seamLength(lengths, runs[k]->kinds) < seamLength(lengths, runs[best]->kinds)) best = k;
  }
  // The seam moves go on from the one kept, on all the threads: run in each
  // order, one thread each, they take more than twice as long, even on a
  // model with none to move. Then the crumbs again, where seams moved.
  removal::GreedyRemoval& kept = *runs[best];
  kept.setThreads(options.threads);
  if (options.moveSeams && !kept.stats.budgetSpent) {
    const int before = kept.stats.seamsMoved;
    kept.toFixedPoint(true);
    if (kept.stats.seamsMoved > before) kept.finish();
  }
  kinds = std::move(kept.kinds);
  SeamRemovalStats chosen = kept.stats;
  chosen.cutsAdded = cutsAdded;
  chosen.ordersTried = orders;
  chosen.pieceChecks = 0;
  chosen.facesFlattened = 0;
  for (const auto& run : runs) {
    chosen.pieceChecks += run->stats.pieceChecks;
    chosen.facesFlattened += run->stats.facesFlattened;
  }
  return chosen;
}

}  // namespace plush
