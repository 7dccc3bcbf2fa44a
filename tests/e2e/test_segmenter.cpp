// The learned segmenter from the command line: a generated toy without face
// labels gets its parts with their categories, patterns with them and
// passes the check; a tiny training run writes weights that load; a
// segmenter that does not exist is a bad argument.
#include "CliRun.h"
#include "PatternCheck.h"
#include "TestFiles.h"
#include "learn/PointNetSegmenter.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

using plush::testing::CliRun;
using plush::testing::readFile;
constexpr auto run = plush::testing::runPlushlab;
constexpr auto freshDir = plush::testing::freshDirectory;

}  // namespace

TEST(Segmenter, AToyWithoutLabelsGetsItsNamedPartsAndPatternsWithThem) {
  const fs::path toy = freshDir("segmenter-toy");
  ASSERT_EQ(run("make-toy --seed 6 -q -o " + toy.string()).exitCode, 0);
  const std::string model = (toy / "toy.off").string();
  const CliRun parts = run("parts " + model + " --segmenter learned");
  ASSERT_EQ(parts.exitCode, 0) << parts.output;
  EXPECT_NE(parts.output.find("from the learned segmentation"), std::string::npos) << parts.output;
  for (const char* category : {"(head)", "(body)", "(arm)", "(leg)", "(ear)"})
    EXPECT_NE(parts.output.find(category), std::string::npos) << category << "\n" << parts.output;
  const auto manifest = nlohmann::json::parse(readFile(toy / "toy.json"));
  EXPECT_NE(parts.output.find(std::to_string(manifest["parts"].size()) + " parts"), std::string::npos)
      << "the toy has " << manifest["parts"].size() << " parts\n" << parts.output;

  const fs::path out = freshDir("segmenter-pattern");
  const CliRun pattern = run("pattern " + model + " --segmenter learned -q -o " + out.string());
  ASSERT_EQ(pattern.exitCode, 0) << pattern.output;
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  const auto report = plush::check::checkPattern(json, plush::testing::patternSurface(out, model));
  for (std::size_t i = 0; i < report.violations.size() && i < 10; ++i) ADD_FAILURE() << report.violations[i];

  EXPECT_EQ(run("parts " + model + " --segmenter crystal-ball").exitCode, 2);
}

TEST(Segmenter, ATinyTrainingRunWritesWeightsThatLoad) {
  const fs::path out = freshDir("segmenter-train");
  const CliRun train = run("train-segmenter -q --steps 3 --toys 4 --points 300 -o " + out.string());
  ASSERT_EQ(train.exitCode, 0) << train.output;
  const plush::PointNetSegmenter net = plush::PointNetSegmenter::load((out / "pointnet.pt").string());
  EXPECT_GT(net.parameterCount(), 100000u);
  const auto manifest = nlohmann::json::parse(readFile(out / "training.json"));
  EXPECT_EQ(manifest["training"]["steps"], 3);
  ASSERT_EQ(manifest["curve"].size(), 1u);
  EXPECT_GT(manifest["final_loss"].get<double>(), 0.0);
  EXPECT_EQ(run("train-segmenter -q --steps 0 -o " + out.string()).exitCode, 2);
}

TEST(Segmenter, MakeToyBlendsTheJunctionsIntoAClosedSurface) {
  const fs::path crease = freshDir("segmenter-crease"), smooth = freshDir("segmenter-smooth");
  ASSERT_EQ(run("make-toy --seed 4 -q -o " + crease.string()).exitCode, 0);
  const CliRun made = run("make-toy --seed 4 --blend 0.06 -q -o " + smooth.string());
  ASSERT_EQ(made.exitCode, 0) << made.output;
  EXPECT_NE(readFile(crease / "toy.off"), readFile(smooth / "toy.off"));
  const auto manifest = nlohmann::json::parse(readFile(smooth / "toy.json"));
  EXPECT_DOUBLE_EQ(manifest["blend"].get<double>(), 0.06);
  const CliRun info = run("info " + (smooth / "toy.off").string());
  EXPECT_EQ(info.exitCode, 0) << info.output;  // still one closed, usable surface
  EXPECT_EQ(run("make-toy --seed 4 --blend -1 -q -o " + smooth.string()).exitCode, 2);
}

TEST(Segmenter, AMissingNetworkModuleIsNamedAndOnlyTheLearnedSegmenterNeedsIt) {
  const std::string model = std::string(PLUSH_SAMPLES_DIR) + "/sphere.off";
  const std::string missing = "PLUSH_LEARN_MODULE=/nonexistent/libplushlearn.so ";
  const CliRun learned = plush::testing::runCommand(missing + PLUSHLAB_EXE + " parts " + model + " --segmenter learned");
  EXPECT_EQ(learned.exitCode, 3) << learned.output;
  EXPECT_NE(learned.output.find("/nonexistent/libplushlearn.so"), std::string::npos) << learned.output;
  EXPECT_NE(learned.output.find("PLUSH_LEARN_MODULE"), std::string::npos) << learned.output;
  const CliRun sdf = plush::testing::runCommand(missing + PLUSHLAB_EXE + " parts " + model);
  EXPECT_EQ(sdf.exitCode, 0) << sdf.output;
}
