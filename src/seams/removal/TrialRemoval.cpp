#include "seams/removal/TrialRemoval.h"

#include <algorithm>
#include <iterator>

namespace plush::removal {

TrialRemoval removeForTrial(const MeshTopology& topo, const SeamSegment& segment, bool pruneDarts,
                            const PieceTracker& tracker, std::vector<std::uint8_t>& kinds) {
  TrialRemoval trial;
  for (int e : segment.edges) {
    if (!kinds[e]) {  // already gone with an earlier dangling chain
      for (auto [g, k] : trial.saved) kinds[g] = k;
      trial.saved.clear();
      return trial;
    }
    trial.saved.push_back({e, kinds[e]});
    kinds[e] = 0;
  }
  trial.valid = true;
  // Every seam chain left dangling goes too: a removal merges pieces and
  // leaves no dart behind.
  if (pruneDarts) {
    std::vector<int> ends;
    for (int e : segment.edges)
      for (int v : topo.edges[e]) ends.push_back(v);
    pruneDanglingSeams(topo, kinds, ends, &trial.saved);
  }
  // The removed edges join the pieces on their sides into one (the sides
  // of a segment are seam-free fans, and a pruned chain lay inside them).
  for (auto [e, k] : trial.saved)
    for (int f : topo.edgeFaces[e]) trial.pieceIds.push_back(tracker.facePiece[f]);
  std::sort(trial.pieceIds.begin(), trial.pieceIds.end());
  trial.pieceIds.erase(std::unique(trial.pieceIds.begin(), trial.pieceIds.end()), trial.pieceIds.end());
  std::vector<int> merged;
  for (int id : trial.pieceIds) {
    if (trial.pieceIds.size() >= 2 && (!trial.largestMerged || tracker.faces[id].size() > trial.largestMerged->size()))
      trial.largestMerged = &tracker.faces[id];
    std::vector<int> next;
    next.reserve(merged.size() + tracker.faces[id].size());
    std::merge(merged.begin(), merged.end(), tracker.faces[id].begin(), tracker.faces[id].end(),
               std::back_inserter(next));
    merged.swap(next);
  }
  trial.pieces.push_back(std::move(merged));
  return trial;
}

void accept(TrialRemoval& trial, PieceTracker& tracker) {
  const int into = trial.pieceIds.front();
  for (int id : trial.pieceIds)
    if (id != into)
      for (int f : tracker.faces[id]) tracker.facePiece[f] = into;
  for (int id : trial.pieceIds) tracker.faces[id].clear();
  tracker.faces[into] = std::move(trial.pieces.front());
}

void acceptParted(TrialRemoval& trial, const std::vector<std::vector<int>>& parts, PieceTracker& tracker) {
  accept(trial, tracker);
  const int into = tracker.facePiece[parts.front().front()];
  tracker.faces[into] = parts.front();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    for (int f : parts[k]) tracker.facePiece[f] = static_cast<int>(tracker.faces.size());
    tracker.faces.push_back(parts[k]);
  }
}

void putBack(const TrialRemoval& trial, std::vector<std::uint8_t>& kinds) {
  for (auto [e, k] : trial.saved) kinds[e] = k;
}

}  // namespace plush::removal
