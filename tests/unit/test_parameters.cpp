#include "Parameters.h"
#include "mesh/Errors.h"

#include <gtest/gtest.h>

using namespace plush;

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
  auto message = [](const std::string& text) {
    try {
      parametersFromJson(text, "p.json");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(R"({"alpah": 1})").find("alpah"), std::string::npos);
  EXPECT_NE(message(R"({"alpha": "x"})").find("alpha"), std::string::npos);
  EXPECT_NE(message(R"({"gamma": -1})").find("gamma"), std::string::npos);
  EXPECT_NE(message("not json").find("p.json"), std::string::npos);
}
