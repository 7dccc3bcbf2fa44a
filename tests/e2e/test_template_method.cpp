// `plushlab pattern --method template` on generated toys (watertight, no
// labels: the parts come from the refined segmentation) and on the teddy:
// the pattern passes the same independent check as the appearance method's,
// and its seams include the templates' designs; flattened by the springs,
// both methods' pieces pass too.
#include "PatternCheck.h"
#include "TestFiles.h"
#include "mesh/MeshWriter.h"
#include "parts/MakeToy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using plush::testing::readFile;

namespace {

int runPlushlab(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string(PLUSHLAB_EXE) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

struct Figures {
  plush::check::PatternReport report;
  int templateSeams = 0;
  double meanDeformation = 0.0, maxDeformation = 0.0;
};

Figures patternWith(const std::string& mesh, const fs::path& out, const std::string& options) {
  fs::remove_all(out);
  Figures f;
  const int code = runPlushlab("pattern " + mesh + " -o " + out.string() + " -q --no-timings " + options,
                               out.string() + ".log");
  EXPECT_EQ(code, 0) << options << ": " << readFile(out.string() + ".log");
  if (code != 0) return f;
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  f.report = plush::check::checkPattern(json, plush::testing::patternSurface(out, mesh));
  for (std::size_t i = 0; i < f.report.violations.size() && i < 10; ++i)
    ADD_FAILURE() << options << ": " << f.report.violations[i];
  for (const auto& seam : json["seams"]) f.templateSeams += seam["type"] == "template";
  f.meanDeformation = json["metrics"].value("mean_deformation_rate", -1.0);
  f.maxDeformation = json["metrics"].value("max_deformation_rate", -1.0);
  return f;
}

class TemplateMethod : public ::testing::TestWithParam<const char*> {};

std::string modelFor(const std::string& name, const fs::path& dir) {
  if (name == "bear") return std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  const std::string mesh = (dir / "toy.off").string();
  std::ofstream(mesh) << plush::offText(plush::makeToy(std::stoi(name.substr(3))).united);
  return mesh;
}

}  // namespace

TEST_P(TemplateMethod, PassesTheSameCheckAsTheAppearanceMethod) {
  const std::string name = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("plushlab-template-" + name);
  fs::create_directories(dir);
  const std::string mesh = modelFor(name, dir);
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const Figures byTemplate = patternWith(mesh, dir / "template", "--method template");
  // The same pieces flattened by the mass-spring model: the same check.
  const Figures byTemplateSprings = patternWith(mesh, dir / "template-springs", "--method template --flattener mass-spring");
  for (const Figures* f : {&byTemplate, &byTemplateSprings}) {
    EXPECT_TRUE(f->report.ok());
    EXPECT_LE(f->report.maxSeamMismatch, 0.005);
  }
  // Same seams: the springs spread the length error, so fewer pieces fail
  // after the joint closing and are cut again; the joins of pieces too
  // narrow to sew may then differ by a mirror pair (toy 1: 42 and 40).
  EXPECT_LE(byTemplateSprings.report.pieces, byTemplate.report.pieces + 2);
  EXPECT_LE(byTemplateSprings.meanDeformation, byTemplate.meanDeformation + 1e-6);
  EXPECT_GE(byTemplate.templateSeams, 3) << "the templates' seams should be in the pattern";
  EXPECT_LE(byTemplate.report.maxAreaChange, 0.05 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(ToysAndTeddy, TemplateMethod,
                         ::testing::Values("toy1", "toy2", "toy5", "bear"));

// The appearance method's pieces flattened by the springs pass the same
// check with less deformation (its LSCM pieces are checked on every sample).
TEST(AppearanceMethod, MassSpringFlatteningPassesTheCheckWithLessDeformation) {
  const fs::path dir = fs::temp_directory_path() / "plushlab-appearance-springs";
  fs::create_directories(dir);
  const std::string mesh = modelFor("toy1", dir);
  const Figures byLscm = patternWith(mesh, dir / "appearance", "");
  const Figures bySprings = patternWith(mesh, dir / "appearance-springs", "--flattener mass-spring");
  for (const Figures* f : {&byLscm, &bySprings}) {
    EXPECT_TRUE(f->report.ok());
    EXPECT_LE(f->report.maxSeamMismatch, 0.005);
  }
  EXPECT_LE(bySprings.meanDeformation, byLscm.meanDeformation + 1e-6);
}

TEST(TemplateMethodCli, BadChoicesAndLibrariesAreRefused) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path dir = fs::temp_directory_path() / "plushlab-template-refusals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Not PART=NAME: a bad argument (2), nothing written.
  EXPECT_EQ(runPlushlab("pattern " + mesh + " -o " + (dir / "a").string() + " --method template --template head",
                        dir / "a.log"),
            2);
  EXPECT_FALSE(fs::exists(dir / "a"));
  // A template the library does not have: a bad argument (2), named in the
  // message; so is a choice for another method (issue 39, item 8).
  EXPECT_EQ(runPlushlab("pattern " + mesh + " -o " + (dir / "b").string() + " --template 0=head_gusset", dir / "b.log"), 2);
  EXPECT_NE(readFile(dir / "b.log").find("picks templates for --method template"), std::string::npos)
      << readFile(dir / "b.log");
  EXPECT_EQ(runPlushlab("pattern " + mesh + " -o " + (dir / "b").string() + " --method template --template 0=nothing",
                        dir / "b.log"),
            2);
  EXPECT_NE(readFile(dir / "b.log").find("nothing"), std::string::npos) << readFile(dir / "b.log");
  EXPECT_FALSE(fs::exists(dir / "b"));
  // A directory that is not a library: bad input (1), naming library.json.
  fs::create_directories(dir / "empty");
  EXPECT_EQ(runPlushlab("pattern " + mesh + " -o " + (dir / "c").string() + " --method template --templates " +
                            (dir / "empty").string(),
                        dir / "c.log"),
            1);
  EXPECT_NE(readFile(dir / "c.log").find("library.json"), std::string::npos) << readFile(dir / "c.log");
}
