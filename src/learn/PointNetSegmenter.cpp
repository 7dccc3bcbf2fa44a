#include "learn/PointNetSegmenter.h"

#include "learn/PointNetBackend.h"

namespace plush {

void PointNetSegmenter::ModuleDeleter::operator()(Module* module) const {
  if (module) pointNetBackend().destroy(module);
}

PointNetSegmenter::PointNetSegmenter(const PointNetSize& size, unsigned seed)
    : size_(size), module_(pointNetBackend().create(size, seed)) {}

PointNetSegmenter::PointNetSegmenter(Module* loaded)
    : size_(pointNetBackend().size(*loaded)), module_(loaded) {}

PointNetSegmenter::~PointNetSegmenter() = default;
PointNetSegmenter::PointNetSegmenter(PointNetSegmenter&&) noexcept = default;
PointNetSegmenter& PointNetSegmenter::operator=(PointNetSegmenter&&) noexcept = default;

PointNetSegmenter PointNetSegmenter::load(const std::string& path) {
  return PointNetSegmenter(pointNetBackend().load(path));
}

void PointNetSegmenter::save(const std::string& path) const { pointNetBackend().save(*module_, path); }

const PointNetSize& PointNetSegmenter::size() const { return size_; }
PointNetSegmenter::Module& PointNetSegmenter::module() const { return *module_; }

std::size_t PointNetSegmenter::parameterCount() const { return pointNetBackend().parameterCount(*module_); }

std::vector<float> PointNetSegmenter::probabilities(const std::vector<PointCloud>& clouds) const {
  return pointNetBackend().probabilities(*module_, clouds);
}

std::vector<TrainingStep> trainSegmenter(PointNetSegmenter& net,
                                         const std::function<PointCloud(int step, int item)>& sample,
                                         const SegmenterTrainingOptions& options,
                                         const std::function<void(const TrainingStep&)>& progress) {
  return pointNetBackend().train(net.module(), sample, options, progress);
}

double segmenterLoss(const PointNetSegmenter& net, const std::vector<PointCloud>& clouds) {
  return pointNetBackend().loss(net.module(), clouds);
}

}  // namespace plush
