#include "seams/removal/VerdictCache.h"

#include "util/ParallelFor.h"

#include <algorithm>
#include <iterator>

namespace plush::removal {

std::uint64_t pieceKey(const MeshTopology& topo, const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                       bool innerOnly) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) { h = (h ^ (x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) * 1099511628211ull; };
  auto inner = [&](int e) {
    for (int g : topo.edgeFaces[e])
      if (!std::binary_search(faces.begin(), faces.end(), g)) return false;
    return true;
  };
  for (int f : faces) {
    mix(static_cast<std::uint64_t>(f));
    for (int e : topo.faceEdges[f])
      if (kinds[e] && (!innerOnly || inner(e))) mix(0x100000000ull + static_cast<std::uint64_t>(e));
  }
  return h;
}

void VerdictCache::request(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) {
  for (const auto& piece : trial.pieces) {
    const std::uint64_t key = pieceKey(topo_, piece, kinds);
    if (verdicts_.count(key)) continue;
    bool queued = false;
    for (const auto& task : pending_) queued |= task.key == key;
    if (!queued) {
      pending_.push_back({key, piece, kinds, std::nullopt});
      if (trial.largestMerged && piece.size() >= kInsideFromFaces && trial.largestMerged->size() >= kInsideFromFaces)
        pending_.back().insideKey = pieceKey(topo_, *trial.largestMerged, kinds, true);
    }
  }
}

void VerdictCache::compute(SeamRemovalStats& stats) {
  // Largest pieces first, so that no thread is left with a big one at the end.
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Task& a, const Task& b) { return a.faces.size() > b.faces.size(); });
  const std::vector<const InteriorFactor*> inside = insideFactors();
  std::vector<Outcome> outcome(pending_.size(), Outcome::Refused);
  std::vector<std::vector<Eigen::Vector2d>> crossed(pending_.size());
  std::vector<std::shared_ptr<const InteriorFactor>> factors(pending_.size());
  std::vector<double> widths(pending_.size(), 0.0);
  parallelFor(static_cast<int>(pending_.size()), threads_, [&](int i) {
    const bool big = pending_[i].faces.size() >= kInsideFromFaces;
    PieceVerdict v = checkPiece(mesh_, topo_, pending_[i].faces, pending_[i].kinds, maxAreaChange_,
                                maxMeanDistortion_, 0.0, &source_, inside[i], big);
    crossed[i] = std::move(v.crossedOutline);
    widths[i] = v.ok ? v.width : 0.0;
    factors[i] = std::move(v.factor);
    outcome[i] = v.ok && v.width > maxWidth_ ? Outcome::Refused
                 : v.ok             ? Outcome::Passes
                 : v.overArea       ? Outcome::OverArea
                 : v.outlineCrosses ? Outcome::Crosses
                                    : Outcome::Refused;
  });
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    verdicts_[pending_[i].key] = outcome[i];
    if (widths[i] > maxWidth_) ++widths_->refusals;
    else widths_->widestPassing = std::max(widths_->widestPassing, widths[i]);
    const InteriorFactor* factor = factors[i].get();
    if (factor && factor->ldlt.nonZeros() <= kMostFillGrowth * factor->ownOrderFill * factor->ldlt.size())
      insides_[pieceKey(topo_, pending_[i].faces, pending_[i].kinds, true)] = {std::move(factors[i]), batch_};
    if (keepCrossedOutlines_ && outcome[i] == Outcome::Crosses)
      crossedOutlines_[pending_[i].key] = std::move(crossed[i]);
  }
  stats.pieceChecks += static_cast<int>(pending_.size());
  stats.facesFlattened += static_cast<std::int64_t>(pendingFaces());
  pending_.clear();
}

std::vector<const InteriorFactor*> VerdictCache::insideFactors() {
  ++batch_;
  std::vector<const InteriorFactor*> inside(pending_.size(), nullptr);
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (!pending_[i].insideKey) continue;
    const auto it = insides_.find(*pending_[i].insideKey);
    if (it == insides_.end()) continue;
    it->second.usedIn = batch_;
    inside[i] = it->second.factor.get();
  }
  for (auto it = insides_.begin(); it != insides_.end();)
    it = it->second.usedIn + kBatchesKept < batch_ ? insides_.erase(it) : std::next(it);
  return inside;
}

VerdictCache VerdictCache::withMeanDistortion(double maxMeanDistortion) const {
  VerdictCache other(mesh_, topo_, source_, maxAreaChange_, maxMeanDistortion, maxWidth_, threads_, false);
  other.widths_ = widths_;  // one tally
  return other;
}

void queueAsIfRefused(VerdictCache& verdicts, int threads, const TrialRemoval& trial,
                      const std::function<bool()>& queueNext) {
  std::size_t trialFaces = 0;
  for (const auto& piece : trial.pieces) trialFaces += piece.size();
  const auto otherThreads = static_cast<std::size_t>(std::max(1, threads) - 1);
  while ((verdicts.pending() < otherThreads || verdicts.pendingFaces() < otherThreads * trialFaces) && queueNext()) {
  }
}

}  // namespace plush::removal
