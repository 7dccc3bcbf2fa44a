// plushlab pattern --wrap on the faults models come with (issue 40): a toy's
// overlapping closed parts and variants of them with a hole, duplicated
// faces, a non-manifold vertex, a flipped part, zero-area faces and a piece
// floating apart. Each is wrapped into one closed surface, patterned, and
// the pattern passes check_pattern against the surface it names.
#include "CliRun.h"
#include "PatternCheck.h"
#include "TestFiles.h"
#include "mesh/MeshCheck.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshWriter.h"
#include "mesh/Primitives.h"
#include "parts/MakeToy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using plush::testing::readFile;

using plush::testing::CliRun;

constexpr auto run = plush::testing::runPlushlab;

fs::path freshDir(const std::string& name) {
  const fs::path dir = plush::testing::freshDirectory("wrap-" + name);
  fs::create_directories(dir);
  return dir;
}

// Toy 3's closed parts in one soup, each face labelled with its part.
plush::TriMesh toyParts() {
  const plush::Toy toy = plush::makeToy(3);
  plush::TriMesh soup;
  for (std::size_t part = 0; part < toy.components.size(); ++part) {
    const plush::TriMesh& c = toy.components[part];
    const int offset = soup.numVertices();
    soup.positions.insert(soup.positions.end(), c.positions.begin(), c.positions.end());
    for (auto t : c.triangles) {
      for (int& v : t) v += offset;
      soup.triangles.push_back(t);
      soup.faceLabel.push_back(static_cast<int>(part));
    }
  }
  return soup;
}

int topVertex(const plush::TriMesh& mesh) {
  int top = 0;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (mesh.positions[v].y() > mesh.positions[top].y()) top = v;
  return top;
}

// The soup with one fault a downloaded model may have.
plush::TriMesh withFault(const std::string& fault) {
  plush::TriMesh soup = toyParts();
  const int top = topVertex(soup);
  const Eigen::Vector3d tip = soup.positions[top];
  if (fault == "hole") {  // the faces within 0.06 of the top vertex (an ear's tip) removed
    plush::TriMesh open = soup;
    open.triangles.clear();
    open.faceLabel.clear();
    for (int f = 0; f < soup.numTriangles(); ++f)
      if ((plush::triangleCentroid(soup, f) - tip).norm() > 0.06) {
        open.triangles.push_back(soup.triangles[f]);
        open.faceLabel.push_back(soup.faceLabel[f]);
      }
    return open;
  }
  if (fault == "duplicated") {
    for (int f = 0; f < 200; ++f) soup.triangles.push_back(soup.triangles[f]), soup.faceLabel.push_back(soup.faceLabel[f]);
  } else if (fault == "non-manifold-vertex") {  // a small tetrahedron touching the top vertex only
    const int n = soup.numVertices();
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.03, 0.05, 0), Eigen::Vector3d(-0.03, 0.05, 0.02),
                                     Eigen::Vector3d(0, 0.05, -0.03)})
      soup.positions.push_back(tip + d);
    for (const std::array<int, 3>& t : std::initializer_list<std::array<int, 3>>{
             {top, n, n + 1}, {top, n + 1, n + 2}, {top, n + 2, n}, {n, n + 2, n + 1}})
      soup.triangles.push_back(t), soup.faceLabel.push_back(0);
  } else if (fault == "flipped-part") {
    for (int f = 0; f < soup.numTriangles(); ++f)
      if (soup.faceLabel[f] == 1) std::swap(soup.triangles[f][1], soup.triangles[f][2]);
  } else if (fault == "zero-area") {
    for (int f = 0; f < 50; ++f) {
      const auto& t = soup.triangles[f];
      soup.triangles.push_back({t[0], t[0], t[1]});
      soup.faceLabel.push_back(soup.faceLabel[f]);
    }
  } else if (fault == "floating-piece") {
    const plush::TriMesh bead = plush::icosphere(2, 0.08);
    const int n = soup.numVertices();
    for (const auto& p : bead.positions) soup.positions.push_back(p + Eigen::Vector3d(2.0, 0, 0));
    for (auto t : bead.triangles) {
      for (int& v : t) v += n;
      soup.triangles.push_back(t);
      soup.faceLabel.push_back(0);
    }
  }
  return soup;
}

class WrappedFault : public ::testing::TestWithParam<std::string> {};

TEST_P(WrappedFault, PatternsAndPassesTheCheckAgainstTheSurfaceItNames) {
  const std::string fault = GetParam();
  const plush::TriMesh soup = withFault(fault);
  const fs::path dir = freshDir(fault);
  std::vector<std::string> names;
  for (int k = 0; k < 12; ++k) names.push_back("part" + std::to_string(k));
  const fs::path mesh = dir / "toy.obj";
  std::ofstream(mesh) << plush::objText(soup, soup.faceLabel, names, names);
  if (fault != "parts" && fault != "flipped-part") {  // (those two are unioned as they are)
    // As it is, the check refuses it and sends the user to --wrap.
    const CliRun refused = run("pattern " + mesh.string() + " -q -o " + (dir / "refused").string());
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("--wrap"), std::string::npos) << refused.output;
  }
  const fs::path out = dir / "out";
  // The seed's method (no segmentation) keeps the test short; the wrap is what is tried.
  const CliRun r = run("pattern " + mesh.string() + " --wrap -o " + out.string() +
                       (fault == "parts" ? "" : " --method appearance"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("wrapped (alpha"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(out / "wrapped.obj"));
  const auto pattern = nlohmann::json::parse(readFile(out / "pattern.json"));
  const std::string surface = pattern["source"]["mesh"];
  EXPECT_TRUE(surface == "wrapped.obj" || surface == "symmetric.obj") << surface;
  const auto report = plush::check::checkPattern(pattern, (out / surface).string());
  for (std::size_t i = 0; i < report.violations.size() && i < 10; ++i) ADD_FAILURE() << report.violations[i];
  const auto& wrap = pattern["source"]["wrap"];
  EXPECT_LT(wrap["mean_deviation"].get<double>(), 0.01);
  EXPECT_LT(wrap["largest_deviation"].get<double>(), 0.01);
  EXPECT_EQ(wrap["pieces_left_out"].get<int>(), fault == "floating-piece" ? 1 : 0);
  EXPECT_EQ(wrap["holes_closed"].get<int>(), fault == "hole" ? 1 : 0);
  // wrapped.obj is one closed surface, and every part is on it by its label.
  const plush::TriMesh wrapped = plush::readMesh((out / "wrapped.obj").string());
  const plush::MeshCheckReport check = plush::checkMesh(wrapped, "wrapped.obj", {false, false});
  EXPECT_FALSE(check.hasFatal()) << check.refusal();
  EXPECT_EQ(check.components, 1);
  const std::set<int> labels(wrapped.faceLabel.begin(), wrapped.faceLabel.end());
  EXPECT_EQ(labels.size(), plush::makeToy(3).components.size());
}

INSTANTIATE_TEST_SUITE_P(Toy3, WrappedFault,
                         ::testing::Values("parts", "hole", "duplicated", "non-manifold-vertex", "flipped-part",
                                           "zero-area", "floating-piece"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(Wrap, OnlyWhatHasNoSurfaceIsRefused) {
  const fs::path dir = freshDir("refused");
  std::ofstream(dir / "lines.obj") << "v 0 0 0\nv 1 0 0\nv 2 0 0\nl 1 2 3\nf 1 2 3\n";
  std::ofstream(dir / "nan.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 2 3\n";
  for (const char* name : {"lines.obj", "nan.off"}) {
    SCOPED_TRACE(name);
    const CliRun r = run(std::string("pattern ") + (dir / name).string() + " --wrap -q -o " + (dir / "out").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "pattern.json"));
  }
}

TEST(Wrap, InfoSaysHowTheWrapWouldGo) {
  const fs::path dir = freshDir("info");
  const plush::TriMesh soup = withFault("non-manifold-vertex");
  std::ofstream(dir / "toy.off") << plush::offText(soup);
  const CliRun plain = run("info " + (dir / "toy.off").string());
  EXPECT_EQ(plain.exitCode, 1) << plain.output;
  EXPECT_NE(plain.output.find("run again with --wrap"), std::string::npos) << plain.output;
  const CliRun wrapped = run("info --wrap " + (dir / "toy.off").string());
  EXPECT_EQ(wrapped.exitCode, 0) << wrapped.output;
  EXPECT_NE(wrapped.output.find("wrap: wrapped (alpha 1.00 %"), std::string::npos) << wrapped.output;
  EXPECT_NE(wrapped.output.find("verdict: usable"), std::string::npos) << wrapped.output;
}

}  // namespace
