// cmake --install puts the programs, the point network's module, the seam
// templates and the segmenter's weights under a prefix, and an installed
// plushlab uses the files installed beside it, not the build tree's: each
// installed file, spoilt, is the one named in the error.
#include "CliRun.h"
#include "TestFiles.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

TEST(Install, AnInstalledPlushlabUsesTheFilesInstalledBesideIt) {
  const std::string sphere = std::string(PLUSH_SAMPLES_DIR) + "/sphere.off";
  if (!fs::exists(sphere)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const fs::path prefix = plush::testing::freshDirectory("install");
  const plush::testing::CliRun install = plush::testing::runCommand(
      std::string(CMAKE_COMMAND_PATH) + " --install " + PLUSH_BUILD_DIR + " --prefix " + prefix.string());
  ASSERT_EQ(install.exitCode, 0) << install.output;
  const fs::path program = prefix / "bin" / "plushlab";
  for (const char* file : {"bin/plushlab-workbench", "bin/plushlab-render", "lib/plushlab/libplushlearn.so",
                           "share/plushlab/templates/library.json", "share/plushlab/segmenter/pointnet.pt"})
    EXPECT_TRUE(fs::exists(prefix / file)) << file;

  const std::string learned = program.string() + " parts " + sphere + " --segmenter learned";
  EXPECT_EQ(plush::testing::runCommand(learned).exitCode, 0);
  struct Spoilt {
    const char* file;
    std::string command;
    int exitCode;
  };
  const Spoilt spoilt[] = {
      {"share/plushlab/segmenter/pointnet.pt", learned, 1},
      {"lib/plushlab/libplushlearn.so", learned, 3},
      {"share/plushlab/templates/library.json",
       program.string() + " pattern " + sphere + " --method template -q -o " + (prefix / "out").string(), 1}};
  for (const Spoilt& s : spoilt) {
    std::ofstream(prefix / s.file, std::ios::trunc) << "not what was installed\n";
    const plush::testing::CliRun run = plush::testing::runCommand(s.command);
    EXPECT_EQ(run.exitCode, s.exitCode) << s.file << ": " << run.output;
    EXPECT_NE(run.output.find((prefix / s.file).string()), std::string::npos) << s.file << ": " << run.output;
  }
  fs::remove_all(prefix);
}
