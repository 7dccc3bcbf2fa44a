#include "TrainSegmenter.h"

#include "learn/PointNetSegmenter.h"
#include "util/OutputDirectory.h"
#include "util/StagedFiles.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

int runTrainSegmenter(const TrainSegmenterRequest& r) {
  const plush::OutputDirectory claimed(r.outDir, {"pointnet.pt", "training.json"}, {});
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  plush::PointNetSegmenter net(plush::PointNetSize{}, r.training.seed);
  if (!r.quiet)
    std::cerr << "plushlab: training the segmenter (" << net.parameterCount() << " weights) on " << r.toys.toys
              << " toys, " << r.training.steps << " steps of " << r.training.batch << " clouds of " << r.toys.points
              << " points\n";
  const int batch = r.training.batch;
  double windowLoss = 0.0, windowAccuracy = 0.0;
  int window = 0;
  nlohmann::json curve = nlohmann::json::array();
  const std::vector<plush::TrainingStep> log = plush::trainSegmenter(
      net,
      [&](int step, int item) {
        return plush::trainingCloud(r.toys, static_cast<std::uint64_t>(step) * batch + static_cast<std::uint64_t>(item));
      },
      r.training,
      [&](const plush::TrainingStep& s) {
        windowLoss += s.loss, windowAccuracy += s.accuracy, ++window;
        if (window < 50 && s.step + 1 < r.training.steps) return;
        curve.push_back({{"step", s.step + 1}, {"loss", windowLoss / window}, {"accuracy", windowAccuracy / window},
                         {"learning_rate", s.learningRate}});
        if (!r.quiet) {
          const double t = seconds();
          std::fprintf(stderr, "  step %d/%d  loss %.4f  accuracy %.3f  rate %.1e  %.0f s, about %.0f s left\n", s.step + 1,
                       r.training.steps, windowLoss / window, windowAccuracy / window, s.learningRate, t,
                       t / (s.step + 1) * (r.training.steps - s.step - 1));
        }
        windowLoss = windowAccuracy = 0.0, window = 0;
      });
  plush::StagedFiles files;
  const fs::path weights = fs::path(r.outDir) / "pointnet.pt";
  net.save(files.stage(weights).string());
  const nlohmann::json manifest = {
      {"format", "plushlab-segmenter-training"},
      {"version", 1},
      {"weights", "pointnet.pt"},
      {"parameters", net.parameterCount()},
      {"toys", {{"count", r.toys.toys}, {"first_seed", r.toys.firstSeed}, {"smooth_share", r.toys.smoothShare},
                {"blend", {r.toys.minBlend, r.toys.maxBlend}}, {"points", r.toys.points}}},
      {"training", {{"steps", r.training.steps}, {"batch", r.training.batch}, {"learning_rate", r.training.learningRate},
                    {"halving_steps", r.training.halvingSteps}, {"min_learning_rate", r.training.minLearningRate},
                    {"seed", r.training.seed}, {"threads", r.training.threads}}},
      {"final_loss", curve.empty() ? 0.0 : curve.back()["loss"].get<double>()},
      {"final_accuracy", curve.empty() ? 0.0 : curve.back()["accuracy"].get<double>()},
      {"seconds", seconds()},
      {"curve", curve}};
  files.write(fs::path(r.outDir) / "training.json", manifest.dump(1) + "\n");
  files.commit();
  if (!r.quiet)
    std::fprintf(stderr, "plushlab: trained in %.0f s, final loss %.4f, accuracy %.3f; wrote pointnet.pt and training.json to %s\n",
                 seconds(), manifest["final_loss"].get<double>(), manifest["final_accuracy"].get<double>(), r.outDir.c_str());
  return 0;
}
