// STL reader, binary and ascii. STL stores every facet with its own corner
// positions; corners with identical positions are welded into one vertex so
// that the mesh is connected. Facet normals and binary attribute bytes are
// ignored (the orientation comes from the corner order). All labels are 0.
#include <array>
#include <cstring>
#include <unordered_map>

#include "mesh/ReaderSupport.h"

namespace plush::detail {
namespace {

// Maps each distinct position (compared bit by bit) to one vertex index.
class Welder {
 public:
  explicit Welder(TriMesh& mesh) : mesh_(mesh) {}

  void reserve(size_t corners) { ids_.reserve(corners); }

  int64_t vertexAt(double x, double y, double z) {
    // -0.0 and 0.0 are the same point but differ in bits: merge them.
    Key key{bitsOf(x == 0 ? 0.0 : x), bitsOf(y == 0 ? 0.0 : y), bitsOf(z == 0 ? 0.0 : z)};
    auto [it, inserted] = ids_.emplace(key, mesh_.numVertices());
    if (inserted)
      mesh_.positions.emplace_back(x == 0 ? 0.0 : x, y == 0 ? 0.0 : y, z == 0 ? 0.0 : z);
    return it->second;
  }

 private:
  using Key = std::array<uint64_t, 3>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;  // FNV-style mix of the three words
      for (uint64_t w : k) {
        h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h *= 1099511628211ull;
      }
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  static uint64_t bitsOf(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
  }

  TriMesh& mesh_;
  std::unordered_map<Key, int, KeyHash> ids_;
};

uint32_t loadU32LittleEndian(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return uint32_t{b[0]} | (uint32_t{b[1]} << 8) | (uint32_t{b[2]} << 16) | (uint32_t{b[3]} << 24);
}

float loadF32LittleEndian(const char* p) {
  const uint32_t bits = loadU32LittleEndian(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

bool startsWithSolid(std::string_view bytes) {
  size_t i = 0;
  while (i < bytes.size() && isSpace(bytes[i])) ++i;
  return equalsIgnoreCase(bytes.substr(i, 5), "solid");
}

constexpr size_t kHeaderBytes = 84, kFacetBytes = 50;

TriMesh readBinary(std::string_view bytes, std::string_view name) {
  if (bytes.size() < kHeaderBytes)
    fail(name, "truncated: a binary STL starts with an 84-byte header but the file has only " +
                   std::to_string(bytes.size()) + " bytes");
  const int64_t declared = loadU32LittleEndian(bytes.data() + 80);
  const auto available = static_cast<int64_t>((bytes.size() - kHeaderBytes) / kFacetBytes);
  if (declared > available) failTruncated(name, declared, available, "facets");
  // Extra bytes after the declared facets are tolerated (some writers pad).

  TriMesh mesh;
  Welder welder(mesh);
  FaceBuilder faces(mesh, name);
  welder.reserve(static_cast<size_t>(declared) / 2 + 16);  // closed meshes: V ~ F/2
  const size_t n = static_cast<size_t>(declared);
  mesh.triangles.reserve(n);
  mesh.sourceFace.reserve(n);
  mesh.faceLabel.reserve(n);
  for (size_t f = 0; f < n; ++f) {
    const char* facet = bytes.data() + kHeaderBytes + f * kFacetBytes;
    int64_t corners[3];
    for (int k = 0; k < 3; ++k) {
      const char* p = facet + 12 + 12 * k;  // after the normal
      corners[k] = welder.vertexAt(loadF32LittleEndian(p), loadF32LittleEndian(p + 4),
                                   loadF32LittleEndian(p + 8));
    }
    faces.addPolygon(corners, 3, 0);
  }
  return mesh;
}

TriMesh readAscii(std::string_view bytes, std::string_view name) {
  TriMesh mesh;
  Welder welder(mesh);
  FaceBuilder faces(mesh, name);
  LineCursor cursor(bytes);
  std::vector<std::string_view> tokens;
  std::vector<int64_t> corners;
  enum class State { Outside, InFacet, InLoop, AfterLoop } state = State::Outside;
  int64_t facet = -1;

  std::string_view line;
  while (cursor.next(line)) {
    splitTokens(line, tokens, 8);  // enough for any statement; a long line is not split
    if (tokens.empty()) continue;
    const int64_t lineNo = cursor.lineNumber();
    const std::string keyword = toLower(tokens[0].substr(0, 16));
    auto unexpected = [&](const char* expected) {
      failAtLine(name, lineNo,
                 std::string("expected ") + expected + ", found " + quoteToken(tokens[0]));
    };
    switch (state) {
      case State::Outside:
        if (keyword == "facet") {
          ++facet;  // "normal nx ny nz" follows; normals are not used
          state = State::InFacet;
        } else if (keyword != "solid" && keyword != "endsolid") {
          unexpected("'facet' or 'endsolid'");
        }
        break;
      case State::InFacet:
        if (keyword != "outer") unexpected("'outer loop'");
        corners.clear();
        state = State::InLoop;
        break;
      case State::InLoop:
        if (keyword == "vertex") {
          if (tokens.size() != 4)
            failAtLine(name, lineNo,
                       "'vertex' needs 3 coordinates (facet " + std::to_string(facet) + ")");
          const Where where{"facet", facet};
          const double x = readDouble(tokens[1], name, lineNo, where);
          const double y = readDouble(tokens[2], name, lineNo, where);
          const double z = readDouble(tokens[3], name, lineNo, where);
          if (mesh.positions.size() >= static_cast<size_t>(kMaxElements))
            fail(name, "too many vertices");
          corners.push_back(welder.vertexAt(x, y, z));
        } else if (keyword == "endloop") {
          state = State::AfterLoop;
        } else {
          unexpected("'vertex' or 'endloop'");
        }
        break;
      case State::AfterLoop:
        if (keyword != "endfacet") unexpected("'endfacet'");
        if (corners.size() < 3)
          failAtLine(name, lineNo,
                     "facet " + std::to_string(facet) + " has " + std::to_string(corners.size()) +
                         " vertices (at least 3 needed)");
        faces.addPolygon(corners.data(), corners.size(), 0);  // polygons are fanned
        state = State::Outside;
        break;
    }
  }
  if (state != State::Outside)
    fail(name, "truncated: the file ends inside facet " + std::to_string(facet));
  // A missing "endsolid" is tolerated.
  return mesh;
}

}  // namespace

TriMesh readStl(std::string_view bytes, std::string_view name) {
  // Binary when the size matches the facet count in the header exactly; some
  // binary files start with "solid" too, so the keyword alone does not decide.
  bool binary = !startsWithSolid(bytes);
  if (bytes.size() >= kHeaderBytes) {
    const uint64_t declared = loadU32LittleEndian(bytes.data() + 80);
    if (bytes.size() == kHeaderBytes + kFacetBytes * declared) binary = true;
  }
  return binary ? readBinary(bytes, name) : readAscii(bytes, name);
}

}  // namespace plush::detail
