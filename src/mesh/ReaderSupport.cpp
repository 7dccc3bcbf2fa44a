// Shared helpers of the mesh readers: see ReaderSupport.h.
#include "mesh/ReaderSupport.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace plush::detail {

// ---- messages ---------------------------------------------------------------

std::string quoteToken(std::string_view token) {
  constexpr size_t kMaxShown = 20;
  std::string out = "'";
  const size_t shown = std::min(token.size(), kMaxShown);
  for (size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

void fail(std::string_view name, const std::string& problem) {
  throw InvalidInput(std::string(name) + ": " + problem);
}

void failAtLine(std::string_view name, int64_t line, const std::string& problem) {
  fail(name, "line " + std::to_string(line) + ": " + problem);
}

void failTruncated(std::string_view name, int64_t declared, int64_t found, std::string_view what) {
  auto counted = [&](int64_t n) {  // "1 face", "2 faces", "1 vertex"
    std::string noun(what);
    if (n == 1) {
      if (noun == "vertices")
        noun = "vertex";
      else if (!noun.empty() && noun.back() == 's')
        noun.pop_back();
    }
    return std::to_string(n) + " " + noun;
  };
  fail(name, "truncated: header declares " + counted(declared) + " but the file ends after " + counted(found));
}

// ---- bytes and text -----------------------------------------------------------

bool isBlank(std::string_view bytes) { return std::all_of(bytes.begin(), bytes.end(), isSpace); }

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string toLower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && toLower(a) == toLower(b);
}

size_t splitTokens(std::string_view line, std::vector<std::string_view>& out, size_t keep) {
  out.clear();
  size_t i = 0, count = 0;
  const size_t n = line.size();
  while (i < n) {
    while (i < n && isSpace(line[i])) ++i;
    const size_t start = i;
    while (i < n && !isSpace(line[i])) ++i;
    if (i > start && count++ < keep) out.push_back(line.substr(start, i - start));
  }
  return count;
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const size_t start = pos_;
  size_t end = start;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(start, end - start);
  pos_ = end;
  if (pos_ < text_.size()) {
    // "\r\n" is one line end; a lone '\r' (old Mac files) is one too.
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
  }
  ++nextLine_;
  return true;
}

void TokenCursor::skipSpace(bool stopAtLineEnd) {
  const size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (comment_ != '\0' && c == comment_) {
      while (pos_ < n && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
      continue;
    }
    if (!isSpace(c)) return;
    const bool lineEnd = c == '\n' || (c == '\r' && (pos_ + 1 >= n || text_[pos_ + 1] != '\n'));
    if (lineEnd && stopAtLineEnd) return;
    if (lineEnd) ++line_;
    ++pos_;
  }
}

bool TokenCursor::next(std::string_view& token) {
  skipSpace(false);
  const size_t n = text_.size();
  if (pos_ >= n) return false;
  const size_t start = pos_;
  while (pos_ < n && !isSpace(text_[pos_]) && (comment_ == '\0' || text_[pos_] != comment_)) ++pos_;
  token = text_.substr(start, pos_ - start);
  return true;
}

bool TokenCursor::moreOnLine() {
  skipSpace(true);
  return pos_ < text_.size() && !isSpace(text_[pos_]);
}

// ---- numbers ------------------------------------------------------------------

namespace {

// Drops one leading '+', which std::from_chars does not accept.
std::string_view withoutPlus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    return token.substr(1);
  return token;
}

// For a syntactically valid decimal that from_chars found out of range:
// decide between overflow (+-inf) and underflow (+-0) from the position of the
// first significant digit plus the exponent.
double outOfRangeValue(std::string_view t) {
  const bool negative = !t.empty() && t[0] == '-';
  size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  int64_t magnitude = 0;  // decimal exponent of the first significant digit
  bool seenDigit = false, afterPoint = false;
  int64_t leadingZerosAfterPoint = 0, integerDigits = 0;
  for (; i < t.size() && t[i] != 'e' && t[i] != 'E'; ++i) {
    if (t[i] == '.') {
      afterPoint = true;
    } else if (!seenDigit && t[i] == '0') {
      if (afterPoint) ++leadingZerosAfterPoint;
    } else {
      seenDigit = true;
      if (!afterPoint) ++integerDigits;
    }
  }
  magnitude = integerDigits > 0 ? integerDigits - 1 : -(leadingZerosAfterPoint + 1);
  if (i < t.size()) {
    int64_t exponent = 0;
    std::string_view e = withoutPlus(t.substr(i + 1));
    const auto r = std::from_chars(e.data(), e.data() + e.size(), exponent);
    if (r.ec == std::errc::result_out_of_range) exponent = (e[0] == '-') ? -1000000 : 1000000;
    exponent = std::clamp<int64_t>(exponent, -1000000, 1000000);
    magnitude += exponent;
  }
  const double v = magnitude > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return negative ? -v : v;
}

}  // namespace

bool parseDouble(std::string_view token, double& out) {
  token = withoutPlus(token);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, out, std::chars_format::general);
  if (r.ptr != end) return false;
  if (r.ec == std::errc::result_out_of_range) {
    out = outOfRangeValue(token);
    return true;
  }
  return r.ec == std::errc();
}

bool parseInt64(std::string_view token, int64_t& out) {
  token = withoutPlus(token);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool parseIntegral(std::string_view token, int64_t& out) {
  if (parseInt64(token, out)) return true;
  double d = 0;
  // 2^63 is exactly representable; anything at or beyond it does not fit.
  if (!parseDouble(token, d) || !std::isfinite(d) || d != std::floor(d) ||
      d < -9.2233720368547758e18 || d >= 9.2233720368547758e18)
    return false;
  out = static_cast<int64_t>(d);
  return true;
}

std::string Where::str() const {
  std::string s(what);
  if (index >= 0) s += " " + std::to_string(index);
  if (!detail.empty()) s += " " + std::string(detail);
  return s;
}

double readDouble(std::string_view token, std::string_view name, int64_t line, const Where& where) {
  double v = 0;
  if (!parseDouble(token, v))
    failAtLine(name, line,
               "cannot read " + quoteToken(token) + " as a number (" + where.str() + ")");
  return v;
}

int64_t readInt64(std::string_view token, std::string_view name, int64_t line, const Where& where) {
  int64_t v = 0;
  if (!parseInt64(token, v))
    failAtLine(name, line,
               "cannot read " + quoteToken(token) + " as an integer (" + where.str() + ")");
  return v;
}

size_t checkNumbers(std::string_view line, size_t from, std::string_view name, int64_t lineNo,
                    const Where& where) {
  TokenCursor rest(line, from, lineNo);
  std::string_view token;
  size_t count = 0;
  for (; rest.next(token); ++count) readDouble(token, name, lineNo, where);
  return count;
}

bool looksLikeInteger(std::string_view token) {
  if (token.empty()) return false;
  size_t i = (token[0] == '-' || token[0] == '+') ? 1 : 0;
  if (i == token.size()) return false;
  for (; i < token.size(); ++i)
    if (token[i] < '0' || token[i] > '9') return false;
  return true;
}

int64_t colourComponentKey(double value, bool isIntegerSpelling) {
  if (std::isnan(value)) return ColourKey::kNoComponent + 1;  // a key of its own
  // Clamp before converting: casting an out-of-range double is undefined.
  const double scaled = std::clamp(isIntegerSpelling ? value : value * 255.0, -1e15, 1e15);
  return static_cast<int64_t>(std::llround(scaled));
}

// ---- counts -------------------------------------------------------------------

size_t cappedReserve(int64_t count, size_t remainingBytes, size_t minBytesPerElement) {
  if (count <= 0) return 0;
  const size_t fit = remainingBytes / std::max<size_t>(1, minBytesPerElement);
  return static_cast<size_t>(std::min<uint64_t>(static_cast<uint64_t>(count), fit));
}

bool checkedMul(int64_t a, int64_t b, int64_t& out) {
  if (a < 0 || b < 0) return false;
  return !__builtin_mul_overflow(a, b, &out);
}

std::string pluralOf(std::string_view elementName) {
  if (elementName == "vertex") return "vertices";
  if (elementName == "face") return "faces";
  if (elementName == "facet") return "facets";
  return quoteToken(elementName) + " elements";
}

// ---- faces --------------------------------------------------------------------

void FaceBuilder::addPolygon(const int64_t* corners, size_t n, int label) {
  if (polygons_ >= kMaxElements ||
      static_cast<int64_t>(mesh_.triangles.size()) + static_cast<int64_t>(n) > kMaxElements)
    fail(name_, "too many faces (more than " + std::to_string(kMaxElements) + " triangles)");
  auto toInt = [this](int64_t v) {
    if (v >= 0 && v <= kMaxElements) return static_cast<int>(v);
    if (firstHugeValue_ == 0) firstHugeValue_ = v;  // v != 0 here
    return kHugeIndex;
  };
  const int first = toInt(corners[0]);
  const int face = static_cast<int>(polygons_);
  int prev = toInt(corners[1]);
  for (size_t i = 2; i < n; ++i) {
    const int cur = toInt(corners[i]);
    mesh_.triangles.push_back({first, prev, cur});
    mesh_.sourceFace.push_back(face);
    mesh_.faceLabel.push_back(label);
    prev = cur;
  }
  ++polygons_;
}

void FaceBuilder::checkIndices(int64_t numVertices, std::string_view faceWord,
                               const std::vector<int64_t>* polygonLines, bool oneBased) const {
  int64_t badFaces = 0, lastBadFace = -1, exampleFace = -1, exampleIndex = 0;
  for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
    for (int v : mesh_.triangles[t]) {
      if (v >= 0 && v < numVertices) continue;
      const int64_t face = mesh_.sourceFace[t];
      if (face != lastBadFace) {  // triangles of one polygon are consecutive
        ++badFaces;
        lastBadFace = face;
      }
      if (exampleFace < 0) {
        exampleFace = face;
        exampleIndex = (v == kHugeIndex) ? firstHugeValue_ : v;
      }
    }
  }
  if (badFaces == 0) return;
  const int64_t shift = oneBased ? 1 : 0;
  const std::string range = numVertices == 0 ? std::string("but the file has no vertices")
                                             : "outside " + std::to_string(shift) + ".." +
                                                   std::to_string(numVertices - 1 + shift);
  std::string example = std::string(faceWord) + " " + std::to_string(exampleFace);
  if (polygonLines && exampleFace < static_cast<int64_t>(polygonLines->size()))
    example += " (line " + std::to_string((*polygonLines)[exampleFace]) + ")";
  fail(name_, std::to_string(badFaces) + " " + std::string(faceWord) +
                  (badFaces == 1 ? " uses" : "s use") + " a vertex index " + range + ", e.g. " +
                  example + " uses " + std::to_string(exampleIndex + shift));
}

void labelsFromVertexColours(TriMesh& mesh, const std::vector<int>& vertexColourId) {
  std::vector<int> renumber;  // colour id -> label, -1 until first seen
  int next = 0;
  mesh.faceLabel.resize(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const int a = vertexColourId[tri[0]], b = vertexColourId[tri[1]], c = vertexColourId[tri[2]];
    const int colour = (a != b && a != c && b == c) ? b : a;
    if (colour >= static_cast<int>(renumber.size())) renumber.resize(colour + 1, -1);
    if (renumber[colour] < 0) renumber[colour] = next++;
    mesh.faceLabel[t] = renumber[colour];
  }
}

}  // namespace plush::detail
