#include "learn/torch/PointNetModule.h"
#include "mesh/Errors.h"

#include <algorithm>
#include <cmath>

namespace plush {
namespace {

torch::Tensor crossEntropy(const torch::Tensor& logits, const torch::Tensor& category) {
  return torch::nn::functional::cross_entropy(logits.reshape({-1, logits.size(-1)}), category.reshape({-1}));
}

}  // namespace

std::vector<TrainingStep> trainNetwork(PointNetSegmenter::Module& module,
                                       const std::function<PointCloud(int step, int item)>& sample,
                                       const SegmenterTrainingOptions& options,
                                       const std::function<void(const TrainingStep&)>& progress) {
  if (options.steps < 1 || options.batch < 1) throw InvalidInput("training needs at least one step of one cloud");
  torch::manual_seed(options.seed);
  const TorchThreads threads(std::max(1, options.threads));
  module.train();
  torch::optim::Adam adam(module.parameters(), torch::optim::AdamOptions(options.learningRate));
  std::vector<TrainingStep> log;
  for (int step = 0; step < options.steps; ++step) {
    const int halvings = options.halvingSteps > 0 ? step / options.halvingSteps : 0;
    const double rate = std::max(options.minLearningRate, options.learningRate * std::pow(0.5, halvings));
    for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate);
    std::vector<PointCloud> clouds;
    for (int i = 0; i < options.batch; ++i) clouds.push_back(sample(step, i));
    const CloudBatch batch = toBatch(clouds);
    if (!batch.category.defined()) throw InvalidInput("every training cloud needs a category per point");
    adam.zero_grad();
    const torch::Tensor logits = module.forward(batch.xyz, batch.normals);
    const torch::Tensor loss = crossEntropy(logits, batch.category);
    loss.backward();
    adam.step();
    TrainingStep figures;
    figures.step = step;
    figures.loss = loss.item<double>();
    figures.accuracy = logits.argmax(-1).eq(batch.category).to(torch::kDouble).mean().item<double>();
    figures.learningRate = rate;
    log.push_back(figures);
    if (progress) progress(figures);
  }
  module.eval();
  return log;
}

double networkLoss(PointNetSegmenter::Module& module, const std::vector<PointCloud>& clouds) {
  const CloudBatch batch = toBatch(clouds);
  if (!batch.category.defined()) throw InvalidInput("the clouds need a category per point");
  torch::NoGradGuard noGrad;
  const ModuleMode evaluating(module, false);
  return crossEntropy(module.forward(batch.xyz, batch.normals), batch.category).item<double>();
}

}  // namespace plush
