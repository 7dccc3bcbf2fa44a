// PLY reader: ascii, binary_little_endian and binary_big_endian.
//
// Reads vertex x y z (+ red green blue [alpha]) and face vertex_indices (or
// vertex_index) (+ red green blue [alpha]); every other element and property,
// lists included, is skipped. Face colours become labels; without them,
// vertex colours give each triangle its corners' majority colour.
#include <cstring>
#include <iterator>
#include <type_traits>

#include "mesh/ReaderSupport.h"

namespace plush::detail {
namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

// Indexed by PlyType: the classic and the sized spelling, and the byte size.
constexpr struct {
  std::string_view name, sizedName;
  size_t size;
} kPlyTypes[] = {{"char", "int8", 1},     {"uchar", "uint8", 1},   {"short", "int16", 2},
                 {"ushort", "uint16", 2}, {"int", "int32", 4},     {"uint", "uint32", 4},
                 {"float", "float32", 4}, {"double", "float64", 8}};

bool parseType(std::string_view s, PlyType& t) {
  for (size_t i = 0; i < std::size(kPlyTypes); ++i)
    if (s == kPlyTypes[i].name || s == kPlyTypes[i].sizedName) {
      t = static_cast<PlyType>(i);
      return true;
    }
  return false;
}

size_t sizeOf(PlyType t) { return kPlyTypes[static_cast<size_t>(t)].size; }

bool isIntegerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// What the reader does with a property's values.
enum class Role { Skip, Coordinate, Colour, Indices };

struct PlyProperty {
  std::string name;
  bool isList = false;
  PlyType countType = PlyType::UInt8;  // lists only
  PlyType type = PlyType::Float32;     // scalar type, or list item type
  Role role = Role::Skip;
  int slot = 0;  // x/y/z = 0/1/2, red/green/blue/alpha = 0/1/2/3
};

struct PlyElement {
  std::string name;
  int64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t bodyStart = 0;
  int64_t bodyLine = 1;
};

PlyHeader parseHeader(std::string_view bytes, std::string_view name) {
  LineCursor cursor(bytes);
  std::string_view line;
  if (!cursor.next(line) || trim(line) != "ply")
    fail(name, "not a PLY file (the first line is not 'ply')");
  PlyHeader header;
  bool sawFormat = false;
  std::vector<std::string_view> tokens;
  while (cursor.next(line)) {
    const int64_t lineNo = cursor.lineNumber();
    splitTokens(line, tokens, 8);  // enough for any statement; a long line is not split
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!sawFormat) fail(name, "the PLY header has no 'format' line");
      header.bodyStart = cursor.offset();
      header.bodyLine = lineNo + 1;
      return header;
    }
    if (keyword == "format") {
      if (tokens.size() < 2) failAtLine(name, lineNo, "'format' without a format name");
      if (tokens[1] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (tokens[1] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (tokens[1] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else
        failAtLine(name, lineNo, "unknown PLY format " + quoteToken(tokens[1]));
      sawFormat = true;
    } else if (keyword == "element") {
      if (tokens.size() != 3) failAtLine(name, lineNo, "expected 'element NAME COUNT'");
      PlyElement element;
      element.name = std::string(tokens[1]);
      element.count = readInt64(tokens[2], name, lineNo, {"element count"});
      if (element.count < 0) failAtLine(name, lineNo, "negative element count");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) failAtLine(name, lineNo, "property before any element");
      PlyProperty property;
      bool ok;
      if (tokens.size() == 5 && tokens[1] == "list") {
        property.isList = true;
        ok = parseType(tokens[2], property.countType) && parseType(tokens[3], property.type);
        if (ok && !isIntegerType(property.countType))
          failAtLine(name, lineNo, "list length type must be an integer type");
        property.name = std::string(tokens[4]);
      } else {
        ok = tokens.size() == 3 && parseType(tokens[1], property.type);
        if (ok) property.name = std::string(tokens[2]);
      }
      if (!ok)
        failAtLine(name, lineNo,
                   "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME' with a known "
                   "type");
      header.elements.back().properties.push_back(std::move(property));
    } else {
      failAtLine(name, lineNo, "unknown PLY header line starting with " + quoteToken(keyword));
    }
  }
  fail(name, "truncated: the PLY header has no end_header line");
}

// Values of a binary body, in the file's byte order (independent of the host's).
class BinarySource {
 public:
  BinarySource(std::string_view bytes, size_t pos, bool bigEndian)
      : bytes_(bytes), pos_(pos), bigEndian_(bigEndian) {}

  size_t remainingBytes() const { return bytes_.size() - pos_; }

  bool number(PlyType t, double& out) {
    uint64_t bits;
    if (!rawBits(sizeOf(t), bits)) return false;
    if (t == PlyType::Float32) {
      const auto b32 = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &b32, sizeof f);
      out = f;
    } else if (t == PlyType::Float64) {
      std::memcpy(&out, &bits, sizeof out);
    } else {
      out = static_cast<double>(toInteger(t, bits));
    }
    return true;
  }
  // Only called for integer types (checked in the header).
  bool integer(PlyType t, int64_t& out) {
    uint64_t bits;
    if (!rawBits(sizeOf(t), bits)) return false;
    out = toInteger(t, bits);
    return true;
  }
  bool skip(PlyType t, int64_t count) {
    int64_t bytes;
    if (!checkedMul(count, static_cast<int64_t>(sizeOf(t)), bytes) ||
        static_cast<uint64_t>(bytes) > remainingBytes())
      return false;
    pos_ += static_cast<size_t>(bytes);
    return true;
  }
  // Whether `count` items of type t are still there (to reject a huge list
  // length at once instead of item by item).
  bool has(PlyType t, int64_t count) const {
    int64_t bytes;
    return checkedMul(count, static_cast<int64_t>(sizeOf(t)), bytes) &&
           static_cast<uint64_t>(bytes) <= remainingBytes();
  }
  void setWhere(const PlyElement&, int64_t, const PlyProperty&) {}

 private:
  bool rawBits(size_t size, uint64_t& bits) {
    if (size > remainingBytes()) return false;
    bits = 0;
    for (size_t i = 0; i < size; ++i) {
      const auto byte = static_cast<unsigned char>(bytes_[pos_ + (bigEndian_ ? i : size - 1 - i)]);
      bits = (bits << 8) | byte;
    }
    pos_ += size;
    return true;
  }
  static int64_t toInteger(PlyType t, uint64_t bits) {
    const size_t size = sizeOf(t);
    const bool isSigned = t == PlyType::Int8 || t == PlyType::Int16 || t == PlyType::Int32;
    const auto value = static_cast<int64_t>(bits);
    const uint64_t signBit = uint64_t{1} << (8 * size - 1);
    return (isSigned && (bits & signBit)) ? value - static_cast<int64_t>(signBit << 1) : value;
  }

  std::string_view bytes_;
  size_t pos_;
  bool bigEndian_;
};

// Values of an ascii body: whitespace-separated tokens, checked one by one.
class AsciiSource {
 public:
  AsciiSource(std::string_view bytes, size_t pos, int64_t line, std::string_view name)
      : tokens_(bytes, pos, line), name_(name) {}

  size_t remainingBytes() const { return tokens_.remainingBytes(); }

  bool number(PlyType t, double& out) {
    std::string_view tok;
    if (!tokens_.next(tok)) return false;
    if (isIntegerType(t)) {
      int64_t i;
      if (!parseIntegral(tok, i)) bad(tok);
      out = static_cast<double>(i);
    } else if (!parseDouble(tok, out)) {
      bad(tok);
    }
    return true;
  }
  bool integer(PlyType, int64_t& out) {
    std::string_view tok;
    if (!tokens_.next(tok)) return false;
    if (!parseIntegral(tok, out)) bad(tok);
    return true;
  }
  bool skip(PlyType t, int64_t count) {
    double unused;
    for (int64_t k = 0; k < count; ++k)
      if (!number(t, unused)) return false;
    return true;
  }
  bool has(PlyType, int64_t) const { return true; }  // tokens are counted as they come
  void setWhere(const PlyElement& e, int64_t index, const PlyProperty& p) {
    element_ = &e;
    index_ = index;
    property_ = &p;
  }

 private:
  [[noreturn]] void bad(std::string_view tok) const {
    std::string where;
    if (element_ && property_)
      where = " (" + quoteToken(element_->name) + " " + std::to_string(index_) + ", property " +
              quoteToken(property_->name) + ")";
    failAtLine(name_, tokens_.lineNumber(),
               "cannot read " + quoteToken(tok) + " as a number" + where);
  }

  TokenCursor tokens_;
  std::string_view name_;
  const PlyElement* element_ = nullptr;
  int64_t index_ = 0;
  const PlyProperty* property_ = nullptr;
};

// Everything the body gives the mesh.
struct PlyResult {
  TriMesh mesh;
  std::vector<int> vertexColourId;
  bool vertexColours = false;
  bool faceColours = false;
  bool sawVertexElement = false;
};

template <class Source>
void readElement(Source& src, const PlyElement& element, std::string_view name, FaceBuilder& faces,
                 LabelNumbering<ColourKey>& vertexColourIds,
                 LabelNumbering<ColourKey>& faceColourIds, PlyResult& result) {
  const bool isVertex = element.name == "vertex", isFace = element.name == "face";
  if (element.properties.empty()) return;  // nothing stored: count is irrelevant
  const std::string plural = pluralOf(element.name);

  size_t minBytes = 0;  // per element, lists counted as empty
  bool fixedSize = true;
  for (const auto& p : element.properties) {
    minBytes += p.isList ? sizeOf(p.countType) : sizeOf(p.type);
    fixedSize = fixedSize && !p.isList;
  }
  if constexpr (std::is_same_v<Source, BinarySource>) {
    int64_t needed;
    if (fixedSize && (!checkedMul(element.count, static_cast<int64_t>(minBytes), needed) ||
                      static_cast<uint64_t>(needed) > src.remainingBytes()))
      failTruncated(name, element.count, static_cast<int64_t>(src.remainingBytes() / minBytes),
                    plural);
  } else {
    minBytes = 2 * element.properties.size();  // ascii: a digit and a separator each
  }
  if (isVertex) {
    // Binary and fixed size: the check above proved the file holds them all.
    const bool fitsFile = fixedSize && std::is_same_v<Source, BinarySource>;
    if (fitsFile && element.count > kMaxElements) fail(name, "too many vertices");
    result.mesh.positions.reserve(cappedReserve(element.count, src.remainingBytes(), minBytes));
  }

  std::vector<int64_t> corners;
  for (int64_t i = 0; i < element.count; ++i) {
    double xyz[3] = {0, 0, 0};
    ColourKey colour;
    corners.clear();
    for (const auto& p : element.properties) {
      src.setWhere(element, i, p);
      if (p.isList) {
        int64_t n;
        if (!src.integer(p.countType, n)) failTruncated(name, element.count, i, plural);
        if (n < 0)
          fail(name, quoteToken(element.name) + " " + std::to_string(i) + ": negative list length");
        if (!src.has(p.type, n)) failTruncated(name, element.count, i, plural);
        if (p.role != Role::Indices) {
          if (!src.skip(p.type, n)) failTruncated(name, element.count, i, plural);
          continue;
        }
        for (int64_t k = 0; k < n; ++k) {
          int64_t v;
          if (!src.integer(p.type, v)) failTruncated(name, element.count, i, plural);
          corners.push_back(v);
        }
        continue;
      }
      double v;
      if (!src.number(p.type, v)) failTruncated(name, element.count, i, plural);
      if (p.role == Role::Coordinate) xyz[p.slot] = v;
      if (p.role == Role::Colour) colour.c[p.slot] = colourComponentKey(v, isIntegerType(p.type));
    }
    if (isVertex) {
      if (result.mesh.positions.size() >= static_cast<size_t>(kMaxElements))
        fail(name, "too many vertices");
      result.mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
      if (result.vertexColours) result.vertexColourId.push_back(vertexColourIds.idOf(colour));
    } else if (isFace) {
      if (corners.size() < 3)
        fail(name, "face " + std::to_string(faces.polygonCount()) + " has " +
                       std::to_string(corners.size()) + " vertices (at least 3 needed)");
      const int label = result.faceColours ? faceColourIds.idOf(colour) : 0;
      faces.addPolygon(corners.data(), corners.size(), label);
    }
  }
}

// Assigns roles to the properties the reader uses; checks their shape.
void assignRoles(PlyElement& element, std::string_view name, PlyResult& result) {
  const bool isVertex = element.name == "vertex", isFace = element.name == "face";
  bool coordinate[3] = {false, false, false}, indices = false;
  for (auto& p : element.properties) {
    if (!isVertex && !isFace) break;  // other elements are skipped whole
    static constexpr std::string_view kColours[] = {"red", "green", "blue", "alpha"};
    static constexpr std::string_view kCoordinates[] = {"x", "y", "z"};
    for (int k = 0; k < 4; ++k)
      if (p.name == kColours[k]) p.role = Role::Colour, p.slot = k;
    for (int k = 0; k < 3 && isVertex; ++k)
      if (p.name == kCoordinates[k]) p.role = Role::Coordinate, p.slot = k;
    if (isFace && !indices && (p.name == "vertex_indices" || p.name == "vertex_index"))
      p.role = Role::Indices;
    if (p.role == Role::Skip) continue;
    if ((p.role == Role::Indices) != p.isList)
      fail(name, "property " + quoteToken(p.name) + " of element " + quoteToken(element.name) +
                     " must " + (p.isList ? "not " : "") + "be a list");
    if (p.role == Role::Indices && !isIntegerType(p.type))
      fail(name, "property " + quoteToken(p.name) + " must have an integer item type");
    if (p.role == Role::Coordinate) coordinate[p.slot] = true;
    indices = indices || p.role == Role::Indices;
    if (p.role == Role::Colour && p.slot < 3) {
      result.vertexColours = result.vertexColours || isVertex;
      result.faceColours = result.faceColours || isFace;
    }
  }
  if (isVertex && !(coordinate[0] && coordinate[1] && coordinate[2]))
    fail(name, "the vertex element lacks an x, y or z property");
  if (isFace && !indices) fail(name, "the face element has no vertex_indices list");
}

}  // namespace

TriMesh readPly(std::string_view bytes, std::string_view name) {
  PlyHeader header = parseHeader(bytes, name);
  PlyResult result;
  for (auto& element : header.elements) {
    if (element.name == "vertex") {
      if (result.sawVertexElement) fail(name, "more than one vertex element");
      result.sawVertexElement = true;
    }
    assignRoles(element, name, result);
  }

  FaceBuilder faces(result.mesh, name);
  LabelNumbering<ColourKey> vertexColourIds, faceColourIds;
  if (header.format == PlyFormat::Ascii) {
    AsciiSource src(bytes, header.bodyStart, header.bodyLine, name);
    for (const auto& element : header.elements)
      readElement(src, element, name, faces, vertexColourIds, faceColourIds, result);
  } else {
    BinarySource src(bytes, header.bodyStart, header.format == PlyFormat::BinaryBigEndian);
    for (const auto& element : header.elements)
      readElement(src, element, name, faces, vertexColourIds, faceColourIds, result);
  }
  // Bytes after the last element are ignored.

  faces.checkIndices(result.mesh.numVertices());
  if (!result.faceColours && result.vertexColours)
    labelsFromVertexColours(result.mesh, result.vertexColourId);
  return std::move(result.mesh);
}

}  // namespace plush::detail
