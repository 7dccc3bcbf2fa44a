// OFF reader: OFF, COFF, NOFF, STOFF (and their combinations such as STCNOFF).
//
// Layout: keyword line (optional, may also carry the counts: "OFF 8 6 0"),
// "nv nf [ne]", nv vertex lines "x y z [nx ny nz] [r g b [a]] [s t]", nf face
// lines "n i0 .. i(n-1) [colour]". Comments start with '#'. The reader is line
// based: every vertex and every face is one line, as all common writers do.
#include "mesh/ReaderSupport.h"

namespace plush::detail {
namespace {

struct OffLayout {
  bool texture = false;  // "ST": s t after the colour
  bool colour = false;   // "C": vertex colour after the normal
  bool normal = false;   // "N": nx ny nz after the position
};

enum class Keyword { NotKeyword, Supported, Unsupported };

// Recognises [ST][C][N][4][n]OFF (case matters: "nOFF" differs from "NOFF").
Keyword parseKeyword(std::string_view tok, OffLayout& layout) {
  if (tok == "off") return Keyword::Supported;
  if (tok.size() < 3 || tok.substr(tok.size() - 3) != "OFF") return Keyword::NotKeyword;
  std::string_view prefix = tok.substr(0, tok.size() - 3);
  OffLayout l;
  bool unsupported = false;
  auto take = [&prefix](std::string_view p) {
    if (prefix.substr(0, p.size()) != p) return false;
    prefix.remove_prefix(p.size());
    return true;
  };
  l.texture = take("ST");
  l.colour = take("C");
  l.normal = take("N");
  if (take("4")) unsupported = true;  // homogeneous coordinates
  if (take("n")) unsupported = true;  // n-dimensional vertices
  if (!prefix.empty()) return Keyword::NotKeyword;
  layout = l;
  return unsupported ? Keyword::Unsupported : Keyword::Supported;
}

// Next line with content (comments removed), split into tokens.
bool nextContentLine(LineCursor& cursor, std::vector<std::string_view>& tokens) {
  std::string_view line;
  while (cursor.next(line)) {
    splitTokens(stripComment(line), tokens);
    if (!tokens.empty()) return true;
  }
  return false;
}

ColourKey colourFromTokens(const std::vector<std::string_view>& tokens, size_t first, size_t count,
                           std::string_view name, int64_t line, const Where& where) {
  ColourKey key;
  for (size_t k = 0; k < count && k < 4; ++k) {
    const std::string_view tok = tokens[first + k];
    const double v = readDouble(tok, name, line, where);
    key.c[k] = colourComponentKey(v, looksLikeInteger(tok));
  }
  return key;
}

}  // namespace

TriMesh readOff(std::string_view bytes, std::string_view name) {
  LineCursor cursor(bytes);
  std::vector<std::string_view> tokens;
  OffLayout layout;

  // ---- header: keyword line(s), then the counts ----
  if (!nextContentLine(cursor, tokens)) fail(name, "no OFF header (the file has only comments)");
  size_t countsStart = 0;
  for (;;) {
    const Keyword kw = parseKeyword(tokens[0], layout);
    if (kw == Keyword::NotKeyword) break;
    if (kw == Keyword::Unsupported)
      failAtLine(name, cursor.lineNumber(),
                 "unsupported OFF variant " + quoteToken(tokens[0]) + " (4D or nD vertices)");
    if (tokens.size() > 1 && tokens[1] == "BINARY")
      failAtLine(name, cursor.lineNumber(), "binary OFF is not supported");
    if (tokens.size() > 1) {
      countsStart = 1;
      break;
    }
    if (!nextContentLine(cursor, tokens))
      fail(name, "truncated: the file ends after the OFF keyword");
  }
  const int64_t headerLine = cursor.lineNumber();
  const size_t numCounts = tokens.size() - countsStart;
  if (numCounts < 2 || numCounts > 3) {
    const std::string_view shown = tokens[countsStart];
    failAtLine(name, headerLine,
               "expected the OFF keyword or the counts 'vertices faces edges', found " +
                   quoteToken(shown));
  }
  const int64_t nv = readInt64(tokens[countsStart], name, headerLine, {"vertex count"});
  const int64_t nf = readInt64(tokens[countsStart + 1], name, headerLine, {"face count"});
  if (numCounts == 3) readInt64(tokens[countsStart + 2], name, headerLine, {"edge count"});
  if (nv < 0 || nf < 0) failAtLine(name, headerLine, "negative vertex or face count");

  // A number takes at least 2 bytes (digit + separator): the remaining bytes
  // bound how many vertices/faces can really follow, whatever the header says.
  const size_t minVertexBytes = 6, minFaceBytes = 8;
  if (nv > kMaxElements && static_cast<uint64_t>(nv) <= cursor.remainingBytes() / minVertexBytes)
    fail(name, "too many vertices (" + std::to_string(nv) + ")");

  TriMesh mesh;
  mesh.positions.reserve(cappedReserve(nv, cursor.remainingBytes(), minVertexBytes));

  // ---- vertices ----
  const size_t colourStart = 3 + (layout.normal ? 3 : 0);
  const size_t fixedNumbers = colourStart + (layout.texture ? 2 : 0);
  LabelNumbering<ColourKey> vertexColours;
  std::vector<int> vertexColourId;
  for (int64_t i = 0; i < nv; ++i) {
    if (!nextContentLine(cursor, tokens)) failTruncated(name, nv, i, "vertices");
    const int64_t line = cursor.lineNumber();
    const Where where{"vertex", i};
    if (tokens.size() < fixedNumbers) {
      if (cursor.atEnd()) failTruncated(name, nv, i, "vertices");
      failAtLine(name, line,
                 where.str() + " has " + std::to_string(tokens.size()) + " numbers, expected " +
                     std::to_string(fixedNumbers));
    }
    double xyz[3];
    for (size_t k = 0; k < tokens.size(); ++k) {
      const double v = readDouble(tokens[k], name, line, where);
      if (k < 3) xyz[k] = v;
    }
    mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    if (layout.colour) {
      const size_t numColour = tokens.size() - fixedNumbers;
      if (numColour != 0 && numColour != 1 && numColour != 3 && numColour != 4)
        failAtLine(name, line,
                   where.str() + " has " + std::to_string(numColour) +
                       " colour values (expected 1, 3 or 4)");
      vertexColourId.push_back(
          vertexColours.idOf(colourFromTokens(tokens, colourStart, numColour, name, line, where)));
    }
  }

  // ---- faces ----
  FaceBuilder faces(mesh, name);
  LabelNumbering<ColourKey> faceColours;
  bool anyFaceColour = false;
  std::vector<int64_t> corners;
  const size_t reserveFaces = cappedReserve(nf, cursor.remainingBytes(), minFaceBytes);
  mesh.triangles.reserve(reserveFaces);
  mesh.sourceFace.reserve(reserveFaces);
  mesh.faceLabel.reserve(reserveFaces);
  for (int64_t f = 0; f < nf; ++f) {
    if (!nextContentLine(cursor, tokens)) failTruncated(name, nf, f, "faces");
    const int64_t line = cursor.lineNumber();
    const Where where{"face", f};
    const int64_t n = readInt64(tokens[0], name, line, {"face", f, "vertex count"});
    if (n < 3)
      failAtLine(name, line,
                 where.str() + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (static_cast<uint64_t>(n) > tokens.size() - 1) {
      if (cursor.atEnd()) failTruncated(name, nf, f, "faces");
      failAtLine(name, line,
                 where.str() + " declares " + std::to_string(n) + " vertices but lists " +
                     std::to_string(tokens.size() - 1));
    }
    corners.clear();
    for (int64_t k = 0; k < n; ++k)
      corners.push_back(readInt64(tokens[1 + k], name, line, {"face", f, "vertex index"}));
    // Anything after the indices is the face colour: an index into a colour
    // map (1 value) or r g b [a].
    const size_t numColour = tokens.size() - 1 - static_cast<size_t>(n);
    if (numColour != 0 && numColour != 1 && numColour != 3 && numColour != 4)
      failAtLine(name, line,
                 where.str() + " has " + std::to_string(numColour) +
                     " values after its vertex indices (expected a colour: 1, 3 or 4 values)");
    anyFaceColour = anyFaceColour || numColour > 0;
    const int label = faceColours.idOf(
        colourFromTokens(tokens, 1 + static_cast<size_t>(n), numColour, name, line, where));
    faces.addPolygon(corners.data(), corners.size(), label);
  }
  // Whatever follows (edges, trailing comments) is not needed.

  faces.checkIndices(mesh.numVertices());
  // Face colours were numbered in face order as they came (all faces share
  // label 0 when none has a colour); vertex colours only count without them.
  if (!anyFaceColour && layout.colour) labelsFromVertexColours(mesh, vertexColourId);
  return mesh;
}

}  // namespace plush::detail
