// The libtorch side of PointNetSegmenter, shared by the network and its
// training loop (the only two translation units that include libtorch).
#pragma once

#include "learn/PointNetSegmenter.h"

#include <torch/torch.h>

namespace plush {

/// Linear layers with ReLU between and after, over the last dimension.
torch::nn::Sequential sharedMlp(int in, const std::vector<int>& widths);

/// Clouds as tensors: xyz and normals [B, N, 3], categories [B, N] (when every cloud has them).
struct CloudBatch {
  torch::Tensor xyz, normals, category;
};
CloudBatch toBatch(const std::vector<PointCloud>& clouds);

struct PointNetSegmenter::Module : torch::nn::Module {
  explicit Module(const PointNetSize& size);
  /// Per-point category scores (logits) [B, N, categories].
  torch::Tensor forward(const torch::Tensor& xyz, const torch::Tensor& normals);

  PointNetSize size;
  torch::nn::Sequential sa1{nullptr}, sa2{nullptr}, sa3{nullptr}, fp3{nullptr}, fp2{nullptr}, fp1{nullptr},
      head{nullptr};
};

}  // namespace plush
