// `plushlab pattern` end to end: every pattern.json is verified from the
// JSON and the input mesh alone by the independent checker (PatternCheck.h).
#include "PatternCheck.h"
#include "SeamLines.h"
#include "Shapes.h"
#include "SharedRun.h"
#include "TestFiles.h"
#include "fields/MirrorPlane.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"
#include "mesh/MeshWriter.h"
#include "mesh/Normalize.h"
#include "parts/MakeToy.h"

#include <gtest/gtest.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <nlohmann/json.hpp>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// The CLI's messages go to OUT.log; `quiet` = false keeps its summary there.
int runPattern(const std::string& mesh, const fs::path& out, const std::string& extra = "", bool quiet = true) {
  fs::remove_all(out);
  const std::string command = std::string(PLUSHLAB_EXE) + " pattern " + mesh + " -o " + out.string() +
                              (quiet ? " -q" : "") + " --no-timings " + extra + " > " + (out.string() + ".log") +
                              " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

using plush::testing::readFile;

void writeOff(const plush::TriMesh& m, const fs::path& p) { std::ofstream(p) << plush::offText(m); }

// A pattern run and its check: the checker's report, and the recut rounds
// from the CLI's summary (-1: not printed).
struct CheckedRun {
  plush::check::PatternReport report;
  int recutRounds = -1;
};

// Runs the CLI on `mesh` with `options` and checks the pattern.
CheckedRun patternAndCheck(const std::string& mesh, const std::string& name, const std::string& options = "") {
  CheckedRun run;
  const plush::testing::SharedRun shared = plush::testing::sharedPatternRun(mesh, options);
  const fs::path& out = shared.dir;
  const std::string& log = shared.log;
  EXPECT_EQ(shared.exitCode, 0) << name << ": " << log;
  if (shared.exitCode != 0) return run;
  std::smatch rounds;
  if (std::regex_search(log, rounds, std::regex("([0-9]+) recut rounds"))) run.recutRounds = std::stoi(rounds[1]);
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  // A symmetric (or filled, or unioned) model's pattern refers to the
  // surface written beside it.
  const fs::path beside = out / json["source"]["mesh"].get<std::string>();
  const std::string surface = fs::exists(beside) ? beside.string() : mesh;
  const plush::check::PatternReport& r = run.report = plush::check::checkPattern(json, surface);
  for (std::size_t i = 0; i < r.violations.size() && i < 10; ++i) ADD_FAILURE() << name << ": " << r.violations[i];
  return run;
}

class SamplePattern : public ::testing::TestWithParam<const char*> {};

// The reader of a .vtp file, updated (its output lives as long as it does).
vtkSmartPointer<vtkXMLPolyDataReader> readPolyData(const fs::path& file) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(file.string().c_str());
  reader->Update();
  return reader;
}

}  // namespace

TEST_P(SamplePattern, PassesTheIndependentCheck) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/" + GetParam() + ".off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing: run ./run.sh samples";
  const auto r = patternAndCheck(mesh, GetParam()).report;
  EXPECT_TRUE(r.ok());
  EXPECT_LE(r.maxAreaChange, 0.05 + 1e-9);
  EXPECT_LE(r.maxSeamMismatch, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Meshes, SamplePattern,
                         ::testing::Values("triceratops", "bear", "cow", "blobby", "hand"));

TEST(ShapePattern, CapsuleSphereCubeTorus) {
  const fs::path dir = fs::temp_directory_path() / "plushlab-shapes";
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, plush::TriMesh>> shapes = {
      {"capsule", plush::shapes::capsule(1.2, 0.4, 0.06)},
      {"sphere", plush::shapes::icosphere(4)},
      {"cube", plush::shapes::starShaped(
                   [](const Eigen::Vector3d& p) { return p.cwiseAbs().maxCoeff() - 1.0; }, 2.0, 0.1, 5)},
      {"torus", plush::shapes::torus(2.0, 0.7, 60, 24)}};
  for (const auto& [name, mesh] : shapes) {
    const fs::path file = dir / (name + ".off");
    writeOff(mesh, file);
    const auto r = patternAndCheck(file.string(), name).report;
    EXPECT_TRUE(r.ok()) << name;
    // By the seed's method a capsule is a tube and its two caps, at most.
    if (name == "capsule") {
      EXPECT_LE(patternAndCheck(file.string(), name, "--method appearance").report.pieces, 3);
    }
  }
}

TEST(PatternDeterminism, SameInputSameBytes) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  // Different output paths change the program's heap history, which once
  // changed CGAL's skeleton (see DeterministicArena).
  const fs::path a = fs::temp_directory_path() / "plushlab-det-a";
  const fs::path b = fs::temp_directory_path() / "plushlab-det-b-with-a-much-longer-output-directory-name";
  ASSERT_EQ(runPattern(mesh, a), 0);
  ASSERT_EQ(runPattern(mesh, b), 0);
  EXPECT_EQ(readFile(a / "pattern.json"), readFile(b / "pattern.json"));
}

// With the part boundaries alone, a sliver of the triceratops (a corner near
// 180 degrees, 2e-5 mm^2) once came out clockwise in the JSON: its flat
// corners were rounded to a micrometre.
TEST(SegmentationPattern, TriceratopsWithPartBoundariesPassesTheCheck) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  for (const std::string options : {"--segmentation", "--segmentation --no-structural-seams"}) {
    const fs::path out = fs::temp_directory_path() / "plushlab-pattern-segmentation";
    ASSERT_EQ(runPattern(mesh, out, options), 0) << options << ": " << readFile(out.string() + ".log");
    const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
    const auto r = plush::check::checkPattern(json, plush::testing::patternSurface(out, mesh));
    for (const auto& v : r.violations) ADD_FAILURE() << options << ": " << v;
    EXPECT_TRUE(json["parameters"].is_object());
  }
}

// Smoothing: on the teddy, the seams pulled taut on the surface are shorter
// than the edge paths they came from, the pattern cut along them passes the
// same check, and pieces.vtp / the JSON say how much zig-zag was taken out.
TEST(SmoothSeams, TeddySeamsAreShorterAndTheRefinedPatternPasses) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path smooth = fs::temp_directory_path() / "plushlab-smooth-on";
  const fs::path edges = fs::temp_directory_path() / "plushlab-smooth-off";
  ASSERT_EQ(runPattern(mesh, smooth), 0) << readFile(smooth.string() + ".log");
  ASSERT_EQ(runPattern(mesh, edges, "--no-smooth-seams"), 0) << readFile(edges.string() + ".log");
  const auto on = nlohmann::json::parse(readFile(smooth / "pattern.json"));
  const auto off = nlohmann::json::parse(readFile(edges / "pattern.json"));
  const auto checkOn = plush::check::checkPattern(on, plush::testing::patternSurface(smooth, mesh));
  const auto checkOff = plush::check::checkPattern(off, plush::testing::patternSurface(edges, mesh));
  EXPECT_TRUE(checkOn.ok()) << (checkOn.violations.empty() ? "" : checkOn.violations.front());
  EXPECT_TRUE(checkOff.ok()) << (checkOff.violations.empty() ? "" : checkOff.violations.front());
  // Straightened seams cross faces: some vertices are new (vertex_source -1).
  int added = 0;
  for (const auto& piece : on["pieces"])
    for (int s : piece["vertex_source"]) added += s < 0 ? 1 : 0;
  EXPECT_GT(added, 100);
  for (const auto& piece : off["pieces"])
    for (int s : piece["vertex_source"]) EXPECT_GE(s, 0);
  const double candidateZigZag = on["metrics"]["candidate_zigzag_ratio"];
  EXPECT_GT(candidateZigZag, 1.02);  // shortest edge paths zig-zag
  // The seams shipped zig-zag less when smoothed than when left on the edges.
  EXPECT_LT(on["metrics"]["seam_zigzag_ratio"].get<double>(), off["metrics"]["seam_zigzag_ratio"].get<double>());
  // And they are nearly taut: a piece the taut seams push over the bounds
  // gets them pulled taut between anchors, not put back on the edges (the
  // staircases across the teddy's belly and back shipped at 1.061 so).
  EXPECT_LT(on["metrics"]["seam_zigzag_ratio"].get<double>(), 1.02);
  const double perAreaOn = checkOn.seamLengthMm / std::sqrt(checkOn.surfaceAreaMm2);
  const double perAreaOff = checkOff.seamLengthMm / std::sqrt(checkOff.surfaceAreaMm2);
  EXPECT_LT(perAreaOn, perAreaOff);
}

// Texture seams are hard constraints: a sphere in two materials (OBJ
// usemtl) is cut along the material boundary, and no piece mixes them.
TEST(TexturePattern, MaterialBoundaryIsASeamAndNoPieceMixesMaterials) {
  const plush::TriMesh sphere = plush::shapes::icosphere(4);
  const fs::path file = fs::temp_directory_path() / "plushlab-two-materials.obj";
  std::vector<int> label;  // per face, in file order
  {
    std::ofstream out(file);
    out.precision(17);
    for (const auto& v : sphere.positions) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (int material = 0; material < 2; ++material) {
      out << "usemtl " << (material == 0 ? "top" : "bottom") << "\n";
      for (const auto& t : sphere.triangles) {
        const double z = sphere.positions[t[0]].z() + sphere.positions[t[1]].z() + sphere.positions[t[2]].z();
        if ((z > 0.15) != (material == 0)) continue;  // off the equator, so the boundary zig-zags
        out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
        label.push_back(material);
      }
    }
  }
  const fs::path out = fs::temp_directory_path() / "plushlab-two-materials";
  ASSERT_EQ(runPattern(file.string(), out), 0) << readFile(out.string() + ".log");
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  const auto r = plush::check::checkPattern(json, plush::testing::patternSurface(out, file.string()));
  for (const auto& v : r.violations) ADD_FAILURE() << v;
  for (const auto& piece : json["pieces"]) {
    std::set<int> materials;
    for (int f : piece["triangle_faces"]) materials.insert(label.at(f));
    EXPECT_EQ(materials.size(), 1u) << piece["id"] << " mixes the two materials";
  }
  bool texture = false;
  for (const auto& seam : json["seams"]) texture |= seam["type"] == "texture";
  EXPECT_TRUE(texture);
}

// --keep-part-boundaries: the segmentation's part boundaries stay seams, so
// the teddy's parts come out as pieces of their own (more pieces than when
// the boundaries may go), and the pattern still passes.
TEST(SegmentationPattern, KeptPartBoundariesStaySeams) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path kept = fs::temp_directory_path() / "plushlab-parts-kept";
  const fs::path free = fs::temp_directory_path() / "plushlab-parts-free";
  ASSERT_EQ(runPattern(mesh, kept, "--segmentation --keep-part-boundaries"), 0) << readFile(kept.string() + ".log");
  ASSERT_EQ(runPattern(mesh, free, "--method appearance --segmentation"), 0) << readFile(free.string() + ".log");
  const auto withParts = nlohmann::json::parse(readFile(kept / "pattern.json"));
  const auto without = nlohmann::json::parse(readFile(free / "pattern.json"));
  const auto r = plush::check::checkPattern(withParts, plush::testing::patternSurface(kept, mesh));
  for (const auto& v : r.violations) ADD_FAILURE() << v;
  auto partSeamLength = [](const nlohmann::json& p) {
    double length = 0;
    for (const auto& seam : p["seams"])
      if (seam["type"] == "segmentation") length += seam["length_3d"].get<double>();
    return length;
  };
  EXPECT_GT(partSeamLength(withParts), partSeamLength(without));
  EXPECT_GT(withParts["pieces"].size(), without["pieces"].size());
}

// A generated toy patterned as one surface (toy.off) with its part
// boundaries kept: the pattern passes the check, and the toy's own part
// boundaries, which the pipeline finds again (split at creases, cut) and
// draws as structure lines, are seams almost all along (98 % on toy 8).
TEST(SegmentationPattern, EveryPartBoundaryOfAToyIsASeam) {
  const plush::Toy toy = plush::makeToy(8);
  const fs::path dir = fs::temp_directory_path() / "plushlab-toy8-parts";
  fs::create_directories(dir);
  const fs::path mesh = dir / "toy.off";
  writeOff(toy.united, mesh);
  const fs::path out = dir / "pattern";
  ASSERT_EQ(runPattern(mesh.string(), out, "--segmentation --keep-part-boundaries"), 0) << readFile(out.string() + ".log");
  const auto r = plush::check::checkPattern(nlohmann::json::parse(readFile(out / "pattern.json")),
                                            plush::testing::patternSurface(out, mesh.string()));
  for (const auto& v : r.violations) ADD_FAILURE() << v;
  // The part-boundary seams, in the frame of seams.vtp (the prepared mesh: centred, unit diagonal).
  const auto reader = readPolyData(out / "seams.vtp");
  vtkPolyData* seams = reader->GetOutput();
  vtkDataArray* kind = seams->GetCellData()->GetArray("SeamType");
  ASSERT_TRUE(kind);
  std::vector<std::array<Eigen::Vector3d, 2>> partSeams;
  for (vtkIdType c = 0; c < seams->GetNumberOfCells(); ++c) {
    if (!(static_cast<int>(kind->GetComponent(c, 0)) & 2)) continue;
    vtkIdList* ids = seams->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
      std::array<Eigen::Vector3d, 2> segment;
      for (int j = 0; j < 2; ++j) seams->GetPoint(ids->GetId(k + j), segment[j].data());
      partSeams.push_back(segment);
    }
  }
  ASSERT_FALSE(partSeams.empty());
  plush::TriMesh frame = toy.united;
  plush::normalizeToUnitDiagonal(frame);
  const plush::MeshTopology topo = plush::buildTopology(frame);
  double boundary = 0, nearSeam = 0;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (toy.facePart[faces[0]] == toy.facePart[faces[1]]) continue;
    const Eigen::Vector3d a = frame.positions[topo.edges[e][0]], b = frame.positions[topo.edges[e][1]];
    const Eigen::Vector3d mid = 0.5 * (a + b);
    double nearest = 1e9;
    for (const auto& [p, q] : partSeams) {
      const Eigen::Vector3d d = q - p;
      const double t = std::clamp((mid - p).dot(d) / std::max(d.squaredNorm(), 1e-30), 0.0, 1.0);
      nearest = std::min(nearest, (p + t * d - mid).norm());
    }
    boundary += (b - a).norm();
    if (nearest < 0.02) nearSeam += (b - a).norm();  // 2 % of the diagonal: 6 mm on a 300 mm toy
  }
  EXPECT_GT(nearSeam, 0.9 * boundary);
}

// The pieces of `json` (patterned from `mesh`) that lie on either side of
// the mesh's mirror plane, and the most of a piece's area on its other side
// (a fraction of the piece's).
struct SidesOfThePlane {
  std::array<int, 2> pieces{0, 0};
  double mostAcross = 0;
};
SidesOfThePlane piecesBySide(const nlohmann::json& json, const std::string& mesh) {
  SidesOfThePlane sides;
  const auto plane = plush::findMirrorPlane(plush::readMesh(mesh));
  EXPECT_TRUE(plane.has_value());
  if (!plane) return sides;
  const double mmPerUnit = json["source"]["mm_per_unit"];
  for (const auto& piece : json["pieces"]) {
    std::array<double, 2> area{0, 0};
    const auto& v = piece["vertices_3d"];
    for (const auto& t : piece["triangles"]) {
      Eigen::Vector3d p[3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) p[k][c] = v[t[k].get<int>()][c].get<double>() / mmPerUnit;
      area[plane->signedDistance((p[0] + p[1] + p[2]) / 3.0) > 0] += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    }
    const int side = area[1] > area[0];
    sides.mostAcross = std::max(sides.mostAcross, area[1 - side] / (area[0] + area[1]));
    ++sides.pieces[side];
  }
  return sides;
}

// Seam edits from a workbench project: the CLI applies them, says which did
// not stand, writes them into pattern.json, and the pattern passes the check.
TEST(EditedPattern, ProjectSeamEditsApplyAndThePatternPassesTheCheck) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/triceratops.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path plain = fs::temp_directory_path() / "plushlab-edit-plain";
  ASSERT_EQ(runPattern(mesh, plain), 0) << readFile(plain.string() + ".log");
  auto candidates = readPolyData(plain / "seam_candidates.vtp"), seams = readPolyData(plain / "seams.vtp");
  const auto restore = plush::testing::removedCandidatePoint(candidates->GetOutput(), seams->GetOutput());
  nlohmann::json project = {
      {"mesh", mesh},
      {"parameters",
       {{"seam_edits",
         {{{"action", "restore"}, {"point", restore}},
          {{"action", "lock"}, {"point", plush::testing::seamPointFarFrom(seams->GetOutput(), restore)}},
          {{"action", "remove"}, {"point", {9.0, 9.0, 9.0}}}}}}}};
  const fs::path projectFile = fs::temp_directory_path() / "plushlab-edit.project.json";
  std::ofstream(projectFile) << project.dump(2);
  const fs::path out = fs::temp_directory_path() / "plushlab-edit";
  ASSERT_EQ(runPattern(mesh, out, "--params " + projectFile.string()), 0) << readFile(out.string() + ".log");
  const std::string log = readFile(out.string() + ".log");
  EXPECT_NE(log.find("warning: seam edit not applied: no seam near (9.000, 9.000, 9.000)"), std::string::npos) << log;
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  ASSERT_EQ(json["seam_edits"].size(), 3u);
  EXPECT_TRUE(json["seam_edits"][0]["applied"].get<bool>()) << json["seam_edits"][0];
  EXPECT_TRUE(json["seam_edits"][1]["applied"].get<bool>()) << json["seam_edits"][1];
  EXPECT_FALSE(json["seam_edits"][2]["applied"].get<bool>());
  const auto before = nlohmann::json::parse(readFile(plain / "pattern.json"));
  EXPECT_GT(json["metrics"]["seam_length_mm"].get<double>(), before["metrics"]["seam_length_mm"].get<double>());
  const plush::check::PatternReport r = plush::check::checkPattern(json, plush::testing::patternSurface(out, mesh));
  for (std::size_t i = 0; i < r.violations.size() && i < 10; ++i) ADD_FAILURE() << r.violations[i];
  EXPECT_TRUE(r.ok());
  // A bad edit is bad input: exit 1, the file and the entry named, nothing written.
  std::ofstream(projectFile) << R"({"mesh": "m.off", "parameters": {"seam_edits": [{"action": "cut", "point": [0, 0, 0]}]}})";
  const fs::path bad = fs::temp_directory_path() / "plushlab-edit-bad";
  EXPECT_EQ(runPattern(mesh, bad, "--params " + projectFile.string()), 1);
  EXPECT_NE(readFile(bad.string() + ".log").find("seam_edits[0]"), std::string::npos) << readFile(bad.string() + ".log");
  EXPECT_FALSE(fs::exists(bad / "pattern.json"));
}

// A piece the removal passed on its own lengths can come out of the joint
// closing just over h. The closing first gives such a piece stiffer seam
// edges; before, the pinion's pieces were cut again instead, in 4 rounds
// (15 pieces, seam length / sqrt(area) 15.25; now 13 and 14.33). Without
// part sides, which give the pinion 16 pieces and no closing over h.
TEST(RecutPattern, PinionPiecesPushedOverHByTheClosingAreStiffenedNotCut) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/pinion.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const CheckedRun run = patternAndCheck(mesh, "pinion", "--no-part-sides");
  EXPECT_GE(run.recutRounds, 0);
  EXPECT_LE(run.recutRounds, 1);
  EXPECT_LE(run.report.maxAreaChange, 0.05 + 1e-9);
  EXPECT_LE(run.report.pieces, 13);
}

// A piece whose flat outline meets itself in the joint closing is cut at
// the crossing at once. pinion_small's was cut across instead, and then a
// sliver off per round for 5 rounds (17 pieces, 14.36; then 10, 12.83; 13
// since triangles start at their least corner).
TEST(RecutPattern, PinionSmallOutlineMeetingItselfIsCutAtTheCrossing) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/pinion_small.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const CheckedRun run = patternAndCheck(mesh, "pinion-small");
  EXPECT_GE(run.recutRounds, 0);
  EXPECT_LE(run.recutRounds, 2);
  EXPECT_GT(run.report.pieces, 0);
  EXPECT_LE(run.report.pieces, 13);
}

// With bay cuts, one of the man's pieces (cut from a bay, then across) kept
// failing h in the closing and fell into its 2156 triangles after 5 rounds,
// and its neighbour (at 0.0500) into 5209: 7392 pieces, which the nesting
// did not place in 500 s. The triangles of a piece that falls are now joined
// again by the greedy removal (measured: 36 pieces, 17.1, in 14 s; 42,
// 16.8 since outlines meeting themselves are cut at the crossing at once).
TEST(RecutPattern, ManWithBayCutsTrianglesOfAFallenPieceAreJoinedAgain) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/man.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const plush::testing::SharedRun run = plush::testing::sharedPatternRun(mesh, "--bay-cuts");
  ASSERT_EQ(run.exitCode, 0) << run.log;
  const auto json = nlohmann::json::parse(readFile(run.dir / "pattern.json"));
  const plush::check::PatternReport report = plush::check::checkPattern(json, mesh);
  EXPECT_GT(report.pieces, 0);
  EXPECT_LE(report.pieces, 60);
  // Still shipped (issue 39, item 10, open): one needle, a sliver triangle
  // of the input (0.02 mm^2, 1 mm around) that no join leaves with fewer
  // specks; the speck joins took 3 to 1. Any other violation fails.
  int specks = 0;
  for (const std::string& v : report.violations) {
    const bool speck = v.find("needle piece") != std::string::npos || v.find("zero-area piece") != std::string::npos;
    specks += speck;
    if (!speck) ADD_FAILURE() << v;
  }
  EXPECT_LE(specks, 1);
}

// With bay cuts, a 65-face piece of mpi_triang lost a face to the cut at its
// crossing and got it back with a sewn-up slit in the next round, without
// end. Seams are now taken away only in the rounds before pieces fall into
// triangles. mpi_triang no longer recuts at all (since part sides and
// triangles starting at their least corner); the handle does with bay cuts
// at 0.125 (1 bay cut, 1 recut round), and the recut ends in a pattern
// that checks.
TEST(RecutPattern, HandleWithBayCutsRecutsAndEnds) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/handle.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const CheckedRun run = patternAndCheck(mesh, "handle-bay-cuts", "--bay-cuts --max-distortion 0.125");
  EXPECT_TRUE(run.report.ok());
  EXPECT_GT(run.recutRounds, 0);
}

// Patterns `sample` and expects no piece under `smallestShare` of the surface,
// and a pattern that passes the checker.
void expectNoTinyCrumb(const std::string& sample, double smallestShare = 1e-4) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/" + sample;
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path out = fs::temp_directory_path() / ("plushlab-tiny-crumbs-" + sample);
  ASSERT_EQ(runPattern(mesh, out), 0) << readFile(out.string() + ".log");
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  EXPECT_TRUE(plush::check::checkPattern(json, plush::testing::patternSurface(out, mesh)).ok());
  double total = 0, smallest = INFINITY;
  for (const auto& piece : json["pieces"]) {
    total += piece["area_mm2"].get<double>();
    smallest = std::min(smallest, piece["area_mm2"].get<double>());
  }
  EXPECT_GT(smallest, smallestShare * total) << smallest << " mm^2 of " << total;
}

// A face where three seams meet used to ship as a piece of its own (the
// triceratops' face 2032: 0.7 mm^2); such a tiny crumb now joins a neighbour.
TEST(CrumbPattern, TriceratopsShipsNoTinyCrumbOfAPiece) { expectNoTinyCrumb("triceratops.off"); }

// Homer's face 1303 (3.4 mm^2) shipped alone: joining it put its neighbour's
// mean distortion at 0.100049, a hair over the bound; a tiny crumb is judged with
// the final smoothing's slack.
TEST(CrumbPattern, HomerTriangleJoinsANeighbourAtItsBound) { expectNoTinyCrumb("homer.off"); }

// The hand shipped two single triangles (50 and 58 mm^2 at 300 mm, 2.2e-4
// and 2.5e-4 of its area) that its big piece, at h already, took only as a
// flap, one edge joined and the other two left as a dart: they are tiny crumbs
// now (measured: 3 pieces, the smallest 567 mm^2, 2.6e-3 of the area).
TEST(CrumbPattern, HandShipsNoPieceUnderAThousandthOfItsArea) { expectNoTinyCrumb("hand.off", 1e-3); }

// A piece the last flattening refuses is cut across where both parts pass.
// At --max-distortion 0.125 the couplingdown's 4056-face piece came out of
// the joint closing at area change 0.0505; the first path across cut it into
// two whose outlines crossed, one at 0.0965, and 6 rounds of recuts left 29
// pieces (15.4 times sqrt of the area). Measured since: 4 pieces, 1 round;
// patterned as it is (no centre seams), 4 pieces and no recut now.
TEST(RecutPattern, CouplingdownPieceOverHIsCutWhereItsPartsPass) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/couplingdown.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const fs::path out = fs::temp_directory_path() / "plushlab-recut";
  ASSERT_EQ(runPattern(mesh, out, "--method appearance --no-centre-seams --max-distortion 0.125", false), 0)
      << readFile(out.string() + ".log");
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  EXPECT_LE(json["pieces"].size(), 6u);
  const auto report = plush::check::checkPattern(json, plush::testing::patternSurface(out, mesh));
  EXPECT_TRUE(report.ok()) << (report.violations.empty() ? "" : report.violations.front());
}

// `sample` patterned with `option` and without (both by the appearance
// method, with the options `common`); the run with it opened darts (or cut
// bays, by the summary's `counter`) and the other did not, and the pattern
// with it checks. Returns {with, without}.
std::pair<nlohmann::json, nlohmann::json> withAndWithout(const std::string& sample, const std::string& option,
                                                         const std::string& counter, const std::string& common = "") {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/" + sample;
  const fs::path with = fs::temp_directory_path() / ("plushlab-" + sample + option);
  const fs::path without = fs::temp_directory_path() / ("plushlab-" + sample + "-without" + option);
  EXPECT_EQ(runPattern(mesh, with, "--method appearance " + option + " " + common, false), 0)
      << readFile(with.string() + ".log");
  EXPECT_EQ(runPattern(mesh, without, "--method appearance " + common, false), 0) << readFile(without.string() + ".log");
  EXPECT_EQ(readFile(with.string() + ".log").find(" 0 " + counter), std::string::npos);
  EXPECT_NE(readFile(without.string() + ".log").find(" 0 " + counter), std::string::npos);
  auto withJson = nlohmann::json::parse(readFile(with / "pattern.json"));
  const auto report = plush::check::checkPattern(withJson, plush::testing::patternSurface(with, mesh));
  EXPECT_TRUE(report.ok()) << (report.violations.empty() ? "" : report.violations.front());
  return {withJson, nlohmann::json::parse(readFile(without / "pattern.json"))};
}

double seamLength(const nlohmann::json& pattern) { return pattern["metrics"]["seam_length_mm"].get<double>(); }

// --darts: a seam the removal cannot take whole may go in part, the rest
// left as a dart. The pinion's darted piece once came out of the closing with
// an outline touching itself at a notch, and recutting it a face at a time
// ended in hundreds of triangles the nesting never finished with; such a
// piece is now cut at the crossing, and the pattern checks.
TEST(DartPattern, PinionSeamsOpenedIntoDartsCheck) {
  if (!fs::exists(std::string(PLUSH_SAMPLES_DIR) + "/pinion.off")) GTEST_SKIP() << "samples missing";
  withAndWithout("pinion.off", "--darts", "opened into darts");
}

// On Homer darts give fewer pieces and shorter seams (measured 4 pieces /
// 2094 mm against 8 / 2471 at the defaults). The camel was the case here
// (without centre seams and at 0.10: 7 / 9.82 against 8 / 10.13 times the
// root of the area) until triangles started at their least corner (4 / 3050
// mm against 4 / 3061); Homer before it (7 / 9.9 against 11 / 10.8) until
// the removal went through long costly segments first.
TEST(DartPattern, HomerSeamsOpenedIntoDartsAreShorter) {
  if (!fs::exists(std::string(PLUSH_SAMPLES_DIR) + "/homer.off")) GTEST_SKIP() << "samples missing";
  const auto [withDarts, without] = withAndWithout("homer.off", "--darts", "opened into darts");
  EXPECT_LT(withDarts["pieces"].size(), without["pieces"].size());
  EXPECT_LT(seamLength(withDarts), 0.98 * seamLength(without));
}

// --bay-cuts: merges whose outlines crossed at a bay go with shorter cuts
// from the bay; the seams come out shorter and the pattern checks. On the
// knot measured 4 pieces / 4015 mm with 5 bay cuts against 5 / 4737. (The
// handle was the case here, 1 / 3.11 against 2 / 3.65 times the root of
// the area, until triangles started at their least corner: no bay cut; the
// knot before it, 12 / 15.0 against 11 / 15.7, until the removal kept the
// shorter of two orders.)
TEST(BayCutPattern, KnotSeamsTradedForBayCutsAreShorterAndCheck) {
  if (!fs::exists(std::string(PLUSH_SAMPLES_DIR) + "/knot.off")) GTEST_SKIP() << "samples missing";
  const auto [withBays, without] = withAndWithout("knot.off", "--bay-cuts", "bay cuts");
  EXPECT_LT(seamLength(withBays), 0.97 * seamLength(without));
}

// --reroute-seams: on the helmet, seams that open a tube of their piece move
// to paths along the tube that cost less under W; the pieces still pass and
// the seams come out shorter (measured 4 / 6.44 times sqrt of the area,
// against 7 / 7.00, without centre seams: its default centre seams leave
// it 5 / 7.05 with or without the option). With one removal: the second
// removal on the taut seams takes the helmet to 2601 mm of seams without
// the option and 2827 mm with it.
TEST(RerouteSeamsPattern, HelmetTubeSeamsMovedAreShorterAndCheck) {
  if (!fs::exists(std::string(PLUSH_SAMPLES_DIR) + "/helmet.off")) GTEST_SKIP() << "samples missing";
  const auto [rerouted, without] =
      withAndWithout("helmet.off", "--reroute-seams", "seams rerouted", "--no-centre-seams --no-second-removal");
  EXPECT_LT(seamLength(rerouted), 0.95 * seamLength(without));
}

// Every piece of `json` has a mirror twin: P2 is P1 mirrored (x -> -x, vertex
// for vertex), P4 P3, and so on; the maker metrics say all of the area is
// in pairs.
void expectMirrorPairs(const nlohmann::json& json) {
  const auto& pieces = json["pieces"];
  ASSERT_EQ(pieces.size() % 2, 0u);
  for (std::size_t i = 0; i + 1 < pieces.size(); i += 2) {
    const auto &piece = pieces[i], &twin = pieces[i + 1];
    EXPECT_TRUE(piece["mirror_of"].is_null());
    EXPECT_EQ(twin["mirror_of"], piece["id"]);
    ASSERT_EQ(twin["vertices_2d"].size(), piece["vertices_2d"].size());
    for (std::size_t v = 0; v < piece["vertices_2d"].size(); ++v) {
      EXPECT_NEAR(twin["vertices_2d"][v][0].get<double>(), -piece["vertices_2d"][v][0].get<double>(), 1e-5);
      EXPECT_NEAR(twin["vertices_2d"][v][1].get<double>(), piece["vertices_2d"][v][1].get<double>(), 1e-5);
    }
  }
  EXPECT_NEAR(json["metrics"]["maker"]["mirrored_share"].get<double>(), 1.0, 1e-9);
}

// A mesh and its inside-out copy (every face's corners listed backwards)
// give the same pattern, byte for byte: orientation is fixed on reading,
// and each triangle then starts at its least corner (issue 39, item 12:
// the teddy gave 18 pieces, its inside-out copy 16).
TEST(InsideOut, TheTeddyAndItsInsideOutCopyGiveTheSamePattern) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  plush::TriMesh reversed = plush::readMesh(mesh);
  for (auto& t : reversed.triangles) std::swap(t[0], t[2]);
  const fs::path copy = fs::temp_directory_path() / ("plushlab-inside-out-" + std::to_string(getpid()) + ".off");
  writeOff(reversed, copy);
  const plush::testing::SharedRun asIs = plush::testing::sharedPatternRun(mesh, "");
  const plush::testing::SharedRun insideOut = plush::testing::sharedPatternRun(copy.string(), "");
  ASSERT_EQ(asIs.exitCode, 0) << asIs.log;
  ASSERT_EQ(insideOut.exitCode, 0) << insideOut.log;
  EXPECT_TRUE(readFile(asIs.dir / "pattern.json") == readFile(insideOut.dir / "pattern.json"));
  EXPECT_TRUE(readFile(asIs.dir / "symmetric.obj") == readFile(insideOut.dir / "symmetric.obj"));
  fs::remove(copy);
}

// The teddy is mirror-symmetric (residual about 1 % of its diagonal): by
// default its front half is mirrored onto the back half (symmetric.obj), cut
// along the plane, and every piece of the front half has its mirror twin.
// The pattern checks against symmetric.obj. A seam edit keeps the pairs;
// with --no-centre-seams the model is patterned as it is.
TEST(MirrorPattern, TeddyPiecesAreMirrorPairsOnItsSymmetricSurface) {
  const std::string mesh = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << "samples missing";
  const plush::testing::SharedRun run = plush::testing::sharedPatternRun(mesh, "");
  const fs::path& out = run.dir;
  ASSERT_EQ(run.exitCode, 0) << run.log;
  EXPECT_NE(run.log.find("mirror-symmetric: the mirror plane leaves a residual of"), std::string::npos) << run.log;
  const auto json = nlohmann::json::parse(readFile(out / "pattern.json"));
  EXPECT_EQ(json["source"]["mesh"], "symmetric.obj");
  const std::string surface = (out / "symmetric.obj").string();
  const auto report = plush::check::checkPattern(json, surface);
  EXPECT_TRUE(report.ok()) << (report.violations.empty() ? "" : report.violations.front());
  EXPECT_FALSE(plush::check::checkPattern(json, mesh).ok());  // its back half's faces are not the input's
  expectMirrorPairs(json);
  const SidesOfThePlane sides = piecesBySide(json, surface);
  EXPECT_LT(sides.mostAcross, 1e-6);
  EXPECT_EQ(sides.pieces[0], sides.pieces[1]);
  EXPECT_EQ(json["metrics"]["maker"]["narrow_pieces"], 0);
  // A seam edit runs the removal again from the candidates: the pairs hold.
  auto candidates = readPolyData(out / "seam_candidates.vtp"), seams = readPolyData(out / "seams.vtp");
  const nlohmann::json project = {
      {"mesh", mesh},
      {"parameters",
       {{"seam_edits",
         {{{"action", "restore"},
           {"point", plush::testing::removedCandidatePoint(candidates->GetOutput(), seams->GetOutput())}}}}}}};
  const fs::path projectFile = fs::temp_directory_path() / "plushlab-mirror-pattern-edit.project.json";
  std::ofstream(projectFile) << project.dump(2);
  const fs::path edited = fs::temp_directory_path() / "plushlab-mirror-pattern-edit";
  ASSERT_EQ(runPattern(mesh, edited, "--params " + projectFile.string()), 0) << readFile(edited.string() + ".log");
  const auto editedJson = nlohmann::json::parse(readFile(edited / "pattern.json"));
  EXPECT_TRUE(editedJson["seam_edits"][0]["applied"].get<bool>()) << editedJson["seam_edits"][0];
  expectMirrorPairs(editedJson);
  const fs::path off = fs::temp_directory_path() / "plushlab-mirror-pattern-off";
  ASSERT_EQ(runPattern(mesh, off, "--no-centre-seams --method appearance"), 0) << readFile(off.string() + ".log");
  const auto asItIs = nlohmann::json::parse(readFile(off / "pattern.json"));
  EXPECT_EQ(asItIs["source"]["mesh"], "bear.off");
  EXPECT_GT(piecesBySide(asItIs, mesh).mostAcross, 0.3);
}
