// The point network of the data-driven paper's part segmentation (seed 001,
// section 4.1): PointNet++ (Qi et al. 2017) with single-scale grouping, two
// set-abstraction levels and a global one, feature propagation back to every
// point, a part category per point. libtorch stays inside the module of
// src/learn/torch (learn/PointNetBackend.h); this header is plain C++.
#pragma once

#include "learn/PointCloud.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace plush {

/// The network's shape. The defaults are the shipped segmenter's; tests use
/// smaller ones. Radii are in the units of a cloud scaled into the unit ball.
struct PointNetSize {
  int categories = 8;  // PartCategory's
  int centroids1 = 256, neighbours1 = 32;
  double radius1 = 0.12;
  std::vector<int> mlp1 = {32, 32, 64};
  int centroids2 = 64, neighbours2 = 32;
  double radius2 = 0.3;
  std::vector<int> mlp2 = {64, 64, 128};
  std::vector<int> mlp3 = {128, 256};  // the global level
  std::vector<int> fp3 = {128, 128}, fp2 = {128, 64}, fp1 = {64, 64};
  int head = 64;
};

class PointNetSegmenter {
 public:
  /// Fresh weights drawn from `seed` (libtorch's default initialisation).
  explicit PointNetSegmenter(const PointNetSize& size = {}, unsigned seed = 1);
  ~PointNetSegmenter();
  PointNetSegmenter(PointNetSegmenter&&) noexcept;
  PointNetSegmenter& operator=(PointNetSegmenter&&) noexcept;

  /// Weights and shape as `save` writes them; throws InvalidInput naming
  /// `path` when it cannot be read or is not a segmenter.
  static PointNetSegmenter load(const std::string& path);
  /// Throws std::runtime_error naming `path` when it cannot be written.
  void save(const std::string& path) const;

  const PointNetSize& size() const;
  std::size_t parameterCount() const;

  /// Per point of each cloud, size().categories probabilities, cloud after
  /// cloud. The clouds of one call have the same number of points. Runs on
  /// one thread, so the result does not depend on the machine's cores.
  std::vector<float> probabilities(const std::vector<PointCloud>& clouds) const;

  struct Module;  // the libtorch module (learn/torch/PointNetModule.h)
  Module& module() const;

 private:
  explicit PointNetSegmenter(Module* loaded);
  struct ModuleDeleter {
    void operator()(Module* module) const;
  };
  PointNetSize size_;
  std::unique_ptr<Module, ModuleDeleter> module_;
};

}  // namespace plush
