// Verdicts of the piece check, kept by piece and computed ahead on the
// threads: the greedy removal judges the same pieces again and again.
#pragma once

#include "flatten/BoundaryFirstFlattening.h"
#include "mesh/TriMesh.h"
#include "seams/PieceCheck.h"
#include "seams/SeamRemovalOptions.h"
#include "seams/removal/TrialRemoval.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace plush::removal {

// A piece is its faces plus the seam edges inside it (darts and slits); the
// same piece comes up again and again across passes, so verdicts are kept.
// The key also takes the seam edges around the piece, unless `innerOnly`
// (then it is the same for every trial that removes a seam around the
// piece; `faces` ascending).
std::uint64_t pieceKey(const MeshTopology& topo, const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                       bool innerOnly = false);

// Verdicts are a pure function of a piece (its faces and inner seam edges),
// so they can be computed ahead, in parallel, and kept by key.
class VerdictCache {
  enum class Outcome : std::uint8_t { Passes, OverArea, Crosses, Refused };

 public:
  /// `keepCrossedOutlines`: keep the flat outline of every piece that fails
  /// only on crossing itself (for the bay cuts).
  VerdictCache(const TriMesh& mesh, const MeshTopology& topo, const SourceMesh& source, double maxAreaChange,
               double maxMeanDistortion, double maxWidth, int threads, bool keepCrossedOutlines)
      : mesh_(mesh),
        topo_(topo),
        maxAreaChange_(maxAreaChange),
        maxMeanDistortion_(maxMeanDistortion),
        maxWidth_(maxWidth),
        widths_(std::make_shared<WidthTally>()),
        threads_(std::max(1, threads)),
        keepCrossedOutlines_(keepCrossedOutlines),
        source_(source) {}

  /// Queues the pieces of `trial` whose verdict is not known yet, as seen
  /// with the seams `kinds`.
  void request(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds);

  /// Computes the queued verdicts, spread over the threads, and counts them
  /// and their faces in `stats` (pieceChecks, facesFlattened).
  void compute(SeamRemovalStats& stats);

  void setThreads(int threads) { threads_ = std::max(1, threads); }

  /// An empty cache for the same mesh that judges with another mean-distortion bound.
  VerdictCache withMeanDistortion(double maxMeanDistortion) const;

  /// The width bound's refusals and the widest piece passing, in this cache
  /// and those made from it.
  void tallyWidths(SeamRemovalStats& stats) const {
    stats.widthRefusals = widths_->refusals;
    stats.widestPassing = widths_->widestPassing;
  }

  /// Pieces queued and not computed yet, and their faces.
  std::size_t pending() const { return pending_.size(); }
  std::size_t pendingFaces() const {
    std::size_t faces = 0;
    for (const auto& task : pending_) faces += task.faces.size();
    return faces;
  }

  bool known(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    for (const auto& piece : trial.pieces)
      if (!verdicts_.count(pieceKey(topo_, piece, kinds))) return false;
    return true;
  }

  /// Every piece of `trial` passes (all must have been computed).
  bool allPass(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    for (const auto& piece : trial.pieces)
      if (verdicts_.at(pieceKey(topo_, piece, kinds)) != Outcome::Passes) return false;
    return true;
  }

  /// All pieces of `trial` are known, and those that fail only change their
  /// area too much (or need too much change to close): what a dart eases.
  bool failsOnlyOnArea(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    bool over = false;
    for (const auto& piece : trial.pieces) {
      const auto it = verdicts_.find(pieceKey(topo_, piece, kinds));
      if (it == verdicts_.end() || it->second == Outcome::Refused || it->second == Outcome::Crosses) return false;
      over |= it->second == Outcome::OverArea;
    }
    return over;
  }

  /// The flat outline of a piece judged to cross itself, or null (also
  /// when the cache does not keep them).
  const std::vector<Eigen::Vector2d>* crossedOutline(const std::vector<int>& piece,
                                                     const std::vector<std::uint8_t>& kinds) const {
    const auto it = crossedOutlines_.find(pieceKey(topo_, piece, kinds));
    return it == crossedOutlines_.end() ? nullptr : &it->second;
  }

  /// All pieces of `trial` are known, and those that fail do so only because
  /// their flat outline meets itself.
  bool failsOnlyOnOutline(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    bool crosses = false;
    for (const auto& piece : trial.pieces) {
      const auto it = verdicts_.find(pieceKey(topo_, piece, kinds));
      if (it == verdicts_.end() || (it->second != Outcome::Passes && it->second != Outcome::Crosses)) return false;
      crosses |= it->second == Outcome::Crosses;
    }
    return crosses;
  }

 private:
  // A trial of this many faces or more, whose largest merged piece has as
  // many, starts from that piece's factor: about kOwnOrderingFrom interior
  // vertices, where a piece orders itself.
  static constexpr std::size_t kInsideFromFaces = 2 * kOwnOrderingFrom;
  // A factor filled in to more than this many times InteriorFactor::ownOrderFill
  // is not started from: the next trial orders itself afresh.
  static constexpr double kMostFillGrowth = 2.0;
  // Batches a kept factor waits for its next use. A passing trial taken is
  // started from in the next batch; keeping factors longer only raised the
  // peak memory of big meshes, and was no faster.
  static constexpr int kBatchesKept = 1;

  struct Task {
    std::uint64_t key;
    std::vector<int> faces;
    std::vector<std::uint8_t> kinds;  // the seams as the trial saw them
    std::optional<std::uint64_t> insideKey;  // of the largest piece it merges (innerOnly), for a big trial
  };

  /// Per pending task, the factor of its inside piece (kept when that piece
  /// passed as a trial) or null. A factor not used for kBatchesKept batches
  /// is dropped: the piece it was made for has changed, or was not taken.
  std::vector<const InteriorFactor*> insideFactors();

  struct KeptFactor {
    std::shared_ptr<const InteriorFactor> factor;
    int usedIn = 0;  // batch
  };
  const TriMesh& mesh_;
  const MeshTopology& topo_;
  double maxAreaChange_;
  double maxMeanDistortion_;
  double maxWidth_;
  struct WidthTally {
    int refusals = 0;
    double widestPassing = 0.0;
  };
  std::shared_ptr<WidthTally> widths_;
  int threads_;
  bool keepCrossedOutlines_;
  const SourceMesh& source_;
  std::unordered_map<std::uint64_t, Outcome> verdicts_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> crossedOutlines_;  // of the Crosses verdicts
  std::vector<Task> pending_;
  std::unordered_map<std::uint64_t, KeptFactor> insides_;  // by pieceKey(..., innerOnly)
  int batch_ = 0;
};

// Trials judged ahead per thread in the greedy removal: enough for the
// threads to share out pieces of unequal size, few enough that little is
// judged for nothing when a removal is accepted.
constexpr int kLookahead = 4;
constexpr std::size_t kLookaheadScan = 32;  // segments looked through for them

// Queues later trials, judged as if `trial` (not queued) is refused, while
// the other threads would have less to do than `trial` gives one: most
// trials are refused, and if this one is accepted their verdicts go unused.
// `queueNext` queues the next later trial, or returns false when none is
// left. (Filling up by count alone left the second thread idle for most of
// each round where one big trial came with one or two small ones.)
void queueAsIfRefused(VerdictCache& verdicts, int threads, const TrialRemoval& trial,
                      const std::function<bool()>& queueNext);

}  // namespace plush::removal
