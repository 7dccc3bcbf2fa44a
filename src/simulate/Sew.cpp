#include "simulate/Sew.h"

#include "mesh/Errors.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

namespace plush {
namespace {

// A piece's working copy: its vertices grow by the ones a seam inserts.
struct WorkPiece {
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3d> xyz;
  std::vector<std::array<int, 3>> tris;
  std::vector<int> global;                           // local vertex -> global id
  std::vector<int> edgeTriangle, edgeCorner;         // per outline position k: the triangle with edge outline[k] -> outline[k+1]
  std::map<int, std::vector<std::pair<double, int>>> inserts;  // outline position -> (share along the edge, local vertex)
  std::vector<int> cover;                            // per outline position: seam sides on the edge
};

struct Sewing {
  const Pattern& pattern;
  std::string source;
  std::vector<WorkPiece> pieces;
  std::vector<std::pair<int, int>> owner;  // global id -> (piece, local vertex)
  std::vector<int> parent;                 // union-find over global ids

  [[noreturn]] void fail(const std::string& what) const { throw InvalidInput(source + ": " + what); }

  std::string vertexName(int global) const {
    const auto [p, v] = owner[global];
    const int original = static_cast<int>(pattern.pieces[p].vertices2d.size());
    return pattern.pieces[p].id + (v < original ? "'s vertex " + std::to_string(v) : "'s added vertex");
  }

  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void weld(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }

  int addVertex(int piece, const Eigen::Vector2d& uv, const Eigen::Vector3d& xyz) {
    WorkPiece& w = pieces[piece];
    const int local = static_cast<int>(w.uv.size());
    const int global = static_cast<int>(owner.size());
    w.uv.push_back(uv), w.xyz.push_back(xyz), w.global.push_back(global);
    owner.emplace_back(piece, local);
    parent.push_back(global);
    return global;
  }
};

// The outline edges of one piece must be boundary edges of its triangles,
// counter-clockwise (the piece on their left).
void findOutlineEdges(Sewing& s, int p) {
  const PatternPiece& piece = s.pattern.pieces[p];
  WorkPiece& w = s.pieces[p];
  std::map<std::pair<int, int>, std::pair<int, int>> directed;  // (a, b) -> (triangle, corner)
  for (int t = 0; t < static_cast<int>(w.tris.size()); ++t)
    for (int c = 0; c < 3; ++c) directed[{w.tris[t][c], w.tris[t][(c + 1) % 3]}] = {t, c};
  const int n = static_cast<int>(piece.outline.size());
  w.edgeTriangle.assign(n, -1), w.edgeCorner.assign(n, -1), w.cover.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    const int a = piece.outline[k], b = piece.outline[(k + 1) % n];
    const auto it = directed.find({a, b});
    if (it == directed.end() || directed.count({b, a}))
      s.fail(piece.id + ": outline edge " + std::to_string(k) + " (vertices " + std::to_string(a) + " to " +
             std::to_string(b) + ") is not a counter-clockwise boundary edge of its triangles");
    w.edgeTriangle[k] = it->second.first, w.edgeCorner[k] = it->second.second;
  }
}

// One seam side as a chain of outline positions with their arc lengths (2D).
struct Chain {
  int piece = 0;
  std::vector<int> position;  // outline positions of the side's vertices, first to last
  std::vector<double> arc;    // cumulative 2D length at each vertex, mm
  double length() const { return arc.back(); }
};

Chain sideChain(Sewing& s, const PatternSeamSide& side, const std::string& who) {
  const PatternPiece& piece = s.pattern.pieces[side.piece];
  WorkPiece& w = s.pieces[side.piece];
  const int n = static_cast<int>(piece.outline.size());
  const int edges = side.outlineFrom == side.outlineTo ? n : (side.outlineTo - side.outlineFrom + n) % n;
  Chain c;
  c.piece = side.piece;
  c.position.push_back(side.outlineFrom);
  c.arc.push_back(0.0);
  for (int e = 0; e < edges; ++e) {
    const int k = (side.outlineFrom + e) % n;
    ++w.cover[k];
    const int next = (k + 1) % n;
    c.arc.push_back(c.arc.back() + (piece.vertices2d[piece.outline[next]] - piece.vertices2d[piece.outline[k]]).norm());
    c.position.push_back(next);
  }
  if (!(c.length() > 0)) s.fail(who + ": a side on " + piece.id + " has no length");
  return c;
}

int chainVertex(const Sewing& s, const Chain& c, int i) {
  return s.pieces[c.piece].global[s.pattern.pieces[c.piece].outline[c.position[i]]];
}

// The shorter of the chain's edges at vertex i.
double shorterEdgeAt(const Chain& c, int i) {
  double l = INFINITY;
  if (i > 0) l = std::min(l, c.arc[i] - c.arc[i - 1]);
  if (i + 1 < static_cast<int>(c.arc.size())) l = std::min(l, c.arc[i + 1] - c.arc[i]);
  return l;
}

// A new vertex on `onto` at the share `share` of its length, welded to `other`.
void insertOnto(Sewing& s, const Chain& onto, double share, int other) {
  const double at = share * onto.length();
  const int last = static_cast<int>(onto.arc.size()) - 1;
  int k = static_cast<int>(std::upper_bound(onto.arc.begin(), onto.arc.end(), at) - onto.arc.begin()) - 1;
  k = std::clamp(k, 0, last - 1);
  const double span = onto.arc[k + 1] - onto.arc[k];
  const double lambda = span > 0 ? std::clamp((at - onto.arc[k]) / span, 0.0, 1.0) : 0.5;
  const PatternPiece& piece = s.pattern.pieces[onto.piece];
  const int a = piece.outline[onto.position[k]], b = piece.outline[onto.position[k + 1]];
  const int g = s.addVertex(onto.piece, (1 - lambda) * piece.vertices2d[a] + lambda * piece.vertices2d[b],
                            (1 - lambda) * piece.vertices3d[a] + lambda * piece.vertices3d[b]);
  s.pieces[onto.piece].inserts[onto.position[k]].emplace_back(lambda, s.owner[g].second);
  s.weld(g, other);
}

// Stitches side a to side b: a's share t meets b's share 1 - t.
void stitch(Sewing& s, const Chain& a, const Chain& b, double weldShare, int& welded, int& inserted) {
  const int na = static_cast<int>(a.arc.size()) - 1, nb = static_cast<int>(b.arc.size()) - 1;
  s.weld(chainVertex(s, a, 0), chainVertex(s, b, nb));
  s.weld(chainVertex(s, a, na), chainVertex(s, b, 0));
  std::vector<char> usedA(na + 1, 0);
  usedA[0] = usedA[na] = 1;
  for (int j = 1; j < nb; ++j) {
    const double t = 1.0 - b.arc[j] / b.length();  // share along a
    const double at = t * a.length();
    const int k = std::clamp(static_cast<int>(std::upper_bound(a.arc.begin(), a.arc.end(), at) - a.arc.begin()) - 1, 0,
                             na - 1);
    const int i = std::fabs(a.arc[k] - at) <= std::fabs(a.arc[k + 1] - at) ? k : k + 1;
    const double tolerance = weldShare * std::min(shorterEdgeAt(a, i), shorterEdgeAt(b, j));
    if (!usedA[i] && std::fabs(a.arc[i] - at) <= tolerance) {
      usedA[i] = 1;
      s.weld(chainVertex(s, a, i), chainVertex(s, b, j));
      ++welded;
    } else {
      insertOnto(s, a, t, chainVertex(s, b, j));
      ++inserted;
    }
  }
  for (int i = 1; i < na; ++i)
    if (!usedA[i]) {
      insertOnto(s, b, 1.0 - a.arc[i] / a.length(), chainVertex(s, a, i));
      ++inserted;
    }
}

// Splits the triangles whose outline edges got vertices: a fan from the
// opposite corner when one edge has them, from a new middle vertex otherwise.
void splitEdges(Sewing& s, int p) {
  WorkPiece& w = s.pieces[p];
  std::map<int, std::array<std::vector<std::pair<double, int>>, 3>> byTriangle;
  for (auto& [k, list] : w.inserts) {
    std::sort(list.begin(), list.end());
    byTriangle[w.edgeTriangle[k]][w.edgeCorner[k]] = list;
  }
  std::vector<std::array<int, 3>> added;
  for (const auto& [t, edges] : byTriangle) {
    const std::array<int, 3> tri = w.tris[t];
    const int withVertices = static_cast<int>(std::count_if(edges.begin(), edges.end(), [](const auto& e) { return !e.empty(); }));
    if (withVertices == 1) {
      const int c = static_cast<int>(std::find_if(edges.begin(), edges.end(), [](const auto& e) { return !e.empty(); }) - edges.begin());
      std::vector<int> chain{tri[c]};
      for (const auto& [share, v] : edges[c]) chain.push_back(v);
      chain.push_back(tri[(c + 1) % 3]);
      for (std::size_t q = 0; q + 1 < chain.size(); ++q) added.push_back({chain[q], chain[q + 1], tri[(c + 2) % 3]});
    } else {
      std::vector<int> loop;
      for (int c = 0; c < 3; ++c) {
        loop.push_back(tri[c]);
        for (const auto& [share, v] : edges[c]) loop.push_back(v);
      }
      const Eigen::Vector2d uv = (w.uv[tri[0]] + w.uv[tri[1]] + w.uv[tri[2]]) / 3;
      const Eigen::Vector3d xyz = (w.xyz[tri[0]] + w.xyz[tri[1]] + w.xyz[tri[2]]) / 3;
      const int middle = s.owner[s.addVertex(p, uv, xyz)].second;
      for (std::size_t q = 0; q < loop.size(); ++q) added.push_back({loop[q], loop[(q + 1) % loop.size()], middle});
    }
    w.tris[t] = added.back();
    added.pop_back();
  }
  w.tris.insert(w.tris.end(), added.begin(), added.end());
}

std::uint64_t edgeKey(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }

// One closed, consistently oriented, connected surface, or the reason not.
void checkClosed(const Sewing& s, const SewnSurface& out, const std::vector<int>& firstMember) {
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(out.triangles.size() * 3);
  for (const auto& t : out.triangles)
    for (int c = 0; c < 3; ++c) ++directed[edgeKey(t[c], t[(c + 1) % 3])];
  int open = 0, doubled = 0;
  std::pair<int, int> openExample{-1, -1}, doubledExample{-1, -1};
  for (const auto& [key, count] : directed) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (count > 1 && doubled++ == 0) doubledExample = {a, b};
    if (!directed.count(edgeKey(b, a)) && open++ == 0) openExample = {a, b};
  }
  const auto name = [&](int v) { return s.vertexName(firstMember[v]); };
  if (open > 0)
    s.fail("the seams do not close the pieces into a surface: " + std::to_string(open) +
           " edges are left open, e.g. the edge from " + name(openExample.first) + " to " + name(openExample.second));
  if (doubled > 0)
    s.fail("pieces are sewn face to back or more than two meet on an edge: " + std::to_string(doubled) +
           " edges, e.g. the edge from " + name(doubledExample.first) + " to " + name(doubledExample.second));
  // Connected: the triangles' vertices form one component.
  std::vector<int> root(out.numVertices());
  std::iota(root.begin(), root.end(), 0);
  const auto findRoot = [&](int a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (const auto& t : out.triangles)
    for (int c = 1; c < 3; ++c) root[findRoot(t[c])] = findRoot(t[0]);
  std::map<int, int> componentPiece;
  for (int v = 0; v < out.numVertices(); ++v) componentPiece.emplace(findRoot(v), out.vertexPiece[v]);
  if (componentPiece.size() > 1) {
    std::string names;
    for (const auto& [r, piece] : componentPiece) names += (names.empty() ? "" : ", ") + s.pattern.pieces[piece].id;
    s.fail("the pieces sew into " + std::to_string(componentPiece.size()) +
           " separate surfaces, not one (a piece of each: " + names + ")");
  }
}

}  // namespace

double restArea(const std::array<Eigen::Vector2d, 3>& r) {
  const Eigen::Vector2d a = r[1] - r[0], b = r[2] - r[0];
  return 0.5 * std::fabs(a.x() * b.y() - a.y() * b.x());
}

double enclosedVolume(const std::vector<Eigen::Vector3d>& x, const std::vector<std::array<int, 3>>& triangles) {
  double v = 0;
  for (const auto& t : triangles) v += x[t[0]].dot(x[t[1]].cross(x[t[2]]));
  return v / 6.0;
}

SewnSurface sewPattern(const Pattern& pattern, const std::string& source, const SewOptions& options) {
  Sewing s{pattern, source, {}, {}, {}};
  if (pattern.pieces.empty()) s.fail("the pattern has no pieces");
  s.pieces.resize(pattern.pieces.size());
  for (int p = 0; p < static_cast<int>(pattern.pieces.size()); ++p) {
    const PatternPiece& piece = pattern.pieces[p];
    WorkPiece& w = s.pieces[p];
    w.tris = piece.triangles;
    for (std::size_t v = 0; v < piece.vertices2d.size(); ++v) s.addVertex(p, piece.vertices2d[v], piece.vertices3d[v]);
    findOutlineEdges(s, p);
  }
  SewnSurface out;
  for (const PatternSeam& seam : pattern.seams) {
    if (seam.sides.size() != 2) s.fail("seam " + seam.id + " has " + std::to_string(seam.sides.size()) + " sides, not 2");
    const Chain a = sideChain(s, seam.sides[0], "seam " + seam.id);
    const Chain b = sideChain(s, seam.sides[1], "seam " + seam.id);
    out.largestSeamMismatch =
        std::max(out.largestSeamMismatch, std::fabs(a.length() - b.length()) / std::max(a.length(), b.length()));
    stitch(s, a, b, options.weldShareOfEdge, out.mergedVertices, out.insertedVertices);
  }
  for (int p = 0; p < static_cast<int>(pattern.pieces.size()); ++p) {
    const WorkPiece& w = s.pieces[p];
    for (int k = 0; k < static_cast<int>(w.cover.size()); ++k)
      if (w.cover[k] != 1) {
        const int count = static_cast<int>(std::count_if(w.cover.begin(), w.cover.end(), [&](int c) { return c == w.cover[k]; }));
        s.fail(w.cover[k] == 0 ? "the seams do not close the pieces into a surface: " + std::to_string(count) + " outline edges of " +
                                     pattern.pieces[p].id + " are on no seam side, e.g. outline edge " + std::to_string(k)
                               : std::to_string(count) + " outline edges of " + pattern.pieces[p].id +
                                     " are on more than one seam side, e.g. outline edge " + std::to_string(k));
      }
    splitEdges(s, p);
  }
  // Weld: one vertex per class, at the mean of its members' 3D positions.
  const int globals = static_cast<int>(s.owner.size());
  std::vector<int> compact(globals, -1), firstMember, members;
  for (int g = 0; g < globals; ++g) {
    const int r = s.find(g);
    if (compact[r] < 0) {
      compact[r] = out.numVertices();
      out.positions.push_back(Eigen::Vector3d::Zero());
      out.vertexPiece.push_back(s.owner[g].first);
      firstMember.push_back(g);
      members.push_back(0);
    }
    const auto [p, v] = s.owner[g];
    out.positions[compact[r]] += s.pieces[p].xyz[v];
    ++members[compact[r]];
  }
  for (int v = 0; v < out.numVertices(); ++v) out.positions[v] /= members[v];
  for (int p = 0; p < static_cast<int>(pattern.pieces.size()); ++p) {
    out.pieceVertex.emplace_back();
    for (std::size_t v = 0; v < pattern.pieces[p].vertices2d.size(); ++v)
      out.pieceVertex.back().push_back(compact[s.find(s.pieces[p].global[v])]);
  }
  for (int p = 0; p < static_cast<int>(pattern.pieces.size()); ++p) {
    const WorkPiece& w = s.pieces[p];
    const Eigen::Vector2d g = pattern.pieces[p].grain.normalized(), across(-g.y(), g.x());
    std::map<std::pair<int, int>, int> edgeUse;
    for (const auto& t : w.tris)
      for (int c = 0; c < 3; ++c) ++edgeUse[std::minmax(t[c], t[(c + 1) % 3])];
    for (const auto& t : w.tris) {
      std::array<int, 3> tri{};
      std::array<Eigen::Vector2d, 3> rest;
      std::array<bool, 3> sewn{};
      for (int c = 0; c < 3; ++c) {
        tri[c] = compact[s.find(w.global[t[c]])];
        rest[c] = Eigen::Vector2d(g.dot(w.uv[t[c]]), across.dot(w.uv[t[c]]));
        sewn[c] = edgeUse[std::minmax(t[c], t[(c + 1) % 3])] == 1;
      }
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
        s.fail("sewing welds two corners of one triangle of " + pattern.pieces[p].id + " together (at " +
               s.vertexName(w.global[t[0]]) + "): its seam sides have vertices closer than the weld distance");
      out.triangles.push_back(tri), out.rest.push_back(rest), out.sewnEdge.push_back(sewn);
      out.trianglePiece.push_back(p);
    }
  }
  checkClosed(s, out, firstMember);
  if (enclosedVolume(out.positions, out.triangles) < 0)
    for (int t = 0; t < out.numTriangles(); ++t) {
      std::swap(out.triangles[t][1], out.triangles[t][2]);
      std::swap(out.rest[t][1], out.rest[t][2]);
      std::swap(out.sewnEdge[t][0], out.sewnEdge[t][2]);
    }
  return out;
}

}  // namespace plush
