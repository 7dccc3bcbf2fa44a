// `plushlab report` on the teddy with a 2 x 2 sweep: report.html refers only
// to images that exist, every image is a non-blank PNG of the asked size, and
// its metrics rows hold the figures of each combination's pattern.json.
#include "TestFiles.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using plush::testing::readFile;

}  // namespace

// Each report draws on an X display of its own (support/with_display.sh):
// renderers of tests run side by side on one server have failed to get a
// GL context.

TEST(Report, TeddySweepHasEveryImageAndTheMetricsOfEachRun) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const fs::path out = fs::temp_directory_path() / ("plushlab-report-" + std::to_string(getpid()));
  fs::remove_all(out);
  const int size = 240;
  const std::string command = std::string(WITH_DISPLAY_SH) + " " + PLUSHLAB_EXE + " report " + mesh + " -o " + out.string() +
                              " -q --sweep alpha=0.3,0.9 --sweep gamma=0.4,0.8 --image-size " + std::to_string(size) +
                              " > " + out.string() + ".log 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(out.string() + ".log");
  const std::string html = readFile(out / "report.html");
  // Every image the report shows exists and is a PNG of the asked size with a picture in it.
  std::set<std::string> images;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1].str());
  EXPECT_EQ(images.size(), 8u + 4u + 1u + 4u + 3u);  // fields, four sides, pattern, contact sheet, plots
  for (const std::string& name : images) {
    ASSERT_TRUE(fs::exists(out / name)) << name;
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName((out / name).string().c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], size) << name;
    EXPECT_EQ(dims[1], size) << name;
    std::set<int> colours;
    int drawn = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
        colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        drawn += p[0] < 240 || p[1] < 240 || p[2] < 240;
      }
    EXPECT_GT(drawn, size * size / 50) << name << " is blank";
    EXPECT_GT(colours.size(), 5u) << name;
  }
  // One metrics row per combination, with the pieces and seam length of its pattern.json.
  const std::regex row("data-run=\"([^\"]*)\" data-pieces=\"([0-9]+)\" data-seam-length=\"([0-9.]+)\"");
  int rows = 0;
  std::set<std::string> seen;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator(); ++it, ++rows) {
    const std::string run = (*it)[1].str();
    seen.insert(run);
    const auto pattern = nlohmann::json::parse(readFile(out / "runs" / run / "pattern.json"));
    EXPECT_EQ(std::stoi((*it)[2].str()), static_cast<int>(pattern["pieces"].size())) << run;
    EXPECT_NEAR(std::stod((*it)[3].str()), pattern["metrics"]["seam_length_mm"].get<double>(), 1e-3) << run;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(seen, (std::set<std::string>{"alpha0.3_gamma0.4", "alpha0.3_gamma0.8", "alpha0.9_gamma0.4", "alpha0.9_gamma0.8"}));
  // report.pdf: the tables (a page and the timings on a second), then the 20
  // pictures six to a page, with a metrics line per combination that reads
  // as its pattern.json.
  const std::string pdf = plush::testing::withPagesInflated(readFile(out / "report.pdf"));
  ASSERT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
  std::smatch count;
  ASSERT_TRUE(std::regex_search(pdf, count, std::regex("/Count ([0-9]+)")));
  const int pages = std::stoi(count[1].str());
  EXPECT_GE(pages, 1 + 4);
  EXPECT_LE(pages, 2 + 4);
  std::size_t pictures = 0;
  for (std::size_t at = pdf.find("/Subtype /Image"); at != std::string::npos; at = pdf.find("/Subtype /Image", at + 1))
    ++pictures;
  EXPECT_EQ(pictures, images.size());
  const std::pair<const char*, const char*> runs[] = {{"alpha0.3_gamma0.4", "alpha=0.3, gamma=0.4"},
                                                       {"alpha0.3_gamma0.8", "alpha=0.3, gamma=0.8"},
                                                       {"alpha0.9_gamma0.4", "alpha=0.9, gamma=0.4"},
                                                       {"alpha0.9_gamma0.8", "alpha=0.9, gamma=0.8"}};
  for (const auto& [run, label] : runs) {
    const auto pattern = nlohmann::json::parse(readFile(out / "runs" / run / "pattern.json"));
    char expected[160];
    std::snprintf(expected, sizeof expected, "(%s: pieces %zu, seam length %.1f mm", label, pattern["pieces"].size(),
                  pattern["metrics"]["seam_length_mm"].get<double>());
    EXPECT_NE(pdf.find(expected), std::string::npos) << expected;
  }
  if (std::system(("pdfinfo " + (out / "report.pdf").string() + " > " + out.string() + ".pdfinfo 2>&1").c_str()) == 0) {
    EXPECT_NE(readFile(out.string() + ".pdfinfo").find("Pages:           " + std::to_string(pages)), std::string::npos);
  }
  // Written beside the output first and moved in whole: no staging folder is left.
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(out.filename().string() + ".partial"), std::string::npos)
        << entry.path();
  EXPECT_NE(html.find("<table id=\"parameters\">"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"timings\">"), std::string::npos);
}

TEST(Report, BadSweepIsABadArgument) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const fs::path out = fs::temp_directory_path() / ("plushlab-report-bad-" + std::to_string(getpid()));
  for (const char* sweep : {"alpha", "alpha=0.3,x", "nosuch=1,2"}) {
    fs::remove_all(out);
    const int status = std::system((std::string(WITH_DISPLAY_SH) + " " + PLUSHLAB_EXE + " report " + mesh + " -o " + out.string() +
                                    " -q --sweep " + sweep + " > /dev/null 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << sweep;
    EXPECT_FALSE(fs::exists(out / "report.html")) << sweep;
  }
}

// report --simulate: the model and the stuffed toy from the front and the
// back beside each other, and the deviation figures, for a coarse toy.
TEST(Report, SimulateShowsTheModelAndTheStuffedToyWithTheirFigures) {
  const fs::path out = fs::temp_directory_path() / ("plushlab-report-stuffed-" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string toy = std::string(PLUSHLAB_EXE) + " make-toy --seed 1 --edge-length 0.1 -q -o " + (out / "toy").string();
  ASSERT_EQ(std::system(toy.c_str()), 0);
  const std::string command = std::string(WITH_DISPLAY_SH) + " " + PLUSHLAB_EXE + " report " + (out / "toy" / "toy.obj").string() + " -o " +
                              (out / "report").string() + " -q --simulate --image-size 160 > " + out.string() +
                              ".log 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(out.string() + ".log");
  const std::string html = readFile(out / "report" / "report.html");
  for (const char* image : {"model_front.png", "model_back.png", "stuffed_front.png", "stuffed_back.png"}) {
    EXPECT_NE(html.find(std::string("<img src=\"") + image + "\""), std::string::npos) << image;
    EXPECT_TRUE(fs::exists(out / "report" / image)) << image;
  }
  const std::smatch figures = [&] {
    std::smatch m;
    std::regex_search(html, m, std::regex("deviation from the model: mean ([0-9.]+) mm"));
    return m;
  }();
  ASSERT_EQ(figures.size(), 2u) << html;
  EXPECT_GT(std::stod(figures[1].str()), 0.0);
  EXPECT_NE(html.find(" settled</li>"), std::string::npos);
}
