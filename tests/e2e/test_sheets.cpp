// The sheets `plushlab pattern` writes for the teddy, read back from the
// files: pattern.svg, pattern.pdf and pattern.dxf show the pieces, seam
// labels and notches that pattern.json lists, at 1:1.
#include "PatternCheck.h"
#include "SharedRun.h"
#include "TestFiles.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using plush::testing::readFile;

double polygonArea(const std::vector<std::array<double, 2>>& p) {
  double area = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    area += 0.5 * (p[k][0] * p[(k + 1) % p.size()][1] - p[k][1] * p[(k + 1) % p.size()][0]);
  return area;
}

class TeddySheets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
    if (!fs::exists(mesh_)) return;
    // One run shared by the tests of a ctest run (each its own process).
    const plush::testing::SharedRun run = plush::testing::sharedPatternRun(mesh_, "");
    out_ = run.dir;
    log_ = run.log;
    ok_ = run.exitCode == 0;
    if (ok_) pattern_ = json::parse(readFile(out_ / "pattern.json"));
  }
  void SetUp() override {
    if (!fs::exists(mesh_)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
    ASSERT_TRUE(ok_) << log_;
  }
  // Per piece id: its notches and seam sides in pattern.json.
  std::map<std::string, int> notchesOf() const {
    std::map<std::string, int> n;
    for (const auto& seam : pattern_["seams"])
      for (const auto& side : seam["sides"]) n[side["piece"]] += static_cast<int>(side["notches"].size());
    return n;
  }
  bool printed(const std::string& id) const {
    for (const auto& p : pattern_["pieces"])
      if (p["id"] == id) return p["mirror_of"].is_null();
    return false;
  }
  static std::string mesh_;
  static fs::path out_;
  static std::string log_;
  static bool ok_;
  static json pattern_;
};
std::string TeddySheets::mesh_;
fs::path TeddySheets::out_;
std::string TeddySheets::log_;
bool TeddySheets::ok_ = false;
json TeddySheets::pattern_;

}  // namespace

TEST_F(TeddySheets, PatternJsonPassesTheCheckerWithNotchesAllowanceAndNesting) {
  const auto report = plush::check::checkPattern(pattern_, plush::testing::patternSurface(out_, mesh_));
  for (const auto& v : report.violations) ADD_FAILURE() << v;
  const json& layout = pattern_["layout"];
  EXPECT_NEAR(layout["size_mm"].get<double>(), 300.0, 1e-6);
  EXPECT_GT(layout["fabric_use"].get<double>(), 0.2);
  EXPECT_LE(layout["fabric_use"].get<double>(), 1.0);
  // Every seam is in the sewing order once; the opening's seam is the last step.
  std::multiset<std::string> sewn;
  for (const auto& step : pattern_["sewing"]["order"]) sewn.insert(step["seam"].get<std::string>());
  EXPECT_EQ(sewn.size(), pattern_["seams"].size());
  for (const auto& seam : pattern_["seams"]) EXPECT_EQ(sewn.count(seam["id"].get<std::string>()), 1u) << seam["id"];
  ASSERT_FALSE(pattern_["sewing"]["opening"].is_null());
  EXPECT_EQ(pattern_["sewing"]["order"].back()["seam"], pattern_["sewing"]["opening"]["seam"]);
}

TEST_F(TeddySheets, SvgHasEveryPieceAtFullSizeWithItsSeamLabelsAndNotches) {
  const std::string svg = readFile(out_ / "pattern.svg");
  // Each group is a layer of its name in Inkscape.
  EXPECT_NE(svg.find("xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\""), std::string::npos);
  for (const char* group : {"cut", "sew", "notches", "grain", "internal", "nap", "labels"})
    EXPECT_NE(svg.find(std::string("<g id=\"") + group + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + group +
                       "\""),
              std::string::npos)
        << group;
  auto groupText = [&](const std::string& id) {
    const std::size_t at = svg.find("<g id=\"" + id + "\"");
    return at == std::string::npos ? std::string() : svg.substr(at, svg.find("</g>", at) - at);
  };
  // Sew polygons: one per piece, the piece's flat area (1 unit = 1 mm).
  std::map<std::string, double> area;
  const std::string sew = groupText("sew");
  const std::regex polygon("<polygon data-piece=\"([^\"]+)\" points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(sew.begin(), sew.end(), polygon); it != std::sregex_iterator(); ++it) {
    std::vector<std::array<double, 2>> p;
    std::istringstream points((*it)[2].str());
    double x, y;
    char comma;
    while (points >> x >> comma >> y) p.push_back({x, y});
    area[(*it)[1].str()] = std::abs(polygonArea(p));
  }
  ASSERT_EQ(area.size(), pattern_["pieces"].size());
  for (const auto& piece : pattern_["pieces"]) {
    std::vector<std::array<double, 2>> outline;
    for (int v : piece["outline"]) outline.push_back({piece["vertices_2d"][v][0], piece["vertices_2d"][v][1]});
    const double expected = polygonArea(outline);
    EXPECT_NEAR(area[piece["id"].get<std::string>()], expected, 1e-3 * expected + 0.05) << piece["id"];
  }
  // Notches: one polyline each; seam labels: one per side.
  std::map<std::string, int> notches;
  const std::string notchGroup = groupText("notches");
  const std::regex line("<polyline data-piece=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(notchGroup.begin(), notchGroup.end(), line); it != std::sregex_iterator(); ++it)
    ++notches[(*it)[1].str()];
  EXPECT_EQ(notches, notchesOf());
  // Nap (the default rotations keep every grain arrow down the fabric): two
  // chevrons on each piece's grain line, pointing as its grain arrow does.
  std::map<std::string, int> chevrons;
  const std::string napGroup = groupText("nap");
  for (auto it = std::sregex_iterator(napGroup.begin(), napGroup.end(), line); it != std::sregex_iterator(); ++it)
    ++chevrons[(*it)[1].str()];
  EXPECT_EQ(chevrons.size(), pattern_["pieces"].size());
  for (const auto& [piece, count] : chevrons) EXPECT_EQ(count, 2) << piece;
  std::multiset<std::string> labels, expected;
  const std::regex seamLabel("<text class=\"seam\"[^>]*>(S[0-9]+)( dart)?</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), seamLabel); it != std::sregex_iterator(); ++it)
    labels.insert((*it)[1].str());
  for (const auto& seam : pattern_["seams"])
    for (std::size_t k = 0; k < seam["sides"].size(); ++k) expected.insert(seam["id"].get<std::string>());
  EXPECT_EQ(labels, expected);
}

TEST_F(TeddySheets, PdfTilesA4AtOneToOneWithTestSquarePiecesLabelsAndNotches) {
  const std::string compressed = readFile(out_ / "pattern.pdf");
  const std::string pdf = plush::testing::withPagesInflated(compressed);
  // The pages are compressed: the teddy's sheets take under half the room.
  EXPECT_LT(compressed.size(), pdf.size() / 2);
  ASSERT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
  // A viewer prints it at actual size, not fitted to the paper.
  EXPECT_NE(pdf.find("/Type /Catalog /Pages 2 0 R /ViewerPreferences << /PrintScaling /None >>"), std::string::npos);
  std::size_t pages = 0;
  for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
    if (pdf.compare(at, 12, "/Type /Pages") != 0) ++pages;
  // An overview, at least two tiles for a 300 mm teddy on A4, the sewing sheet.
  EXPECT_GE(pages, 4u);
  const std::regex count("/Count ([0-9]+)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(pdf, m, count));
  EXPECT_EQ(std::stoul(m[1].str()), pages);
  const std::regex mediaBox("/MediaBox \\[0 0 ([0-9.]+) ([0-9.]+)\\]");
  std::size_t boxes = 0;
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), mediaBox); it != std::sregex_iterator(); ++it, ++boxes) {
    EXPECT_NEAR(std::stod((*it)[1].str()), 595.276, 0.01);
    EXPECT_NEAR(std::stod((*it)[2].str()), 841.89, 0.01);
  }
  EXPECT_EQ(boxes, pages);
  // Page 1: drawn in mm (cm scales by 72 / 25.4), the test square is 50 x 50 of those.
  const std::size_t firstStream = pdf.find("stream\n");
  const std::string page1 = pdf.substr(firstStream, pdf.find("endstream", firstStream) - firstStream);
  EXPECT_NE(page1.find("2.834645669 0 0 2.834645669 0 0 cm"), std::string::npos);
  EXPECT_TRUE(std::regex_search(page1, std::regex("[0-9.]+ [0-9.]+ 50(\\.0+)? 50(\\.0+)? re")));
  EXPECT_NE(page1.find("(50 mm)"), std::string::npos);
  // Every printed piece's name, every seam label on a printed piece, every notch.
  std::set<std::string> seams;
  std::size_t notchCount = 0;
  for (const auto& seam : pattern_["seams"])
    for (const auto& side : seam["sides"])
      if (printed(side["piece"])) seams.insert(seam["id"].get<std::string>()), notchCount += side["notches"].size();
  for (const auto& piece : pattern_["pieces"]) {
    if (!piece["mirror_of"].is_null()) continue;
    EXPECT_NE(pdf.find("(" + piece["id"].get<std::string>() + ") Tj"), std::string::npos) << piece["id"];
  }
  for (const auto& id : seams)
    EXPECT_TRUE(pdf.find("(" + id + ") Tj") != std::string::npos || pdf.find("(" + id + " dart) Tj") != std::string::npos)
        << id;
  std::set<std::string> notches;
  const std::regex notch("% notch (P[0-9]+ [0-9]+)");
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), notch); it != std::sregex_iterator(); ++it)
    notches.insert((*it)[1].str());
  EXPECT_EQ(notches.size(), notchCount);
  // pdfinfo (poppler) reads the file and agrees on the pages.
  // Beside, not in, the shared run's folder, which the tests only read.
  const std::string info = (fs::temp_directory_path() / ("plushlab-pdfinfo-" + std::to_string(getpid()))).string();
  if (std::system(("pdfinfo " + (out_ / "pattern.pdf").string() + " > " + info + " 2>&1").c_str()) == 0) {
    const std::string text = readFile(info);
    EXPECT_NE(text.find("Pages:           " + std::to_string(pages)), std::string::npos) << text;
    EXPECT_NE(text.find("A4"), std::string::npos) << text;
  }
}

TEST_F(TeddySheets, DxfHasAstmLayersAClosedBoundaryPerPieceAndEveryNotch) {
  const std::string dxf = readFile(out_ / "pattern.dxf");
  std::vector<std::pair<int, std::string>> pairs;
  std::istringstream in(dxf);
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) {
    auto trim = [](std::string s) {
      while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
      while (!s.empty() && s.front() == ' ') s.erase(0, 1);
      return s;
    };
    pairs.push_back({std::stoi(trim(code)), trim(value)});
  }
  ASSERT_FALSE(pairs.empty());
  EXPECT_EQ(pairs.back(), (std::pair<int, std::string>{0, "EOF"}));
  std::set<std::string> layers;
  for (std::size_t i = 0; i + 1 < pairs.size(); ++i)
    if (pairs[i] == std::pair<int, std::string>{0, "LAYER"} && pairs[i + 1].first == 2) layers.insert(pairs[i + 1].second);
  for (const char* layer : {"1", "4", "7", "8", "14", "15"}) EXPECT_TRUE(layers.count(layer)) << layer;
  // Per block (piece): closed layer-1 polylines and layer-4 notch lines.
  std::map<std::string, int> boundaries, notchLines;
  std::string block;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i] == std::pair<int, std::string>{0, "BLOCK"}) {
      for (std::size_t k = i + 1; k < pairs.size() && pairs[k].first != 0; ++k)
        if (pairs[k].first == 2) block = pairs[k].second;
    }
    if (pairs[i].first != 0 || (pairs[i].second != "POLYLINE" && pairs[i].second != "LINE")) continue;
    std::string layer;
    int flags = 0;
    for (std::size_t k = i + 1; k < pairs.size() && pairs[k].first != 0; ++k) {
      if (pairs[k].first == 8) layer = pairs[k].second;
      if (pairs[k].first == 70) flags = std::stoi(pairs[k].second);
    }
    if (pairs[i].second == "POLYLINE" && layer == "1" && (flags & 1)) ++boundaries[block];
    if (pairs[i].second == "LINE" && layer == "4") ++notchLines[block];
  }
  std::map<std::string, int> expectedLines;
  for (const auto& [piece, n] : notchesOf()) expectedLines[piece] = 2 * n;  // a V notch is two lines
  EXPECT_EQ(notchLines, expectedLines);
  for (const auto& piece : pattern_["pieces"]) {
    EXPECT_EQ(boundaries[piece["id"].get<std::string>()], 1) << piece["id"];
    EXPECT_NE(dxf.find("Piece Name: " + piece["id"].get<std::string>()), std::string::npos) << piece["id"];
  }
}

// A piece wider than the fabric is the user's setting to change: exit 1, the
// piece and the width named, nothing written. (With part sides the
// triceratops's pieces are all turned to fit 100 mm, the narrowest width.)
TEST(SheetsCli, FabricTooNarrowIsRefusedWithTheWidth) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const fs::path out = fs::temp_directory_path() / ("plushlab-narrow-" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string log = out.string() + ".log";
  const int status = std::system((std::string(PLUSHLAB_EXE) + " pattern " + mesh + " -o " + out.string() +
                                  " -q --no-part-sides --fabric-width 100 > " + log + " 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string text = readFile(log);
  EXPECT_NE(text.find("more than the fabric width of 100 mm"), std::string::npos) << text;
  EXPECT_NE(text.find("--fabric-width"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out / "pattern.json"));
}

// A file named with letters beyond ASCII (issue 41): the sheets print its
// name right (Helvetica's WinAnsi for the page text, UTF-16 for the title),
// as pdftotext and pdfinfo read it back.
TEST(SheetsCli, ANameBeyondAsciiPrintsRightInThePdf) {
  if (std::system("command -v pdftotext >/dev/null && command -v pdfinfo >/dev/null") != 0)
    GTEST_SKIP() << "poppler-utils missing";
  const fs::path dir = fs::temp_directory_path() / ("plushlab-umlaut-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(std::string(PLUSH_TEST_DATA_DIR) + "/cube.off", dir / "B\xc3\xa4r \xe2\x80\x93 \xe6\xa3\xae.off");
  const std::string mesh = (dir / "B\xc3\xa4r \xe2\x80\x93 \xe6\xa3\xae.off").string();
  const fs::path out = dir / "out";
  ASSERT_EQ(std::system(("'" + std::string(PLUSHLAB_EXE) + "' pattern '" + mesh + "' -q -o '" + out.string() + "'").c_str()), 0);
  ASSERT_EQ(std::system(("pdftotext -f 1 -l 1 '" + (out / "pattern.pdf").string() + "' '" + (dir / "page1.txt").string() + "'").c_str()), 0);
  const std::string page = readFile(dir / "page1.txt");
  // The en dash is in WinAnsi; the Chinese letter is not, and prints as '?'.
  EXPECT_NE(page.find("B\xc3\xa4r \xe2\x80\x93 ?.off"), std::string::npos) << page;
  ASSERT_EQ(std::system(("pdfinfo '" + (out / "pattern.pdf").string() + "' > '" + (dir / "info.txt").string() + "'").c_str()), 0);
  const std::string info = readFile(dir / "info.txt");
  EXPECT_NE(info.find("B\xc3\xa4r \xe2\x80\x93 \xe6\xa3\xae.off"), std::string::npos) << info;
}
