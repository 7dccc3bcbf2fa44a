// Structure, pieces and coverage; topology is in PatternTopology.cpp, seams and
// placement in PatternSeams.cpp.
#include "PatternCheck.h"

#include "PatternCheckDetail.h"
#include "mesh/MeshReader.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace plush::check {
namespace detail {

const nlohmann::json* member(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

bool asInt(const nlohmann::json& j, int64_t& out) {
  if (j.is_number_unsigned()) {
    const uint64_t u = j.get<uint64_t>();
    if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) return false;
    out = static_cast<int64_t>(u);
    return true;
  }
  if (!j.is_number_integer()) return false;
  out = j.get<int64_t>();
  return true;
}

bool asFinite(const nlohmann::json& j, double& out) {
  if (!j.is_number()) return false;
  out = j.get<double>();
  return std::isfinite(out);
}

std::string num(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

}  // namespace detail

namespace {

using namespace detail;
using nlohmann::json;

/// Array `key` of `object` whose elements are arrays of D finite numbers.
template <int D>
bool readPoints(const json& object, const char* key, const std::string& who,
                std::vector<std::array<double, D>>& out, Context& ctx) {
  const json* arr = member(object, key);
  if (!arr || !arr->is_array()) {
    ctx.fail(who + ": \"" + key + "\" is missing or not an array");
    return false;
  }
  out.clear();
  for (size_t i = 0; i < arr->size(); ++i) {
    const json& p = (*arr)[i];
    std::array<double, D> q{};
    bool good = p.is_array() && p.size() == D;
    for (int k = 0; good && k < D; ++k) good = asFinite(p[k], q[k]);
    if (!good) {
      ctx.fail(who + ": " + key + "[" + std::to_string(i) + "] is not " + std::to_string(D) +
               " finite numbers");
      return false;
    }
    out.push_back(q);
  }
  return true;
}

/// Array `key` of integers in lo..hi-1.
bool readInts(const json& object, const char* key, const std::string& who, int64_t lo,
              int64_t hi, std::vector<int>& out, Context& ctx) {
  const json* arr = member(object, key);
  if (!arr || !arr->is_array()) {
    ctx.fail(who + ": \"" + key + "\" is missing or not an array");
    return false;
  }
  out.clear();
  for (size_t i = 0; i < arr->size(); ++i) {
    int64_t v = 0;
    if (!asInt((*arr)[i], v) || v < lo || v >= hi) {
      ctx.fail(who + ": " + key + "[" + std::to_string(i) + "] is not an integer in " +
               std::to_string(lo) + ".." + std::to_string(hi - 1));
      return false;
    }
    out.push_back(static_cast<int>(v));
  }
  return true;
}

bool readTriangles(const json& object, const std::string& who, int nv,
                   std::vector<std::array<int, 3>>& out, Context& ctx) {
  const json* arr = member(object, "triangles");
  if (!arr || !arr->is_array() || arr->empty()) {
    ctx.fail(who + ": \"triangles\" is missing, not an array or empty");
    return false;
  }
  for (size_t i = 0; i < arr->size(); ++i) {
    const json& t = (*arr)[i];
    std::array<int, 3> tri{};
    bool good = t.is_array() && t.size() == 3;
    for (int k = 0; good && k < 3; ++k) {
      int64_t v = -1;
      good = asInt(t[k], v) && v >= 0 && v < nv;
      tri[k] = static_cast<int>(v);
    }
    if (!good || tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ctx.fail(who + ": triangles[" + std::to_string(i) +
               "] is not 3 distinct vertex indices in 0.." + std::to_string(nv - 1));
      return false;
    }
    out.push_back(tri);
  }
  return true;
}

struct InputMesh {
  bool usable = false;
  TriMesh mesh;
  int faces = 0;                     // input faces (polygons): ids 0..faces-1
  std::vector<int> trianglesOfFace;  // how many triangles each input face became
  std::vector<std::vector<int>> trianglesOf;  // the triangles of each input face
  std::vector<double> faceArea;      // mm^2 once scaled: input units^2 here
  double area = 0, diagonal = 0;     // in input units
};

InputMesh loadInput(const std::string& path, Context& ctx) {
  InputMesh in;
  try {
    in.mesh = readMesh(path);
  } catch (const std::exception& e) {
    ctx.fail(std::string("input mesh: cannot be read (1 file): ") + e.what());
    return in;
  }
  ensureFaceArrays(in.mesh);
  for (int f : in.mesh.sourceFace) in.faces = std::max(in.faces, f + 1);
  in.trianglesOfFace.assign(in.faces, 0);
  in.trianglesOf.assign(in.faces, {});
  in.faceArea.assign(in.faces, 0.0);
  const auto& p = in.mesh.positions;
  for (int k = 0; k < in.mesh.numTriangles(); ++k) {
    const auto& t = in.mesh.triangles[k];
    const double a = 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
    in.area += a;
    const int f = in.mesh.sourceFace[k];
    if (f < 0) continue;
    ++in.trianglesOfFace[f];
    in.trianglesOf[f].push_back(k);
    in.faceArea[f] += a;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  in.diagonal = p.empty() ? 0 : (hi - lo).norm();
  in.usable = true;
  return in;
}

void checkHeader(const json& pattern, const InputMesh& in, Context& ctx) {
  const json* format = member(pattern, "format");
  if (!format || *format != "plushlab-pattern")
    ctx.fail("format: expected \"plushlab-pattern\" (1 key)");
  const json* version = member(pattern, "version");
  int64_t v = 0;
  if (!version || !asInt(*version, v) || v != 1) ctx.fail("version: expected the integer 1");
  const json* units = member(pattern, "units");
  if (!units || *units != "mm") ctx.fail("units: expected \"mm\" (1 key)");
  const json* source = member(pattern, "source");
  if (!source || !source->is_object()) return;  // reported with mm_per_unit
  for (const auto& [key, actual] : {std::pair<const char*, int>{"vertices", in.mesh.numVertices()},
                                    std::pair<const char*, int>{"faces", in.faces}}) {
    const json* j = member(*source, key);
    int64_t stated = 0;
    if (!j || !asInt(*j, stated))
      ctx.fail(std::string("source.") + key + ": missing or not an integer");
    else if (in.usable && stated != actual)
      ctx.fail(std::string("source.") + key + ": " + std::to_string(stated) +
               " but the input mesh has " + std::to_string(actual));
  }
}

bool readPlacement(const json& object, Piece& piece, Context& ctx) {
  const json* p = member(object, "placement");
  const json* s = p ? member(*p, "sheet") : nullptr;
  const json* x = p ? member(*p, "x") : nullptr;
  const json* y = p ? member(*p, "y") : nullptr;
  const json* r = p ? member(*p, "rotation_deg") : nullptr;
  int64_t sheet = 0;
  if (!s || !x || !y || !r || !asInt(*s, sheet) || !asFinite(*x, piece.x) ||
      !asFinite(*y, piece.y) || !asFinite(*r, piece.rotationDeg)) {
    ctx.fail(piece.label + ": placement is missing or lacks sheet (integer), x, y, rotation_deg");
    return false;
  }
  piece.sheet = static_cast<int>(sheet);
  return true;
}

struct Coverage {
  std::vector<int> listedBy;  // per input face: pieces listing it
  double area3d = 0;          // of all pieces' triangles, mm^2
  // With "triangle_faces" (faces split by straightened seams may be in
  // several pieces): the piece triangles' 3D area per input face, mm^2.
  bool perTriangle = true;    // every piece gave triangle_faces
  std::vector<double> areaOfFace;
};

// Distance from p to the triangle abc (3D).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  if (nn > 0) {
    // Inside the prism over the triangle: the distance to its plane.
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / nn);
    const double u = n.dot((b - q).cross(c - q)), v = n.dot((c - q).cross(a - q)), w = n.dot((a - q).cross(b - q));
    if (u >= 0 && v >= 0 && w >= 0) return (p - q).norm();
  }
  auto toSegment = [&p](const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
    const Eigen::Vector3d d = t - s;
    const double len2 = d.squaredNorm();
    const double k = len2 > 0 ? std::clamp(d.dot(p - s) / len2, 0.0, 1.0) : 0.0;
    return (p - (s + k * d)).norm();
  };
  return std::min({toSegment(a, b), toSegment(b, c), toSegment(c, a)});
}

/// "triangle_faces": each triangle lies in the input face it names (its
/// vertices on that face), and its area counts toward that face's coverage.
void checkTriangleFaces(const json& object, const std::string& who, const std::vector<std::array<int, 3>>& tris,
                        const Piece& piece, const InputMesh& in, double mmPerUnit, Coverage& coverage,
                        Context& ctx) {
  std::vector<int> faceOf;
  if (!member(object, "triangle_faces")) {
    coverage.perTriangle = false;
    return;
  }
  if (!readInts(object, "triangle_faces", who, 0, in.usable ? in.faces : INT32_MAX, faceOf, ctx)) {
    coverage.perTriangle = false;
    return;
  }
  if (faceOf.size() != tris.size()) {
    ctx.fail(who + ": " + std::to_string(faceOf.size()) + " triangle_faces entries for " +
             std::to_string(tris.size()) + " triangles");
    coverage.perTriangle = false;
    return;
  }
  if (!in.usable || !(mmPerUnit > 0)) return;
  int off = 0, example = -1;
  double worst = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const int f = faceOf[t];
    coverage.areaOfFace[f] +=
        0.5 * (piece.v3[tris[t][1]] - piece.v3[tris[t][0]]).cross(piece.v3[tris[t][2]] - piece.v3[tris[t][0]]).norm();
    for (int corner : tris[t]) {
      double d = std::numeric_limits<double>::infinity();
      for (int k : in.trianglesOf[f]) {
        const auto& tri = in.mesh.triangles[k];
        d = std::min(d, pointTriangleDistance(piece.v3[corner], in.mesh.positions[tri[0]] * mmPerUnit,
                                              in.mesh.positions[tri[1]] * mmPerUnit,
                                              in.mesh.positions[tri[2]] * mmPerUnit));
      }
      if (!(d <= 1e-5 * ctx.lengthScale) && off++ == 0) example = static_cast<int>(t);
      worst = std::max(worst, d);
    }
  }
  if (off > 0)
    ctx.fail(who + ": " + std::to_string(off) + " triangle corner(s) off the input face named by triangle_faces, e.g. triangle " +
             std::to_string(example) + " (up to " + num(worst) + " mm)");
}

/// One piece: parse what later checks need, then the per-piece checks.
Piece checkPiece(const json& object, size_t index, const InputMesh& in, double mmPerUnit,
                 double h, Coverage& coverage, Context& ctx) {
  Piece piece;
  const json* id = member(object, "id");
  const bool idOk = id && id->is_string() && !id->get<std::string>().empty();
  piece.label = idOk ? id->get<std::string>() : "pieces[" + std::to_string(index) + "]";
  const std::string& who = piece.label;
  if (!object.is_object()) {
    ctx.fail(who + ": not an object");
    return piece;
  }
  if (!idOk) ctx.fail(who + ": \"id\" is missing or not a non-empty string");

  std::vector<int> faces;
  if (readInts(object, "faces", who, 0, in.usable ? in.faces : INT32_MAX, faces, ctx)) {
    std::vector<int> sorted = faces;
    std::sort(sorted.begin(), sorted.end());
    const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    const int example = dup == sorted.end() ? -1 : *dup;
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (example >= 0)
      ctx.fail(who + ": " + std::to_string(faces.size() - sorted.size()) +
               " face id(s) listed twice, e.g. face " + std::to_string(example));
    if (in.usable)
      for (int f : sorted) ++coverage.listedBy[f];
  }
  if (member(object, "cut_outline") && !readPoints<2>(object, "cut_outline", who, piece.cut, ctx))
    piece.cut.clear();
  piece.placed = readPlacement(object, piece, ctx);

  std::vector<std::array<double, 3>> v3;
  if (!readPoints<2>(object, "vertices_2d", who, piece.v2, ctx) ||
      !readPoints<3>(object, "vertices_3d", who, v3, ctx) || v3.size() != piece.v2.size()) {
    if (v3.size() != piece.v2.size())
      ctx.fail(who + ": " + std::to_string(v3.size()) + " vertices_3d for " +
               std::to_string(piece.v2.size()) + " vertices_2d");
    piece.v2.clear();
    return piece;
  }
  const int nv = static_cast<int>(piece.v2.size());
  for (const auto& p : v3) piece.v3.emplace_back(p[0], p[1], p[2]);

  // vertices_3d = input position * mm_per_unit (DESIGN 5), no translation allowed.
  std::vector<int> source;
  const int64_t numInput = in.usable ? in.mesh.numVertices() : INT32_MAX;
  if (readInts(object, "vertex_source", who, -1, numInput, source, ctx)) {
    if (static_cast<int>(source.size()) != nv) {
      ctx.fail(who + ": " + std::to_string(source.size()) + " vertex_source entries for " +
               std::to_string(nv) + " vertices");
    } else if (in.usable && mmPerUnit > 0) {
      int off = 0, example = -1;
      double worst = 0;
      for (int v = 0; v < nv; ++v) {
        if (source[v] < 0) continue;
        const double d = (piece.v3[v] - in.mesh.positions[source[v]] * mmPerUnit).norm();
        if (!(d <= 1e-3 * ctx.lengthScale)) ++off;
        if (d > worst) worst = d, example = v;
      }
      if (off > 0)
        ctx.fail(who + ": " + std::to_string(off) +
                 " vertices_3d differ from input position * mm_per_unit, e.g. vertex " +
                 std::to_string(example) + " by " + num(worst) + " mm");
    }
  }
  std::vector<int> outline;
  const bool outlineRead = readInts(object, "outline", who, 0, nv, outline, ctx);
  if (outlineRead) piece.outline = outline;
  piece.sideCover.assign(piece.outline.size(), 0);

  std::vector<std::array<int, 3>> tris;
  if (!readTriangles(object, who, nv, tris, ctx)) return piece;
  int flipped = 0, exampleFlipped = -1;
  double area2d = 0, area3d = 0, exampleArea = 0;
  for (size_t t = 0; t < tris.size(); ++t) {
    const auto& [i, j, k] = tris[t];
    const Point2 &a = piece.v2[i], &b = piece.v2[j], &c = piece.v2[k];
    const double signed2d = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    if (orient2d(a, b, c) <= 0 && flipped++ == 0)
      exampleFlipped = static_cast<int>(t), exampleArea = signed2d;
    area2d += signed2d;
    area3d += 0.5 * (piece.v3[j] - piece.v3[i]).cross(piece.v3[k] - piece.v3[i]).norm();
  }
  if (flipped > 0)
    ctx.fail(who + ": " + std::to_string(flipped) +
             " triangle(s) not counter-clockwise in 2D, e.g. triangle " +
             std::to_string(exampleFlipped) + " (signed area " + num(exampleArea) + " mm^2)");
  coverage.area3d += area3d;
  checkTriangleFaces(object, who, tris, piece, in, mmPerUnit, coverage, ctx);
  // A piece compensated for stuffing is cut smaller on purpose, by the
  // share it declares; its area change is measured against that.
  double shrink = 1.0;
  if (const json* s = member(object, "stuffing_shrink")) {
    if (!s->is_number() || !(s->get<double>() >= 0.5 && s->get<double>() <= 1.5))
      ctx.fail(who + ": stuffing_shrink " + s->dump() + " is not a number in 0.5..1.5");
    else
      shrink = s->get<double>();
  }
  const double wanted = area3d * shrink;
  const double change = wanted > 0 ? std::fabs(area2d - wanted) / wanted : std::numeric_limits<double>::infinity();
  ctx.report.maxAreaChange = std::max(ctx.report.maxAreaChange, change);
  if (!(change <= h + 1e-9))
    ctx.fail(who + ": area change " + num(change) + " exceeds h = " + num(h) + " (2D " +
             num(area2d) + " mm^2, 3D " + num(area3d) + " mm^2" +
             (shrink != 1.0 ? ", stuffing_shrink " + num(shrink) : std::string()) + ")");

  // Degenerate pieces no cutter can cut, at any size: zero area (under
  // kZeroAreaShare of the surface) or a needle (2 area / perimeter, half
  // the width of a strip, under kNeedleShare of the surface's square root).
  const double surface = ctx.report.surfaceAreaMm2;
  if (surface > 0 && outlineRead && flipped == 0) {
    double perimeter = 0;
    for (std::size_t k = 0; k < piece.outline.size(); ++k) {
      const Point2 &a = piece.v2[piece.outline[k]], &b = piece.v2[piece.outline[(k + 1) % piece.outline.size()]];
      perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
    const double width = perimeter > 0 ? 2 * area2d / perimeter : 0;
    if (!(area2d >= kZeroAreaShare * surface))
      ctx.fail(who + ": zero-area piece: " + num(area2d) + " mm^2, under " + num(kZeroAreaShare * surface) +
               " mm^2 (" + num(kZeroAreaShare) + " of the surface)");
    else if (!(width >= kNeedleShare * std::sqrt(surface)))
      ctx.fail(who + ": needle piece: 2 area / perimeter " + num(width) + " mm (" + num(area2d) + " mm^2, " +
               num(perimeter) + " mm around), under " + num(kNeedleShare * std::sqrt(surface)) + " mm");
  }

  const auto boundary = checkDisk(tris, nv, who, ctx);
  if (outlineRead) checkOutline(piece, boundary, ctx);
  return piece;
}

void checkCoverage(const Coverage& coverage, const InputMesh& in, double mmPerUnit,
                   Context& ctx) {
  int missing = 0, exampleMissing = -1, extra = 0, exampleExtra = -1;
  for (int f = 0; f < in.faces; ++f) {
    if (coverage.listedBy[f] == 0 && missing++ == 0) exampleMissing = f;
    // A polygon of k triangles may be split by seams along its diagonals;
    // with triangle_faces, a face split by a straightened seam is in each
    // piece that has a part of it, and its area tells whether it is whole.
    if (!coverage.perTriangle && coverage.listedBy[f] > std::max(1, in.trianglesOfFace[f]) && extra++ == 0)
      exampleExtra = f;
  }
  if (coverage.perTriangle && mmPerUnit > 0) {
    int wrong = 0, example = -1;
    double worst = 0;
    for (int f = 0; f < in.faces; ++f) {
      const double want = in.faceArea[f] * mmPerUnit * mmPerUnit;
      const double rel = std::fabs(coverage.areaOfFace[f] - want) / std::max(want, 1e-12);
      // JSON rounds coordinates to 1e-6 mm.
      if (!(std::fabs(coverage.areaOfFace[f] - want) <= 1e-4 * want + 1e-8 * ctx.lengthScale * ctx.lengthScale) &&
          wrong++ == 0)
        example = f, worst = rel;
    }
    if (wrong > 0)
      ctx.fail("coverage: " + std::to_string(wrong) + " input face(s) not covered exactly once by the pieces' triangles, e.g. face " +
               std::to_string(example) + " (area off by " + num(100 * worst) + " %)");
  }
  if (missing > 0)
    ctx.fail("coverage: " + std::to_string(missing) + " of " + std::to_string(in.faces) +
             " input faces are in no piece, e.g. face " + std::to_string(exampleMissing));
  if (extra > 0)
    ctx.fail("coverage: " + std::to_string(extra) +
             " input face(s) are in more than one piece, e.g. face " +
             std::to_string(exampleExtra) + " (in " +
             std::to_string(coverage.listedBy[exampleExtra]) + " pieces)");
  if (mmPerUnit > 0) {
    const double surface = ctx.report.surfaceAreaMm2;
    const double rel = surface > 0 ? std::fabs(coverage.area3d - surface) / surface : 0;
    if (!(rel <= 0.01))
      ctx.fail("coverage: the pieces' 3D area " + num(coverage.area3d) +
               " mm^2 differs from the input surface " + num(surface) + " mm^2 by " +
               num(100 * rel) + " %");
  }
}

}  // namespace

PatternReport checkPattern(const nlohmann::json& pattern, const std::string& inputMeshPath) {
  PatternReport report;
  Context ctx{report};
  if (!pattern.is_object()) {
    ctx.fail("pattern: the document is not a JSON object (1 document)");
    return report;
  }
  const InputMesh in = loadInput(inputMeshPath, ctx);
  checkHeader(pattern, in, ctx);
  const json* source = member(pattern, "source");
  const json* scale = source ? member(*source, "mm_per_unit") : nullptr;
  double mmPerUnit = 0;
  if (!scale || !asFinite(*scale, mmPerUnit) || !(mmPerUnit > 0)) {
    ctx.fail("source.mm_per_unit: missing or not a positive number");
    mmPerUnit = 0;  // skip the checks that need it
  }
  double h = 0.05;
  const json* parameters = member(pattern, "parameters");
  const json* hj = parameters ? member(*parameters, "h") : nullptr;
  if (hj && (!asFinite(*hj, h) || h < 0)) {
    ctx.fail("parameters.h: not a non-negative number; using 0.05");
    h = 0.05;
  }
  if (in.usable) {
    report.surfaceAreaMm2 = in.area * mmPerUnit * mmPerUnit;
    if (in.diagonal > 0) ctx.lengthScale = in.diagonal * (mmPerUnit > 0 ? mmPerUnit : 1);
  }

  std::vector<Piece> pieces;
  const json* piecesJson = member(pattern, "pieces");
  if (!piecesJson || !piecesJson->is_array() || piecesJson->empty()) {
    ctx.fail("pieces: missing, not an array or empty (0 pieces)");
  } else {
    Coverage coverage;
    coverage.listedBy.assign(in.faces, 0);
    coverage.areaOfFace.assign(in.faces, 0.0);
    for (size_t i = 0; i < piecesJson->size(); ++i)
      pieces.push_back(checkPiece((*piecesJson)[i], i, in, mmPerUnit, h, coverage, ctx));
    report.pieces = static_cast<int>(pieces.size());
    if (in.usable) checkCoverage(coverage, in, mmPerUnit, ctx);
  }
  checkSeams(pattern, pieces, ctx);
  checkPlacement(pieces, ctx);
  checkSheets(pattern, pieces, ctx);
  return report;
}

}  // namespace plush::check
