#include "Parameters.h"
#include "mesh/Errors.h"

#include <gtest/gtest.h>

using namespace plush;

namespace {
// The message parametersFromJson refuses `text` with, or "" when it takes it.
std::string refusal(const std::string& text) {
  try {
    parametersFromJson(text, "p.json");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Parameters, DefaultsAreTheSeeds) {
  const Parameters p;
  EXPECT_DOUBLE_EQ(p.alpha, 0.3);
  EXPECT_DOUBLE_EQ(p.beta, 0.3);
  EXPECT_DOUBLE_EQ(p.gamma, 0.8);
}

TEST(Parameters, JsonRoundTrip) {
  Parameters p;
  p.alpha = 0.7;
  p.fillHoles = true;
  p.maxExtremePoints = 12;
  const Parameters q = parametersFromJson(parametersToJson(p), "p.json");
  EXPECT_DOUBLE_EQ(q.alpha, 0.7);
  EXPECT_TRUE(q.fillHoles);
  EXPECT_EQ(q.maxExtremePoints, 12);
  EXPECT_DOUBLE_EQ(q.gamma, 0.8);
}

TEST(Parameters, PartialFileKeepsOtherDefaults) {
  const Parameters q = parametersFromJson(R"({"beta": 1.5})", "p.json");
  EXPECT_DOUBLE_EQ(q.beta, 1.5);
  EXPECT_DOUBLE_EQ(q.alpha, 0.3);
}

TEST(Parameters, BadFilesAreRefusedWithTheKey) {
  EXPECT_NE(refusal(R"({"alpah": 1})").find("alpah"), std::string::npos);
  EXPECT_NE(refusal(R"({"alpha": "x"})").find("alpha"), std::string::npos);
  EXPECT_NE(refusal(R"({"gamma": -1})").find("gamma"), std::string::npos);
  EXPECT_NE(refusal("not json").find("p.json"), std::string::npos);
}

TEST(Parameters, SeamEditsRoundTripAndBadOnesAreRefused) {
  Parameters p;
  p.seamEdits = {{SeamEdit::Action::Restore, {0.1, -0.2, 0.3}}, {SeamEdit::Action::Lock, {0.0, 0.5, 0.0}}};
  const Parameters q = parametersFromJson(parametersToJson(p), "project.json");
  EXPECT_EQ(q.seamEdits, p.seamEdits);
  EXPECT_EQ(parametersToJson(Parameters{}).find("seam_edits"), std::string::npos);
  EXPECT_NE(refusal(R"({"seam_edits": [{"action": "cut", "point": [0, 0, 0]}]})").find("seam_edits[0]"), std::string::npos);
  EXPECT_NE(refusal(R"({"seam_edits": [{"action": "lock", "point": [0, 0]}]})").find("point"), std::string::npos);
  EXPECT_NE(refusal(R"({"seam_edits": {"action": "lock"}})").find("array"), std::string::npos);
  EXPECT_NE(refusal(R"({"seam_edits": [{"action": "lock", "point": [0, 0, 0], "pont": 1}]})").find("pont"),
            std::string::npos);
}

TEST(Parameters, SheetSettingsRoundTripAndAreChecked) {
  Parameters p;
  p.upAxis = "+z";
  p.grainAxis = "-x";
  p.paper = Paper::Letter;
  p.rotations = NestRotations::Free;
  p.heightMm = 250;
  const Parameters q = parametersFromJson(parametersToJson(p), "p.json");
  EXPECT_EQ(q.upAxis, "+z");
  EXPECT_EQ(q.grainAxis, "-x");
  EXPECT_EQ(q.paper, Paper::Letter);
  EXPECT_EQ(q.rotations, NestRotations::Free);
  EXPECT_DOUBLE_EQ(q.heightMm, 250);
  EXPECT_EQ(axisDirection("-y", "up"), (std::array<double, 3>{0, -1, 0}));
  EXPECT_EQ(axisDirection("z", "up"), (std::array<double, 3>{0, 0, 1}));
  auto refused = [](const std::string& text, const std::string& words) {
    return refusal(text).find(words) != std::string::npos;
  };
  EXPECT_TRUE(refused(R"({"paper": "A5"})", "paper must be"));
  EXPECT_TRUE(refused(R"({"up_axis": "up"})", "up_axis must be one of +x"));
  EXPECT_TRUE(refused(R"({"rotations": 90})", "\"rotations\" has the wrong type"));
  EXPECT_TRUE(refused(R"({"height_mm": 5})", "height_mm must be 0 or in [10, 10000]"));
}

TEST(Parameters, CentreSeamsAreBilateralByDefaultAndReadOldSwitches) {
  EXPECT_EQ(Parameters{}.centreSeams, CentreSeamMode::Bilateral);
  // Files written when centre_seams was a switch still read.
  EXPECT_EQ(parametersFromJson(R"({"centre_seams": true})", "p.json").centreSeams, CentreSeamMode::AnyPlane);
  EXPECT_EQ(parametersFromJson(R"({"centre_seams": false})", "p.json").centreSeams, CentreSeamMode::Off);
  Parameters p;
  p.centreSeams = CentreSeamMode::Off;
  EXPECT_EQ(parametersFromJson(parametersToJson(p), "p.json").centreSeams, CentreSeamMode::Off);
  EXPECT_NE(refusal(R"({"centre_seams": "both"})").find("centre_seams must be"), std::string::npos);
  EXPECT_NE(refusal(R"({"centre_seams": 1})").find("centre_seams"), std::string::npos);
}
