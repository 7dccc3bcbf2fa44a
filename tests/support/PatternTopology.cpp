// A piece's triangles form a disk and its outline is their boundary loop.
#include "PatternCheckDetail.h"

#include <numeric>
#include <unordered_map>

namespace plush::check::detail {
namespace {

std::string edgeName(uint64_t key, const char* joint = "-") {
  return std::to_string(edgeFrom(key)) + joint + std::to_string(edgeTo(key));
}

}  // namespace

std::unordered_set<uint64_t> checkDisk(const std::vector<std::array<int, 3>>& triangles, int nv,
                                       const std::string& who, Context& ctx) {
  std::unordered_map<uint64_t, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++directed[edgeKey(t[k], t[(k + 1) % 3])];
  std::unordered_set<uint64_t> boundary;
  std::unordered_map<int, int> boundaryOut;  // vertex -> boundary edges leaving it
  int edges = 0, nonManifold = 0, sameDirection = 0;
  uint64_t exampleNonManifold = 0, exampleSame = 0;
  for (const auto& [key, count] : directed) {
    const int u = edgeFrom(key), v = edgeTo(key);
    const auto rev = directed.find(edgeKey(v, u));
    const int reverse = rev == directed.end() ? 0 : rev->second;
    if (reverse == 0 || u < v) ++edges;  // each undirected edge once
    if (count > 1) ++sameDirection, exampleSame = key;
    if (count + reverse > 2 && (reverse == 0 || u < v)) ++nonManifold, exampleNonManifold = key;
    if (count == 1 && reverse == 0) boundary.insert(key), ++boundaryOut[u];
  }
  if (nonManifold > 0)
    ctx.fail(who + ": " + std::to_string(nonManifold) +
             " edge(s) shared by more than 2 triangles, e.g. " + edgeName(exampleNonManifold));
  if (sameDirection > 0)
    ctx.fail(who + ": " + std::to_string(sameDirection) +
             " edge(s) used twice in the same direction (inconsistent orientation), e.g. " +
             edgeName(exampleSame, "->"));

  // A disk: one connected component, one boundary loop, Euler characteristic 1
  // (a torus with a hole also has one loop; a disk and a sphere have one component each).
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(nv, 0);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) used[t[k]] = 1, parent[find(t[k])] = find(t[(k + 1) % 3]);
  int vertices = 0, components = 0;
  for (int v = 0; v < nv; ++v)
    if (used[v]) ++vertices, components += find(v) == v;
  int pinched = -1;
  for (const auto& [v, count] : boundaryOut)
    if (count > 1) pinched = v;
  int loops = 0;
  if (pinched < 0) {  // every boundary vertex has one successor: count the cycles
    std::unordered_map<int, int> next;
    for (uint64_t key : boundary) next[edgeFrom(key)] = edgeTo(key);
    std::unordered_set<int> seen;
    for (const auto& entry : next) {
      if (seen.count(entry.first)) continue;
      ++loops;
      for (int v = entry.first; seen.insert(v).second && next.count(v);) v = next[v];
    }
  }
  const int euler = vertices - edges + static_cast<int>(triangles.size());
  if (components != 1)
    ctx.fail(who + ": triangles form " + std::to_string(components) + " components, expected 1");
  else if (pinched >= 0)
    ctx.fail(who + ": not a disk: boundary vertex " + std::to_string(pinched) +
             " has more than one boundary edge leaving it");
  else if (loops != 1 || euler != 1)
    ctx.fail(who + ": not a disk: " + std::to_string(loops) +
             " boundary loop(s), Euler characteristic " + std::to_string(euler));
  return boundary;
}

void checkOutline(const Piece& piece, const std::unordered_set<uint64_t>& boundary,
                  Context& ctx) {
  const std::string& who = piece.label;
  const std::vector<int>& outline = piece.outline;
  const int n = static_cast<int>(outline.size());
  std::unordered_set<int> visited;
  for (int k = 0; k < n; ++k)
    if (!visited.insert(outline[k]).second) {
      ctx.fail(who + ": outline visits vertex " + std::to_string(outline[k]) +
               " more than once (again at position " + std::to_string(k) + ")");
      break;
    }

  // Edge sets: outline edge k is outline[k] -> outline[k+1]; it must be a
  // boundary edge in the direction that keeps its triangle on the left.
  int reversed = 0, foreign = 0, exampleReversed = -1, exampleForeign = -1;
  std::unordered_set<uint64_t> covered;
  for (int k = 0; k < n; ++k) {
    const int u = outline[k], v = outline[(k + 1) % n];
    if (boundary.count(edgeKey(u, v))) {
      covered.insert(edgeKey(u, v));
    } else if (boundary.count(edgeKey(v, u))) {
      if (reversed++ == 0) exampleReversed = k;
    } else if (foreign++ == 0) {
      exampleForeign = k;
    }
  }
  const auto at = [&](int k) {
    return "outline edge " + std::to_string(k) + " (" +
           edgeName(edgeKey(outline[k], outline[(k + 1) % n]), "->") + ")";
  };
  if (reversed > 0)
    ctx.fail(who + ": " + std::to_string(reversed) +
             " outline edge(s) run clockwise (triangle on the right), e.g. " + at(exampleReversed));
  if (foreign > 0)
    ctx.fail(who + ": " + std::to_string(foreign) +
             " outline edge(s) are not boundary edges of the triangles, e.g. " +
             at(exampleForeign));
  if (covered.size() < boundary.size()) {
    uint64_t missing = 0;
    for (uint64_t key : boundary)
      if (!covered.count(key)) missing = key;
    ctx.fail(who + ": " + std::to_string(boundary.size() - covered.size()) +
             " boundary edge(s) of the triangles are not in the outline, e.g. " +
             edgeName(missing, "->"));
  }

  std::vector<Point2> polygon;
  for (int v : outline) polygon.push_back(piece.v2[v]);
  const SelfIntersection self = findSelfIntersection(polygon);
  if (self.found && n < 3)
    ctx.fail(who + ": outline has " + std::to_string(n) + " vertices, a polygon needs 3");
  else if (self.found && self.edgeA == self.edgeB)
    ctx.fail(who + ": outline is not a simple polygon: edge " + std::to_string(self.edgeA) +
             " has zero length");
  else if (self.found)
    ctx.fail(who + ": outline is not a simple polygon: edges " + std::to_string(self.edgeA) +
             " and " + std::to_string(self.edgeB) + " meet near (" + num(self.near[0]) + ", " +
             num(self.near[1]) + ")");
  const double area = signedArea(polygon);
  if (!(area > 0)) ctx.fail(who + ": outline area " + num(area) + " mm^2 is not positive");
}

}  // namespace plush::check::detail
