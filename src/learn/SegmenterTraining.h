// Training the point network: Adam on the per-point cross-entropy, the
// learning rate halved at fixed steps down to a floor (the data-driven
// paper's settings: Adam, batch 4, 5e-4 decaying, at least 1e-5), one batch
// of freshly drawn clouds per step. Seeded: the same options and samples
// give the same weights on one machine.
#pragma once

#include "learn/PointNetSegmenter.h"

#include <functional>
#include <vector>

namespace plush {

struct SegmenterTrainingOptions {
  int steps = 12000;
  int batch = 4;
  double learningRate = 5e-4;
  int halvingSteps = 3000;         // the rate is halved after every this many steps
  double minLearningRate = 1e-5;
  unsigned seed = 1;               // libtorch's generator (weights are drawn by the network's own seed)
  int threads = 1;                 // libtorch's intra-op threads while training
};

struct TrainingStep {
  int step = 0;
  double loss = 0.0;           // mean cross-entropy of the step's batch
  double accuracy = 0.0;       // share of the batch's points whose most likely category is right
  double learningRate = 0.0;
};

/// Trains `net` in place. `sample(step, item)` draws the item-th cloud of a
/// step's batch (with categories; every cloud the same size). `progress` is
/// called after every step. Returns every step's figures.
std::vector<TrainingStep> trainSegmenter(PointNetSegmenter& net,
                                         const std::function<PointCloud(int step, int item)>& sample,
                                         const SegmenterTrainingOptions& options,
                                         const std::function<void(const TrainingStep&)>& progress = {});

/// The mean cross-entropy of `net` over `clouds` (with categories), without training.
double segmenterLoss(const PointNetSegmenter& net, const std::vector<PointCloud>& clouds);

}  // namespace plush
