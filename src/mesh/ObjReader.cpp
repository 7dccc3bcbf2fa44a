// Wavefront OBJ reader: "v", "f" (a, a/b, a//c, a/b/c, negative = relative),
// "usemtl" and "g" for labels. Texture coordinates, normals, objects,
// smoothing groups, lines, points and free-form statements are ignored.
//
// Label rule: if the file has any "usemtl", faces are labelled by their
// material (faces before the first usemtl share the "no material" label);
// otherwise by their "g" group. Materials are what a texture/fabric is tied
// to, groups are only the fallback for files that have no materials.
#include "mesh/ReaderSupport.h"

namespace plush::detail {
namespace {

// Statement names such as "vt", "mtllib" or "curv2": unknown ones of this
// shape are ignored, anything else (binary junk) is an error.
bool isPlainWord(std::string_view s) {
  if (s.empty()) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (!letter && !(digit && i > 0)) return false;
  }
  return true;
}

// The text after the keyword, e.g. a material name that may contain spaces.
std::string restOfLine(std::string_view line, const std::vector<std::string_view>& tokens) {
  if (tokens.size() < 2) return std::string();
  const size_t start = static_cast<size_t>(tokens[1].data() - line.data());
  return std::string(trim(line.substr(start)));
}

// The vertex part of "a", "a/b", "a//c" or "a/b/c"; the texture and normal
// parts must be empty or integers but are not used.
int64_t vertexPartOf(std::string_view corner, std::string_view name, int64_t line, int64_t face) {
  std::string_view parts[3];
  size_t numParts = 0;
  for (size_t start = 0;;) {
    const size_t slash = corner.find('/', start);
    const size_t length = slash == std::string_view::npos ? slash : slash - start;
    if (numParts < 3) parts[numParts] = corner.substr(start, length);
    ++numParts;
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  int64_t v = 0, unused = 0;
  bool ok = numParts <= 3 && parseInt64(parts[0], v);
  for (size_t i = 1; ok && i < numParts; ++i) ok = parts[i].empty() || parseInt64(parts[i], unused);
  if (!ok)
    failAtLine(name, line,
               "cannot read " + quoteToken(corner) + " as a vertex reference (face " +
                   std::to_string(face) + ")");
  return v;
}

}  // namespace

TriMesh readObj(std::string_view bytes, std::string_view name) {
  TriMesh mesh;
  FaceBuilder faces(mesh, name);
  LineCursor cursor(bytes);
  std::vector<std::string_view> tokens;
  std::vector<int64_t> corners;
  std::vector<int64_t> polygonLines;  // line of each face, for messages
  std::vector<int> groupLabel;        // per triangle, used when there is no usemtl

  LabelNumbering<std::string> materials, groups;
  std::string material, group;        // "" before the first usemtl / g
  int materialId = -1, groupId = -1;  // cached ids of the current names, -1: look up
  bool sawUsemtl = false;

  std::string_view line;
  while (cursor.next(line)) {
    // The keyword and three values are all a line needs to keep: the rest of
    // a long line is walked, not split.
    const std::string_view content = stripComment(line);
    if (splitTokens(content, tokens, 4) == 0) continue;
    const int64_t lineNo = cursor.lineNumber();
    const std::string_view keyword = tokens[0];

    if (keyword == "v") {
      if (tokens.size() < 4)
        failAtLine(
            name, lineNo,
            "vertex " + std::to_string(mesh.positions.size()) + " has fewer than 3 coordinates");
      if (mesh.positions.size() >= static_cast<size_t>(kMaxElements))
        fail(name, "too many vertices");
      const Where where{"vertex", static_cast<int64_t>(mesh.positions.size())};
      double xyz[3];
      for (int k = 0; k < 3; ++k) xyz[k] = readDouble(tokens[k + 1], name, lineNo, where);
      // Also checks the optional w or r g b values, which are not used.
      checkNumbers(content, offsetAfter(content, tokens[3]), name, lineNo, where);
      mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f" || keyword == "fo") {
      const int64_t face = faces.polygonCount();
      const int64_t verticesSoFar = static_cast<int64_t>(mesh.positions.size());
      corners.clear();
      TokenCursor corner(content, offsetAfter(content, keyword), lineNo);
      for (std::string_view token; corner.next(token);) {
        const int64_t v = vertexPartOf(token, name, lineNo, face);
        if (v == 0)
          failAtLine(name, lineNo,
                     "face " + std::to_string(face) + " uses vertex index 0 (OBJ counts from 1)");
        if (v < 0) {
          // Relative: -1 is the last vertex defined so far.
          if (v < -verticesSoFar)
            failAtLine(name, lineNo,
                       "face " + std::to_string(face) + " uses relative index " +
                           std::to_string(v) + " but only " + std::to_string(verticesSoFar) +
                           " vertices precede it");
          corners.push_back(verticesSoFar + v);
        } else {
          corners.push_back(v - 1);  // checked once all vertices are known
        }
      }
      if (corners.size() < 3)
        failAtLine(name, lineNo,
                   "face " + std::to_string(face) + " has " + std::to_string(corners.size()) +
                       " vertices (at least 3 needed)");
      if (materialId < 0) materialId = materials.idOf(material);
      if (groupId < 0) groupId = groups.idOf(group);
      faces.addPolygon(corners.data(), corners.size(), materialId);
      polygonLines.push_back(lineNo);
      groupLabel.insert(groupLabel.end(), corners.size() - 2, groupId);
    } else if (keyword == "usemtl") {
      material = restOfLine(line, tokens);
      materialId = -1;
      sawUsemtl = true;
    } else if (keyword == "g") {
      group = restOfLine(line, tokens);
      groupId = -1;
    } else if (!isPlainWord(keyword)) {
      failAtLine(name, lineNo, "unrecognised line starting with " + quoteToken(keyword));
    }
    // Other statements (vt, vn, o, s, mtllib, l, p, curv, ...) are not needed.
  }

  faces.checkIndices(mesh.numVertices(), "face", &polygonLines, /*oneBased=*/true);
  if (!sawUsemtl) mesh.faceLabel = std::move(groupLabel);
  return mesh;
}

}  // namespace plush::detail
