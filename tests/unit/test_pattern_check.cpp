// Tests of the pattern.json checker (tests/support/PatternCheck.h) on a
// hand-made pattern: the unit cube of tests/data/cube.off cut into its six
// faces, flattened exactly, then broken one way at a time.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "PatternCheck.h"
#include "PatternGeometry.h"
#include "mesh/MeshReader.h"

#ifndef PLUSH_TEST_DATA_DIR
#error "PLUSH_TEST_DATA_DIR must be defined as the absolute path of tests/data"
#endif

namespace plush::check {
namespace {

using nlohmann::json;

const std::string kCube = std::string(PLUSH_TEST_DATA_DIR) + "/cube.off";
constexpr double kMmPerUnit = 100;  // the cube becomes 100 mm squares

// Rotation counter-clockwise by `degrees` about the origin (as the checker reads placement).
std::array<double, 2> rotate(double x, double y, double degrees) {
  const double t = degrees * M_PI / 180, c = std::cos(t), s = std::sin(t);
  return {c * x - s * y, s * x + c * y};
}

// Six pieces, one per quad; twelve seams, one per cube edge; all on sheet 0
// side by side 150 mm apart, with rotations 0, 90, 180, 270 to exercise placement.
json cubePattern() {
  const TriMesh mesh = readMesh(kCube);
  json pieces = json::array(), seams = json::array();
  std::vector<std::array<int, 4>> quads(6);
  for (int t = 0; t < mesh.numTriangles(); t += 2) {  // fans (c0 c1 c2), (c0 c2 c3)
    const auto &a = mesh.triangles[t], &b = mesh.triangles[t + 1];
    quads[mesh.sourceFace[t]] = {a[0], a[1], a[2], b[2]};
  }
  for (int f = 0; f < 6; ++f) {
    const auto& q = quads[f];
    std::vector<Eigen::Vector3d> p;
    for (int v : q) p.push_back(mesh.positions[v] * kMmPerUnit);
    // Orthonormal frame of the face with e1 x e2 = outward normal: keeps CCW.
    const Eigen::Vector3d e1 = (p[1] - p[0]).normalized();
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    const Eigen::Vector3d e2 = n.cross(e1);
    json v2 = json::array(), v3 = json::array();
    for (const auto& x : p) {
      v2.push_back({(x - p[0]).dot(e1), (x - p[0]).dot(e2)});
      v3.push_back({x.x(), x.y(), x.z()});
    }
    const double rotation = 90.0 * (f % 4);
    double minX = INFINITY, minY = INFINITY;
    for (const auto& c : v2) {
      const auto r = rotate(c[0], c[1], rotation);
      minX = std::min(minX, r[0]), minY = std::min(minY, r[1]);
    }
    json piece = {{"id", "P" + std::to_string(f + 1)}, {"name", "face " + std::to_string(f)},
                  {"mirror_of", nullptr}, {"faces", {f}}, {"vertices_2d", v2},
                  {"vertex_source", {q[0], q[1], q[2], q[3]}}, {"vertices_3d", v3},
                  {"triangles", {{0, 1, 2}, {0, 2, 3}}}, {"outline", {0, 1, 2, 3}},
                  {"placement", {{"sheet", 0}, {"x", 150.0 * f - minX + 6}, {"y", -minY + 6},
                                 {"rotation_deg", rotation}}}};
    piece["print_placement"] = piece["placement"];
    if (f % 2 == 0)  // the others fall back to the outline for the overlap test
      piece["cut_outline"] = {{-6, -6}, {106, -6}, {106, 106}, {-6, 106}};
    pieces.push_back(piece);
  }
  // Edge k of face f runs q[k] -> q[k+1]; the neighbour runs it backwards.
  // Notches every 100/3 mm (spacing 40): the second side counts from its end.
  auto notches = [&](int f, int k, bool reversed) {
    json out = json::array();
    const json& v2 = pieces[f]["vertices_2d"];
    for (int i = 0; i <= 3; ++i) {
      const double t = (reversed ? 3 - i : i) / 3.0;
      out.push_back({{"at", {(1 - t) * v2[k][0].get<double>() + t * v2[(k + 1) % 4][0].get<double>(),
                             (1 - t) * v2[k][1].get<double>() + t * v2[(k + 1) % 4][1].get<double>()}}});
    }
    return out;
  };
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k)
      for (int g = f + 1; g < 6; ++g)
        for (int m = 0; m < 4; ++m)
          if (quads[g][m] == quads[f][(k + 1) % 4] && quads[g][(m + 1) % 4] == quads[f][k])
            seams.push_back({{"id", "S" + std::to_string(seams.size() + 1)},
                             {"type", "structural"}, {"length_3d", 100},
                             {"sides", {{{"piece", "P" + std::to_string(f + 1)},
                                         {"outline_from", k}, {"outline_to", (k + 1) % 4},
                                         {"length_2d", 100}, {"notches", notches(f, k, false)}},
                                        {{"piece", "P" + std::to_string(g + 1)},
                                         {"outline_from", m}, {"outline_to", (m + 1) % 4},
                                         {"length_2d", 100}, {"notches", notches(g, m, true)}}}}});
  return {{"format", "plushlab-pattern"}, {"version", 1}, {"units", "mm"},
          {"source", {{"mesh", "cube.off"}, {"vertices", 8}, {"faces", 6},
                      {"mm_per_unit", kMmPerUnit}}},
          {"parameters", {{"alpha", 0.3}, {"beta", 0.3}, {"gamma", 0.8}, {"h", 0.05}}},
          {"pieces", pieces}, {"seams", seams},
          // No allowance: the cut outlines of the even pieces only test the overlap check.
          {"layout", {{"allowance_mm", 0.0}, {"notch_spacing_mm", 40.0}, {"fabric_width_mm", 1000.0},
                      {"fabric_length_mm", 200.0}}},
          {"metrics", {{"pieces", 6}, {"max_area_change", 0}, {"max_seam_mismatch", 0},
                       {"seam_length_mm", 1200}}}};
}

std::string all(const PatternReport& r) {
  std::string text;
  for (const auto& v : r.violations) text += "  " + v + "\n";
  return text;
}

// Some violation contains every one of `words`.
::testing::AssertionResult hasViolation(const PatternReport& r,
                                        const std::vector<std::string>& words) {
  for (const auto& v : r.violations) {
    bool every = true;
    for (const auto& w : words) every = every && v.find(w) != std::string::npos;
    if (every) return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure() << "no violation with";
  for (const auto& w : words) failure << " '" << w << "'";
  return failure << "; got:\n" << all(r);
}

TEST(PatternCheck, ExactCubePasses) {
  const PatternReport r = checkPattern(cubePattern(), kCube);
  EXPECT_TRUE(r.ok()) << all(r);
  EXPECT_EQ(r.pieces, 6);
  EXPECT_EQ(r.seams, 12);
  EXPECT_LT(r.maxAreaChange, 1e-12);
  EXPECT_LT(r.maxSeamMismatch, 1e-12);
  EXPECT_NEAR(r.seamLengthMm, 1200, 1e-9);
  EXPECT_NEAR(r.surfaceAreaMm2, 60000, 1e-6);
}

// Issue 39 #10: a piece of (almost) no area, or a needle, is refused. The
// cube's face P1 squashed to 100 x 0.00005 mm (0.005 mm^2, under 1e-7 of
// the 60,000 mm^2 surface) and to 100 x 0.004 mm (0.4 mm^2, 0.004 mm wide).
TEST(PatternCheck, ZeroAreaAndNeedlePiecesAreRefused) {
  const auto squashed = [](double height) {
    json p = cubePattern();
    p["pieces"][0]["vertices_2d"] = {{0, 0}, {100, 0}, {100, height}, {0, height}};
    return checkPattern(p, kCube);
  };
  const PatternReport zero = squashed(5e-5);
  EXPECT_TRUE(hasViolation(zero, {"P1", "zero-area piece", "0.005 mm^2"}));
  const PatternReport needle = squashed(0.004);
  EXPECT_TRUE(hasViolation(needle, {"P1", "needle piece"}));
  EXPECT_FALSE(hasViolation(needle, {"zero-area"}));
  // A strip 2 mm wide (far too narrow to sew, but cuttable) is neither.
  EXPECT_FALSE(hasViolation(squashed(2), {"needle"}));
  EXPECT_FALSE(hasViolation(squashed(2), {"zero-area"}));
}

TEST(PatternCheck, MissingFace) {
  json p = cubePattern();
  p["pieces"][2]["faces"] = json::array();
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"coverage", "1 of 6", "face 2"}));
}

TEST(PatternCheck, FaceInTwoPieces) {
  json p = cubePattern();
  p["pieces"][0]["faces"].push_back(1);  // a quad has 2 triangles, so 2 pieces would be allowed
  p["pieces"][2]["faces"].push_back(1);
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"coverage", "face 1", "in 3 pieces"}));
}

// Face 0 refined as a straightened seam would leave it: a vertex added in
// its middle (vertex_source -1), four triangles around it.
json cubeWithRefinedFace() {
  json p = cubePattern();
  for (auto& piece : p["pieces"]) piece["triangle_faces"] = {piece["faces"][0], piece["faces"][0]};
  json& piece = p["pieces"][0];
  Eigen::Vector3d mid3 = Eigen::Vector3d::Zero();
  std::array<double, 2> mid2{0, 0};
  for (int k = 0; k < 4; ++k) {
    for (int d = 0; d < 3; ++d) mid3[d] += piece["vertices_3d"][k][d].get<double>() / 4;
    for (int d = 0; d < 2; ++d) mid2[d] += piece["vertices_2d"][k][d].get<double>() / 4;
  }
  piece["vertices_3d"].push_back({mid3.x(), mid3.y(), mid3.z()});
  piece["vertices_2d"].push_back({mid2[0], mid2[1]});
  piece["vertex_source"].push_back(-1);
  piece["triangles"] = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  piece["triangle_faces"] = {0, 0, 0, 0};
  return p;
}

TEST(PatternCheck, RefinedFacePasses) {
  const PatternReport r = checkPattern(cubeWithRefinedFace(), kCube);
  EXPECT_TRUE(r.ok()) << all(r);
}

TEST(PatternCheck, AddedVertexOffItsFace) {
  json p = cubeWithRefinedFace();
  p["pieces"][0]["vertices_3d"][4][0] = p["pieces"][0]["vertices_3d"][4][0].get<double>() + 5;
  p["pieces"][0]["vertices_3d"][4][1] = p["pieces"][0]["vertices_3d"][4][1].get<double>() + 5;
  p["pieces"][0]["vertices_3d"][4][2] = p["pieces"][0]["vertices_3d"][4][2].get<double>() + 5;
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"P1", "off the input face", "triangle 0"}));
}

TEST(PatternCheck, TriangleNamesTheWrongFace) {
  json p = cubeWithRefinedFace();
  p["pieces"][0]["triangle_faces"][3] = 1;
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"P1", "off the input face", "triangle 3"}));
  EXPECT_TRUE(hasViolation(r, {"coverage", "not covered exactly once", "face 0"}));
}

TEST(PatternCheck, ClockwiseTriangle) {
  json p = cubePattern();
  p["pieces"][0]["triangles"][1] = {0, 3, 2};
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube),
                           {"P1", "1 triangle(s) not counter-clockwise", "triangle 1"}));
}

TEST(PatternCheck, SeamSideOnePercentLonger) {
  json p = cubePattern();
  for (auto& v : p["pieces"][1]["vertices_2d"])
    v = {v[0].get<double>() * 1.01, v[1].get<double>() * 1.01};
  for (auto& seam : p["seams"])  // P2's notches stay on its (longer) sides
    for (auto& side : seam["sides"])
      if (side["piece"] == "P2")
        for (auto& n : side["notches"]) n["at"] = {n["at"][0].get<double>() * 1.01, n["at"][1].get<double>() * 1.01};
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"2D lengths differ by 0.990", "P2", "limit 0.5 %"}));
  EXPECT_NEAR(r.maxSeamMismatch, 0.01 / 1.01, 1e-9);
  EXPECT_NEAR(r.maxAreaChange, 1.01 * 1.01 - 1, 1e-9);
  // The four seams of P2, each also with notches 1 % apart; area change 2 % <= h.
  EXPECT_EQ(r.violations.size(), 8u) << all(r);
  EXPECT_TRUE(hasViolation(r, {"notch 2 is at 33.6", "mm on one side and 33.3"}));
  p["parameters"]["h"] = 0.01;
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"P2: area change 0.0201", "h = 0.01"}));
}

TEST(PatternCheck, PiecesOnTopOfEachOther) {
  json p = cubePattern();
  p["pieces"][2]["placement"] = p["pieces"][0]["placement"];  // same cut outline, same place
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"placement: P1 and P3 overlap", "sheet 0"}));
  p["pieces"][2]["placement"]["sheet"] = 1;  // another sheet is fine
  EXPECT_TRUE(checkPattern(p, kCube).ok());
  // P2 has no cut_outline: its outline (0..100) lies inside P1's cut outline (-6..106).
  p["pieces"][1]["placement"] = p["pieces"][0]["placement"];
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"placement: P2 lies inside P1", "sheet 0"}));
}

TEST(PatternCheck, PieceInsideAnother) {
  json p = cubePattern();
  p["pieces"][1]["cut_outline"] = {{40, 40}, {60, 40}, {60, 60}, {40, 60}};
  p["pieces"][1]["placement"] = p["pieces"][0]["placement"];
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"placement: P2 lies inside P1"}));
}

TEST(PatternCheck, RotationIsCounterClockwise) {
  json p = cubePattern();
  // P1 (square 0..100, with cut_outline) turned 90 deg CCW covers x in -106..6;
  // P2 (outline only) at x -50..50, y 10..110 overlaps it; clockwise it would not.
  p["pieces"][0]["placement"] = {{"sheet", 0}, {"x", 0}, {"y", 0}, {"rotation_deg", 90}};
  p["pieces"][1]["placement"] = {{"sheet", 0}, {"x", -50}, {"y", 10}, {"rotation_deg", 0}};
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"placement: P1 and P2 overlap"}));
}

TEST(PatternCheck, OutlineSkipsAnEdge) {
  json p = cubePattern();
  p["pieces"][3]["outline"] = {0, 1, 2};
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"P4: 1 outline edge(s) are not boundary edges", "(2->0)"}));
  EXPECT_TRUE(hasViolation(r, {"P4: 2 boundary edge(s) of the triangles are not in the outline"}));
}

TEST(PatternCheck, ClockwiseOutline) {
  json p = cubePattern();
  p["pieces"][4]["outline"] = {3, 2, 1, 0};
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"P5: 4 outline edge(s) run clockwise"}));
  EXPECT_TRUE(hasViolation(r, {"P5: outline area -10000"}));
}

TEST(PatternCheck, WrongMmPerUnit) {
  json p = cubePattern();
  p["source"]["mm_per_unit"] = 10.0;
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"vertices_3d differ from input position * mm_per_unit"}));
  EXPECT_TRUE(hasViolation(r, {"coverage: the pieces' 3D area 60000", "600 mm^2"}));
}

TEST(PatternCheck, SeamSidesInTheSameDirection) {
  json p = cubePattern();
  auto& side = p["seams"][0]["sides"][1];
  std::swap(side["outline_from"], side["outline_to"]);  // now 3 of the 4 edges, reversed
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_TRUE(hasViolation(r, {"S1: sides run in the same direction"}));
  EXPECT_TRUE(hasViolation(r, {"outline edge(s) are in more than one seam side", "(in 2 sides)"}));
}

TEST(PatternCheck, SeamEndsApart) {
  json p = cubePattern();
  auto& side = p["seams"][0]["sides"][1];
  side["outline_to"] = (side["outline_to"].get<int>() + 1) % 4;  // one edge too far
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"S1: sides do not meet", "100 mm"}));
}

TEST(PatternCheck, MissingSeam) {
  json p = cubePattern();
  p["seams"].erase(p["seams"].begin() + 4);
  const PatternReport r = checkPattern(p, kCube);
  EXPECT_EQ(r.seams, 11);
  EXPECT_TRUE(hasViolation(r, {"1 of 4 outline edges are in no seam side"}));
}

TEST(PatternCheck, DartOnTwoPieces) {
  json p = cubePattern();
  p["seams"][0]["type"] = "dart";
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"S1: a dart has both sides on one piece"}));
}

// The sheets: notches that would not meet, a notch off its seam, a piece off
// the fabric, a missing cut line, printed pieces on top of each other.
TEST(PatternCheck, NotchesMustMeetOnTheToy) {
  json p = cubePattern();
  // Side 2's second notch moved 2 mm along its edge: still on the seam, but no longer where side 1's is.
  json& at = p["seams"][0]["sides"][1]["notches"][1]["at"];
  const json& side = p["seams"][0]["sides"][1];
  const json& v2 = p["pieces"][std::stoi(side["piece"].get<std::string>().substr(1)) - 1]["vertices_2d"];
  const int k = side["outline_from"], k1 = (k + 1) % 4;
  for (int c = 0; c < 2; ++c)
    at[c] = at[c].get<double>() + 0.02 * (v2[k1][c].get<double>() - v2[k][c].get<double>());
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"S1", "notch 2", "mm on one side"}));
  json q = cubePattern();
  q["seams"][0]["sides"][0]["notches"][1]["at"][0] = q["seams"][0]["sides"][0]["notches"][1]["at"][0].get<double>() + 0.5;
  q["seams"][0]["sides"][0]["notches"][1]["at"][1] = q["seams"][0]["sides"][0]["notches"][1]["at"][1].get<double>() + 0.5;
  EXPECT_TRUE(hasViolation(checkPattern(q, kCube), {"S1", "off its seam side"}));
  json r = cubePattern();
  r["seams"][2]["sides"][0]["notches"].erase(1);
  EXPECT_TRUE(hasViolation(checkPattern(r, kCube), {"S3", "3 notches on", "but 4 on"}));
  json wide = cubePattern();
  wide["layout"]["notch_spacing_mm"] = 30.0;  // 33.3 mm gaps are now too wide
  EXPECT_TRUE(hasViolation(checkPattern(wide, kCube), {"apart, more than the spacing of 30 mm"}));
}

TEST(PatternCheck, SheetsKeepPiecesOnTheFabricAndThePaper) {
  json p = cubePattern();
  p["layout"]["fabric_width_mm"] = 800.0;  // the sixth piece reaches 856 mm
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"P6", "outside the fabric 800 x 200 mm"}));
  json q = cubePattern();
  q["layout"]["allowance_mm"] = 6.0;  // odd pieces have no cut line; even ones have square corners
  EXPECT_TRUE(hasViolation(checkPattern(q, kCube), {"P2", "no cut_outline"}));
  EXPECT_TRUE(hasViolation(checkPattern(q, kCube), {"P1", "the cut line is", "not the allowance of 6 mm"}));
  json r = cubePattern();
  r["pieces"][1]["print_placement"] = r["pieces"][0]["print_placement"];
  EXPECT_TRUE(hasViolation(checkPattern(r, kCube), {"print_placement: P2 lies inside P1"}));
  json m = cubePattern();
  m["pieces"][1]["mirror_of"] = "P9";
  EXPECT_TRUE(hasViolation(checkPattern(m, kCube), {"P2", "mirror_of \"P9\""}));
  json n = cubePattern();
  n.erase("layout");
  EXPECT_TRUE(hasViolation(checkPattern(n, kCube), {"layout: missing"}));
}

TEST(PatternCheck, ACutLineThatCrossesItselfFails) {
  json p = cubePattern();
  p["layout"]["allowance_mm"] = 6.0;
  // P1's cut line as a bow tie: its corners where a square's are, its sew
  // vertices inside it by the winding number, and nobody can cut it out.
  p["pieces"][0]["cut_outline"] = {{-6, -6}, {106, -6}, {-6, 106}, {106, 106}};
  EXPECT_TRUE(hasViolation(checkPattern(p, kCube), {"P1", "the cut line is not a simple polygon", "meet near"}));
  json q = cubePattern();
  q["layout"]["allowance_mm"] = 6.0;
  EXPECT_FALSE(hasViolation(checkPattern(q, kCube), {"P1", "the cut line is not a simple polygon"}));
}

TEST(PatternCheck, MalformedInputIsReportedNotThrown) {
  EXPECT_FALSE(checkPattern(json::array(), kCube).ok());
  EXPECT_FALSE(checkPattern(json::object(), kCube).ok());
  json p = cubePattern();
  p["format"] = "svg";
  p["version"] = "1";
  p["pieces"][0]["vertices_2d"] = "none";
  p["pieces"][1].erase("placement");
  p["pieces"][2]["triangles"][0] = {0, 1, 7};
  p["pieces"][3]["outline"] = {0, 1, 2.5, 3};
  p["seams"][0]["sides"][0]["piece"] = "P99";
  p["seams"][1]["sides"] = json::array();
  PatternReport r;
  EXPECT_NO_THROW(r = checkPattern(p, kCube));
  for (const auto& words : std::vector<std::vector<std::string>>{
           {"format"}, {"version"}, {"P1: \"vertices_2d\""}, {"P2: placement"},
           {"P3: triangles[0]"}, {"P4: outline[2]"}, {"S1 side 1", "P99"}, {"S2: \"sides\""}})
    EXPECT_TRUE(hasViolation(r, words));
  EXPECT_TRUE(hasViolation(checkPattern(cubePattern(), kCube + ".missing"), {"input mesh"}));
}

// ---- the exact predicates underneath ---------------------------------------------

TEST(PatternGeometry, OrientationIsExactNearCollinear) {
  const Point2 a{0.5, 0.5}, b{12, 12};
  EXPECT_EQ(orient2d(a, b, {24, 24}), 0);
  EXPECT_EQ(orient2d(a, b, {24, std::nextafter(24.0, 25.0)}), 1);
  EXPECT_EQ(orient2d(a, b, {24, std::nextafter(24.0, 23.0)}), -1);
  // Shewchuk's example: points a few ulps off the line y = x, where the rounded
  // determinant gets the sign wrong; the exact sign is that of y - x.
  const double ulp = std::ldexp(1.0, -53);
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const Point2 p{0.5 + i * ulp, 0.5 + j * ulp};
      const int expected = (j > i) - (j < i);
      ASSERT_EQ(orient2d(p, b, {24, 24}), expected) << i << " " << j;
    }
}

TEST(PatternGeometry, SegmentsAndPolygons) {
  EXPECT_TRUE(segmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));   // crossing
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));   // touching at an end
  EXPECT_TRUE(segmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));  // collinear apart
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {0.5, 1e-300}, {1, 1}));  // just above
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 0}, {0.5, 0}, {1, 1}));
  EXPECT_FALSE(findSelfIntersection({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).found);
  const auto bowtie = findSelfIntersection({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_TRUE(bowtie.found);
  EXPECT_EQ(bowtie.edgeA, 0);
  EXPECT_EQ(bowtie.edgeB, 2);
  EXPECT_TRUE(findSelfIntersection({{0, 0}, {2, 0}, {1, 0}, {1, 1}}).found);  // folds back
  EXPECT_TRUE(findSelfIntersection({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}).found);  // touches
  EXPECT_EQ(windingNumber({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0.5, 0.5}), 1);
  EXPECT_EQ(windingNumber({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {1.5, 0.5}), 0);
  EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), -1);
}

}  // namespace
}  // namespace plush::check
