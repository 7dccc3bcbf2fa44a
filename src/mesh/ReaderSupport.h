// Internal helpers shared by the mesh readers (not part of the public API).
//
// Everything here assumes hostile input: cursors never read past the end,
// number parsing checks the whole token, counts from headers are only used to
// reserve memory after being capped by what the remaining bytes can hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/Errors.h"
#include "mesh/TriMesh.h"

namespace plush::detail {

// ---- messages ---------------------------------------------------------------

/// A token as it should appear in a message: at most ~20 characters,
/// non-printable bytes escaped as \xHH, wrapped in single quotes.
std::string quoteToken(std::string_view token);

/// Throws InvalidInput "NAME: PROBLEM".
[[noreturn]] void fail(std::string_view name, const std::string& problem);

/// Throws InvalidInput "NAME: line L: PROBLEM".
[[noreturn]] void failAtLine(std::string_view name, int64_t line, const std::string& problem);

/// Throws "NAME: truncated: header declares N WHAT but the file ends after M".
[[noreturn]] void failTruncated(std::string_view name, int64_t declared, int64_t found,
                                std::string_view what);

// ---- bytes and text -----------------------------------------------------------

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/// True when the bytes contain nothing but whitespace.
bool isBlank(std::string_view bytes);

std::string_view trim(std::string_view s);

/// Lower-case copy (ASCII only).
std::string toLower(std::string_view s);

/// Case-insensitive ASCII comparison.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// Splits on whitespace into `out` (cleared first); views point into `line`.
/// Keeps at most `keep` tokens (a line of 10^7 numbers must not become 10^7
/// views) and returns how many the line has.
size_t splitTokens(std::string_view line, std::vector<std::string_view>& out,
                   size_t keep = SIZE_MAX);

/// Offset in `text` just after `token`, a view into it.
inline size_t offsetAfter(std::string_view text, std::string_view token) {
  return static_cast<size_t>(token.data() + token.size() - text.data());
}

/// Removes everything from the first `marker` on.
inline std::string_view stripComment(std::string_view line, char marker = '#') {
  const size_t pos = line.find(marker);
  return pos == std::string_view::npos ? line : line.substr(0, pos);
}

/// Walks a text line by line, counting lines from 1. Accepts "\n", "\r\n"
/// and a lone "\r" as line ends.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text, size_t start = 0, int64_t firstLine = 1)
      : text_(text), pos_(start), nextLine_(firstLine) {}

  /// Next raw line without its terminator; false at the end of the text.
  bool next(std::string_view& line);

  /// Number of the line last returned by next().
  int64_t lineNumber() const { return nextLine_ - 1; }
  /// Byte offset just after the last returned line (and its terminator).
  size_t offset() const { return pos_; }
  bool atEnd() const { return pos_ >= text_.size(); }
  size_t remainingBytes() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

 private:
  std::string_view text_;
  size_t pos_;
  int64_t nextLine_;
};

/// Walks whitespace-separated tokens across lines, tracking the line number of
/// the token last returned (used by the ASCII PLY body and the OFF data, which
/// are free-form, and to walk one long line without splitting it). With a
/// `comment` character, it and the rest of its line are skipped.
class TokenCursor {
 public:
  TokenCursor(std::string_view text, size_t start, int64_t firstLine, char comment = '\0')
      : text_(text), pos_(start), line_(firstLine), comment_(comment) {}

  bool next(std::string_view& token);
  int64_t lineNumber() const { return line_; }
  /// Whether a token follows on the line of the last one.
  bool moreOnLine();
  size_t remainingBytes() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

 private:
  // Skips whitespace and comments, counting lines; stops at a line end
  // instead when `stopAtLineEnd`.
  void skipSpace(bool stopAtLineEnd);
  std::string_view text_;
  size_t pos_;
  int64_t line_;
  char comment_;
};

// ---- numbers ------------------------------------------------------------------

/// Parses the whole token as a decimal floating-point number (locale-free;
/// "nan"/"inf" accepted; a leading '+' allowed). Values beyond the double
/// range become +-inf or +-0 as strtod would give.
bool parseDouble(std::string_view token, double& out);

/// Parses the whole token as a decimal integer (a leading '+' allowed).
bool parseInt64(std::string_view token, int64_t& out);

/// Parses an integer, also accepting an integral float spelling such as "3.0"
/// (some writers emit those for integer fields).
bool parseIntegral(std::string_view token, int64_t& out);

/// Where a value belongs, for messages, e.g. {"face", 3, "vertex index"} ->
/// "face 3 vertex index". Cheap to pass; only formatted when a read fails.
struct Where {
  std::string_view what;
  int64_t index = -1;  // -1: none
  std::string_view detail = {};
  std::string str() const;
};

/// Throwing variants: "NAME: line L: cannot read 'TOKEN' as a number (WHERE)".
double readDouble(std::string_view token, std::string_view name, int64_t line, const Where& where);
int64_t readInt64(std::string_view token, std::string_view name, int64_t line, const Where& where);

/// Checks that every token of `line` from byte `from` on is a number (values
/// a reader does not use, such as OBJ's w or colour) and returns how many.
size_t checkNumbers(std::string_view line, size_t from, std::string_view name, int64_t lineNo,
                    const Where& where);

/// A colour component as a comparable integer: integer spellings are kept
/// (0..255 scale), float spellings are scaled by 255 (0..1 scale). Only used
/// to tell colours apart, so the scale mix-up of odd files does not matter.
int64_t colourComponentKey(double value, bool isIntegerSpelling);

/// Whether the token is spelled as an integer ("12", "-3"), not "12.0".
bool looksLikeInteger(std::string_view token);

// ---- counts from headers ------------------------------------------------------

/// How many elements may be reserved for a header `count`: never more than
/// `remainingBytes / minBytesPerElement` (the file cannot hold more).
size_t cappedReserve(int64_t count, size_t remainingBytes, size_t minBytesPerElement);

/// a * b, or false on overflow / negative operands.
bool checkedMul(int64_t a, int64_t b, int64_t& out);

/// Plural used in messages: "vertex" -> "vertices", "face" -> "faces".
std::string pluralOf(std::string_view elementName);

constexpr int64_t kMaxElements = 2147483647;  // TriMesh stores int indices

// ---- labels -------------------------------------------------------------------

/// Numbers distinct keys 0, 1, 2, ... in order of first appearance.
template <class Key>
class LabelNumbering {
 public:
  int idOf(const Key& key) {
    auto [it, inserted] = ids_.emplace(key, static_cast<int>(ids_.size()));
    return it->second;
  }
  int size() const { return static_cast<int>(ids_.size()); }

 private:
  std::map<Key, int> ids_;
};

/// Colour key: up to four components (see colourComponentKey); absent
/// components hold kNoComponent so "no colour" is a key of its own.
struct ColourKey {
  static constexpr int64_t kNoComponent = INT64_MIN;
  int64_t c[4] = {kNoComponent, kNoComponent, kNoComponent, kNoComponent};
  bool operator<(const ColourKey& o) const {
    for (int i = 0; i < 4; ++i)
      if (c[i] != o.c[i]) return c[i] < o.c[i];
    return false;
  }
};

// ---- faces --------------------------------------------------------------------

/// Appends polygons as triangle fans and checks vertex indices once the
/// vertex count is known (some formats allow faces before vertices).
class FaceBuilder {
 public:
  FaceBuilder(TriMesh& mesh, std::string_view name) : mesh_(mesh), name_(name) {}

  /// Appends the fan (c0, ci, ci+1) for a polygon of n >= 3 corners (the
  /// caller reports smaller ones with its own context) with the given label.
  /// sourceFace is the running polygon count. Indices are checked later.
  void addPolygon(const int64_t* corners, size_t n, int label);

  int64_t polygonCount() const { return polygons_; }

  /// Throws "NAME: K faces use a vertex index outside 0..N-1, e.g. face F
  /// uses I". With `polygonLines`, the example names its line too; with
  /// `oneBased` indices are shown the way the file counts them (OBJ).
  void checkIndices(int64_t numVertices, std::string_view faceWord = "face",
                    const std::vector<int64_t>* polygonLines = nullptr,
                    bool oneBased = false) const;

 private:
  TriMesh& mesh_;
  std::string_view name_;
  int64_t polygons_ = 0;
  // Indices that do not fit an int are stored as kHugeIndex; the first such
  // value is kept so that the message can show it.
  static constexpr int kHugeIndex = INT32_MIN;
  int64_t firstHugeValue_ = 0;
};

/// Per-triangle label from per-vertex colour ids: the colour shared by at
/// least two corners, else the first corner's; then renumbered in order of
/// first appearance over the triangles. Indices must be valid.
void labelsFromVertexColours(TriMesh& mesh, const std::vector<int>& vertexColourId);

// ---- format readers (one per file) -------------------------------------------

TriMesh readOff(std::string_view bytes, std::string_view name);
TriMesh readObj(std::string_view bytes, std::string_view name);
TriMesh readPly(std::string_view bytes, std::string_view name);
TriMesh readStl(std::string_view bytes, std::string_view name);

}  // namespace plush::detail
