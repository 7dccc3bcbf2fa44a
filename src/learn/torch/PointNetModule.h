// The libtorch side of PointNetSegmenter, shared by the network and its
// training loop: the two translation units of the module libplushlearn.so,
// the only ones that include libtorch (learn/PointNetBackend.h).
#pragma once

#include "learn/PointNetSegmenter.h"
#include "learn/SegmenterTraining.h"

#include <torch/torch.h>

namespace plush {

/// Linear layers with ReLU between and after, over the last dimension.
torch::nn::Sequential sharedMlp(int in, const std::vector<int>& widths);

/// Clouds as tensors: xyz and normals [B, N, 3], categories [B, N] (when every cloud has them).
struct CloudBatch {
  torch::Tensor xyz, normals, category;
};
CloudBatch toBatch(const std::vector<PointCloud>& clouds);

/// libtorch's intra-op threads set for a scope, the caller's back at its end.
struct TorchThreads {
  explicit TorchThreads(int threads) : saved(torch::get_num_threads()) { torch::set_num_threads(threads); }
  ~TorchThreads() { torch::set_num_threads(saved); }
  int saved;
};

/// A module in training or evaluation mode for a scope, its mode back at its end.
struct ModuleMode {
  ModuleMode(torch::nn::Module& m, bool training) : module(m), saved(m.is_training()) { m.train(training); }
  ~ModuleMode() { module.train(saved); }
  torch::nn::Module& module;
  bool saved;
};

struct PointNetSegmenter::Module : torch::nn::Module {
  explicit Module(const PointNetSize& size);
  /// Per-point category scores (logits) [B, N, categories].
  torch::Tensor forward(const torch::Tensor& xyz, const torch::Tensor& normals);

  PointNetSize size;
  torch::nn::Sequential sa1{nullptr}, sa2{nullptr}, sa3{nullptr}, fp3{nullptr}, fp2{nullptr}, fp1{nullptr},
      head{nullptr};
};

/// The training loop and the loss of learn/SegmenterTraining.h on the module.
std::vector<TrainingStep> trainNetwork(PointNetSegmenter::Module& module,
                                       const std::function<PointCloud(int step, int item)>& sample,
                                       const SegmenterTrainingOptions& options,
                                       const std::function<void(const TrainingStep&)>& progress);
double networkLoss(PointNetSegmenter::Module& module, const std::vector<PointCloud>& clouds);

}  // namespace plush
