#include "simulate/ReadPattern.h"

#include "util/JsonDepth.h"

#include "mesh/Errors.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace plush {
namespace {

using nlohmann::json;

// Every refusal names the file and where in it the problem is.
struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InvalidInput(file + ": " + where + ": " + what);
  }

  const json& member(const json& object, const char* key, const std::string& where) const {
    if (!object.is_object()) fail(where, "not an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("\"") + key + "\" is missing");
    return *it;
  }

  const json& array(const json& object, const char* key, const std::string& where) const {
    const json& a = member(object, key, where);
    if (!a.is_array()) fail(where, std::string("\"") + key + "\" is not an array");
    return a;
  }

  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "not a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    return v;
  }

  int integer(const json& value, const std::string& where) const {
    if (!value.is_number_integer()) fail(where, "not an integer");
    const auto v = value.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) fail(where, "out of range");
    return static_cast<int>(v);
  }

  std::string text(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "not a string");
    return value.get<std::string>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> point(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != N) fail(where, "not a list of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> p;
    for (int k = 0; k < N; ++k) p[k] = number(value[k], where);
    return p;
  }
};

PatternPiece readPiece(const Reader& r, const json& j, const std::string& where) {
  PatternPiece piece;
  piece.id = r.text(r.member(j, "id", where), where + ".id");
  const std::string at = where + " (" + piece.id + ")";
  if (const auto name = j.find("name"); name != j.end() && name->is_string()) piece.name = name->get<std::string>();
  if (const auto mirror = j.find("mirror_of"); mirror != j.end() && mirror->is_string())
    piece.mirrorOf = mirror->get<std::string>();
  const json& v2 = r.array(j, "vertices_2d", at);
  const json& v3 = r.array(j, "vertices_3d", at);
  if (v2.size() != v3.size())
    r.fail(at, "vertices_2d has " + std::to_string(v2.size()) + " vertices but vertices_3d " +
                   std::to_string(v3.size()));
  for (std::size_t k = 0; k < v2.size(); ++k) {
    piece.vertices2d.push_back(r.point<2>(v2[k], at + ".vertices_2d[" + std::to_string(k) + "]"));
    piece.vertices3d.push_back(r.point<3>(v3[k], at + ".vertices_3d[" + std::to_string(k) + "]"));
  }
  const int n = static_cast<int>(piece.vertices2d.size());
  const json& tris = r.array(j, "triangles", at);
  if (tris.empty()) r.fail(at, "has no triangles");
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const std::string w = at + ".triangles[" + std::to_string(t) + "]";
    if (!tris[t].is_array() || tris[t].size() != 3) r.fail(w, "not three vertex indices");
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      tri[c] = r.integer(tris[t][c], w);
      if (tri[c] < 0 || tri[c] >= n)
        r.fail(w, "vertex " + std::to_string(tri[c]) + " out of range 0.." + std::to_string(n - 1));
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) r.fail(w, "names a vertex twice");
    piece.triangles.push_back(tri);
  }
  const json& outline = r.array(j, "outline", at);
  if (outline.size() < 3) r.fail(at, "outline has fewer than 3 vertices");
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const std::string w = at + ".outline[" + std::to_string(k) + "]";
    const int v = r.integer(outline[k], w);
    if (v < 0 || v >= n) r.fail(w, "vertex " + std::to_string(v) + " out of range 0.." + std::to_string(n - 1));
    piece.outline.push_back(v);
  }
  if (const auto grain = j.find("grain"); grain != j.end()) {
    const Eigen::Vector2d g = r.point<2>(*grain, at + ".grain");
    if (g.norm() < 1e-9) r.fail(at + ".grain", "has no direction");
    piece.grain = g.normalized();
  }
  return piece;
}

PatternSeam readSeam(const Reader& r, const json& j, const std::string& where,
                     const std::map<std::string, int>& pieceIndex, const std::vector<PatternPiece>& pieces) {
  PatternSeam seam;
  seam.id = r.text(r.member(j, "id", where), where + ".id");
  const std::string at = where + " (" + seam.id + ")";
  if (const auto type = j.find("type"); type != j.end() && type->is_string()) seam.type = type->get<std::string>();
  if (const auto length = j.find("length_3d"); length != j.end() && length->is_number())
    seam.length3d = length->get<double>();
  const json& sides = r.array(j, "sides", at);
  if (sides.size() != 2) r.fail(at, "has " + std::to_string(sides.size()) + " sides, a seam sews two");
  for (std::size_t k = 0; k < sides.size(); ++k) {
    const std::string w = at + ".sides[" + std::to_string(k) + "]";
    PatternSeamSide side;
    const std::string id = r.text(r.member(sides[k], "piece", w), w + ".piece");
    const auto it = pieceIndex.find(id);
    if (it == pieceIndex.end()) r.fail(w, "names piece \"" + id + "\", which the pattern does not have");
    side.piece = it->second;
    const int n = static_cast<int>(pieces[side.piece].outline.size());
    side.outlineFrom = r.integer(r.member(sides[k], "outline_from", w), w + ".outline_from");
    side.outlineTo = r.integer(r.member(sides[k], "outline_to", w), w + ".outline_to");
    for (const int position : {side.outlineFrom, side.outlineTo})
      if (position < 0 || position >= n)
        r.fail(w, "outline position " + std::to_string(position) + " out of range 0.." + std::to_string(n - 1) +
                      " (the outline of " + id + ")");
    if (const auto length = sides[k].find("length_2d"); length != sides[k].end() && length->is_number())
      side.length2d = length->get<double>();
    if (const auto reversed = sides[k].find("reversed"); reversed != sides[k].end() && reversed->is_boolean())
      side.reversed = reversed->get<bool>();
    seam.sides.push_back(side);
  }
  return seam;
}

}  // namespace

Pattern readPatternJson(const std::string& text, const std::string& name) {
  const Reader r{name};
  checkJsonDepth(text, name, "a pattern file");  // before parsing, which takes memory by the level
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InvalidInput(name + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object()) r.fail("the top level", "not an object");
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || *format != "plushlab-pattern")
    r.fail("format", "not a PlushLab pattern (\"format\" is " + (format == j.end() ? std::string("missing") : format->dump()) +
                         ", expected \"plushlab-pattern\")");
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() || version->get<std::int64_t>() != 1)
    r.fail("version", (version == j.end() ? std::string("missing") : version->dump()) +
                          ", this reader knows version 1 only");
  if (const auto units = j.find("units"); units != j.end() && (!units->is_string() || *units != "mm"))
    r.fail("units", units->dump() + ", expected \"mm\"");

  Pattern pattern;
  if (const auto source = j.find("source"); source != j.end() && source->is_object()) {
    if (const auto mesh = source->find("mesh"); mesh != source->end() && mesh->is_string())
      pattern.meshName = mesh->get<std::string>();
    if (const auto v = source->find("vertices"); v != source->end() && v->is_number_integer())
      pattern.inputVertices = v->get<int>();
    if (const auto f = source->find("faces"); f != source->end() && f->is_number_integer())
      pattern.inputFaces = f->get<int>();
    if (const auto s = source->find("mm_per_unit"); s != source->end() && s->is_number())
      pattern.mmPerUnit = s->get<double>();
  }
  const json& pieces = r.array(j, "pieces", "the top level");
  if (pieces.empty()) r.fail("pieces", "the pattern has no pieces");
  std::map<std::string, int> pieceIndex;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    pattern.pieces.push_back(readPiece(r, pieces[k], "pieces[" + std::to_string(k) + "]"));
    if (!pieceIndex.emplace(pattern.pieces.back().id, static_cast<int>(k)).second)
      r.fail("pieces[" + std::to_string(k) + "]", "id \"" + pattern.pieces.back().id + "\" is used twice");
  }
  const json& seams = r.array(j, "seams", "the top level");
  for (std::size_t k = 0; k < seams.size(); ++k)
    pattern.seams.push_back(readSeam(r, seams[k], "seams[" + std::to_string(k) + "]", pieceIndex, pattern.pieces));
  if (const auto layout = j.find("layout"); layout != j.end() && layout->is_object())
    if (const auto size = layout->find("size_mm"); size != layout->end() && size->is_number())
      pattern.layout.sizeMm = size->get<double>();
  return pattern;
}

Pattern readPatternFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return readPatternJson(text.str(), path);
}

}  // namespace plush
