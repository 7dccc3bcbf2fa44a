// The point network's libtorch side lives in a module of its own
// (libplushlearn.so), opened the first time a network is made or loaded:
// libtorch's start-up costs about half a second, which every run of every
// program paid when it was linked in, whether it used the network or not.
// This is the table of functions the module hands over; plain C++.
#pragma once

#include "learn/PointNetSegmenter.h"
#include "learn/SegmenterTraining.h"

#include <string>

namespace plush {

struct PointNetBackend {
  int version;  // kPointNetBackendVersion of the module's build
  PointNetSegmenter::Module* (*create)(const PointNetSize& size, unsigned seed);
  void (*destroy)(PointNetSegmenter::Module* module);
  /// Throws InvalidInput naming `path` when it is not a segmenter's weights.
  PointNetSegmenter::Module* (*load)(const std::string& path);
  const PointNetSize& (*size)(const PointNetSegmenter::Module& module);
  void (*save)(const PointNetSegmenter::Module& module, const std::string& path);
  std::size_t (*parameterCount)(const PointNetSegmenter::Module& module);
  std::vector<float> (*probabilities)(PointNetSegmenter::Module& module, const std::vector<PointCloud>& clouds);
  std::vector<TrainingStep> (*train)(PointNetSegmenter::Module& module,
                                     const std::function<PointCloud(int step, int item)>& sample,
                                     const SegmenterTrainingOptions& options,
                                     const std::function<void(const TrainingStep&)>& progress);
  double (*loss)(PointNetSegmenter::Module& module, const std::vector<PointCloud>& clouds);
};

constexpr int kPointNetBackendVersion = 1;

/// The module's entry point, looked up by this name.
#define PLUSH_POINTNET_BACKEND_SYMBOL "plushPointNetBackend"

/// The module's table, the module opened on the first call (thread-safe):
/// from $PLUSH_LEARN_MODULE when set, else where the build put it. Throws
/// SolverFailure naming the path and the loader's reason when it cannot be
/// opened or is of another version.
const PointNetBackend& pointNetBackend();

/// Where pointNetBackend() looks for the module.
std::string pointNetModulePath();

}  // namespace plush
