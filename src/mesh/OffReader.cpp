// OFF reader: OFF, COFF, NOFF, STOFF (and their combinations such as STCNOFF).
//
// Layout: keyword line (optional, may also carry the counts: "OFF 8 6 0"),
// "nv nf [ne]", nv vertex lines "x y z [nx ny nz] [r g b [a]] [s t]", nf face
// lines "n i0 .. i(n-1) [colour]". Comments start with '#'. Every vertex and
// every face is one line, as all common writers do, unless the header line
// goes on with the data: then all is whitespace-separated (see OffBody).
#include "mesh/ReaderSupport.h"

#include <algorithm>
#include <optional>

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

// Next line with content: comments removed, not blank.
bool nextContentLine(LineCursor& cursor, std::string_view& content) {
  std::string_view line;
  while (cursor.next(line)) {
    content = stripComment(line);
    if (!isBlank(content)) return true;
  }
  return false;
}

ColourKey colourFromTokens(const std::string_view* tokens, size_t count, std::string_view name,
                           int64_t line, const Where& where) {
  ColourKey key;
  for (size_t k = 0; k < count && k < 4; ++k) {
    const double v = readDouble(tokens[k], name, line, where);
    key.c[k] = colourComponentKey(v, looksLikeInteger(tokens[k]));
  }
  return key;
}

// A vertex keeps at most x y z, a normal, a colour and texture coordinates.
constexpr size_t kVertexValues = 12;
// After a face's indices: a colour of 1, 3 or 4 values.
constexpr size_t kColourValues = 4;

// Reads the data after the header: nv vertices, then nf faces. Two layouts:
// one element per line, where a line may end in optional values (a colour),
// or, when the header line goes on with the data ("OFF 4 4 0 0 0 0 ..."),
// whitespace-separated values of a fixed count per element (Geomview's
// definition: a COFF vertex has r g b a, a face no colour).
class OffBody {
 public:
  OffBody(std::string_view bytes, std::string_view name, const OffLayout& layout, TriMesh& mesh)
      : bytes_(bytes), name_(name), layout_(layout), mesh_(mesh), faces_(mesh, name) {}

  void read(LineCursor& lines, int64_t nv, int64_t nf, size_t packedStart, int64_t packedLine) {
    packed_ = packedStart != std::string_view::npos;
    if (packed_) {
      values_.emplace(bytes_, packedStart, packedLine, '#');
    } else {
      lines_ = &lines;
    }
    const size_t remaining = packed_ ? values_->remainingBytes() : lines.remainingBytes();
    mesh_.positions.reserve(cappedReserve(nv, remaining, kMinVertexBytes));
    for (int64_t i = 0; i < nv; ++i) readVertex(i, nv);
    const size_t reserveFaces = cappedReserve(nf, remaining, kMinFaceBytes);
    mesh_.triangles.reserve(reserveFaces);
    mesh_.sourceFace.reserve(reserveFaces);
    mesh_.faceLabel.reserve(reserveFaces);
    for (int64_t f = 0; f < nf; ++f) readFace(f, nf);
    // Whatever follows (edges, trailing comments) is not needed.
    faces_.checkIndices(mesh_.numVertices());
    // Face colours were numbered in face order as they came (all faces share
    // label 0 when none has a colour); vertex colours only count without them.
    if (!anyFaceColour_ && layout_.colour) labelsFromVertexColours(mesh_, vertexColourId_);
  }

  // A number takes at least 2 bytes (digit + separator): the remaining bytes
  // bound how many vertices/faces can really follow, whatever the header says.
  static constexpr size_t kMinVertexBytes = 6, kMinFaceBytes = 8;

 private:
  size_t colourStart() const { return 3 + (layout_.normal ? 3 : 0); }
  size_t fixedVertexValues() const { return colourStart() + (layout_.texture ? 2 : 0); }

  // One element per line: the next element's line and a cursor on its
  // tokens; false at the end of the file.
  bool nextLine(int64_t& line) {
    if (!nextContentLine(*lines_, content_)) return false;
    line = lines_->lineNumber();
    cursor_.emplace(content_, 0, line);
    return true;
  }
  // The element's tokens: its line's, or (packed) those of the data.
  TokenCursor& tokens() { return packed_ ? *values_ : *cursor_; }
  bool atEnd() const { return packed_ ? values_->remainingBytes() == 0 : lines_->atEnd(); }
  // The next token of the element, or fails as truncated / short.
  template <class ShortLine>
  std::string_view take(int64_t declared, int64_t index, const char* plural, const ShortLine& shortLine,
                        size_t found) {
    std::string_view token;
    if (tokens().next(token)) return token;
    if (packed_ || atEnd()) failTruncated(name_, declared, index, plural);
    shortLine(found);
    return token;
  }

  void readVertex(int64_t i, int64_t nv) {
    int64_t line = 0;
    if (!packed_ && !nextLine(line)) failTruncated(name_, nv, i, "vertices");
    const Where where{"vertex", i};
    const size_t fixed = fixedVertexValues();
    const size_t count = packed_ ? fixed + (layout_.colour ? 4 : 0) : 0;
    std::string_view values[kVertexValues];
    size_t n = 0;
    auto shortLine = [&](size_t found) {
      failAtLine(name_, line,
                 where.str() + " has " + std::to_string(found) + " numbers, expected " + std::to_string(fixed));
    };
    if (packed_) {
      for (; n < count; ++n) values[n] = take(nv, i, "vertices", shortLine, n);
      line = values_->lineNumber();
    } else {
      std::string_view token;
      while (n < kVertexValues && cursor_->next(token)) values[n++] = token;
    }
    for (size_t k = 0; k < n; ++k) readDouble(values[k], name_, line, where);
    if (!packed_) {
      // More numbers than any layout has: checked, not kept.
      const size_t total = n + checkNumbers(content_, n == 0 ? 0 : offsetAfter(content_, values[n - 1]), name_,
                                            line, where);
      if (n < fixed) {
        if (lines_->atEnd()) failTruncated(name_, nv, i, "vertices");
        shortLine(n);
      }
      if (layout_.colour) {
        const size_t numColour = total - fixed;
        if (numColour != 0 && numColour != 1 && numColour != 3 && numColour != 4)
          failAtLine(name_, line,
                     where.str() + " has " + std::to_string(numColour) + " colour values (expected 1, 3 or 4)");
      }
    }
    double xyz[3];
    for (int k = 0; k < 3; ++k) xyz[k] = readDouble(values[k], name_, line, where);
    mesh_.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    if (layout_.colour) {
      const size_t numColour = std::min(n - fixed, kColourValues);
      vertexColourId_.push_back(
          vertexColours_.idOf(colourFromTokens(values + colourStart(), numColour, name_, line, where)));
    }
  }

  void readFace(int64_t f, int64_t nf) {
    int64_t line = 0;
    if (!packed_ && !nextLine(line)) failTruncated(name_, nf, f, "faces");
    const Where where{"face", f};
    auto never = [](size_t) {};
    const std::string_view first = take(nf, f, "faces", never, 0);
    if (packed_) line = values_->lineNumber();
    const int64_t n = readInt64(first, name_, line, {"face", f, "vertex count"});
    if (n < 3)
      failAtLine(name_, line, where.str() + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    auto shortLine = [&](size_t found) {
      failAtLine(name_, line,
                 where.str() + " declares " + std::to_string(n) + " vertices but lists " + std::to_string(found));
    };
    corners_.clear();
    for (int64_t k = 0; k < n; ++k)
      corners_.push_back(readInt64(take(nf, f, "faces", shortLine, static_cast<size_t>(k)), name_, line,
                                   {"face", f, "vertex index"}));
    // Anything after the indices on the face's line is its colour: an index
    // into a colour map (1 value) or r g b [a]. Packed faces have none.
    std::string_view colour[kColourValues];
    size_t numColour = 0;
    if (!packed_) {
      std::string_view token;
      while (cursor_->next(token)) {
        if (numColour < kColourValues) colour[numColour] = token;
        ++numColour;
      }
    }
    if (numColour != 0 && numColour != 1 && numColour != 3 && numColour != 4)
      failAtLine(name_, line,
                 where.str() + " has " + std::to_string(numColour) +
                     " values after its vertex indices (expected a colour: 1, 3 or 4 values)");
    anyFaceColour_ = anyFaceColour_ || numColour > 0;
    const int label = faceColours_.idOf(colourFromTokens(colour, numColour, name_, line, where));
    faces_.addPolygon(corners_.data(), corners_.size(), label);
  }

  std::string_view bytes_, name_;
  OffLayout layout_;
  TriMesh& mesh_;
  FaceBuilder faces_;
  bool packed_ = false;
  LineCursor* lines_ = nullptr;            // one element per line
  std::string_view content_;               // the element's line
  std::optional<TokenCursor> cursor_;      // its tokens
  std::optional<TokenCursor> values_;      // packed: the tokens of the data
  std::vector<int64_t> corners_;
  LabelNumbering<ColourKey> vertexColours_, faceColours_;
  std::vector<int> vertexColourId_;
  bool anyFaceColour_ = false;
};

}  // namespace

TriMesh readOff(std::string_view bytes, std::string_view name) {
  LineCursor cursor(bytes);
  std::vector<std::string_view> tokens;
  std::string_view content;
  OffLayout layout;

  // ---- header: keyword line(s), then the counts, maybe the data too ----
  constexpr size_t kKept = 5;  // keyword, three counts, the first value after them
  if (!nextContentLine(cursor, content)) fail(name, "no OFF header (the file has only comments)");
  size_t numTokens = splitTokens(content, tokens, kKept);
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
    if (!nextContentLine(cursor, content)) fail(name, "truncated: the file ends after the OFF keyword");
    numTokens = splitTokens(content, tokens, kKept);
  }
  const int64_t headerLine = cursor.lineNumber();
  const size_t numCounts = numTokens - countsStart;
  if (numCounts < 2) {
    const std::string_view shown = tokens[countsStart];
    failAtLine(name, headerLine,
               "expected the OFF keyword or the counts 'vertices faces edges', found " + quoteToken(shown));
  }
  const int64_t nv = readInt64(tokens[countsStart], name, headerLine, {"vertex count"});
  const int64_t nf = readInt64(tokens[countsStart + 1], name, headerLine, {"face count"});
  if (numCounts >= 3) readInt64(tokens[countsStart + 2], name, headerLine, {"edge count"});
  if (nv < 0 || nf < 0) failAtLine(name, headerLine, "negative vertex or face count");
  // OFF is whitespace-separated: values after the three counts are the data.
  const size_t packedStart =
      numCounts > 3 ? static_cast<size_t>(tokens[countsStart + 2].data() + tokens[countsStart + 2].size() -
                                          bytes.data())
                    : std::string_view::npos;

  if (nv > kMaxElements && static_cast<uint64_t>(nv) <= cursor.remainingBytes() / OffBody::kMinVertexBytes)
    fail(name, "too many vertices (" + std::to_string(nv) + ")");

  TriMesh mesh;
  OffBody body(bytes, name, layout, mesh);
  body.read(cursor, nv, nf, packedStart, headerLine);
  return mesh;
}

}  // namespace plush::detail
