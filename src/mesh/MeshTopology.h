// Combinatorial structure of a TriMesh: unique edges, the faces on each edge,
// and vertex neighbourhoods. Built once and shared by the checks and fields.
#pragma once

#include "mesh/TriMesh.h"

#include <array>
#include <vector>

namespace plush {

struct MeshTopology {
  std::vector<std::array<int, 2>> edges;        // unique undirected edges, a < b
  std::vector<std::vector<int>> edgeFaces;      // faces incident to each edge
  std::vector<std::array<int, 3>> faceEdges;    // edge index of (v0v1, v1v2, v2v0)
  // The other face on faceEdges[f][k], or -1 unless that edge has exactly two:
  // a flat copy of edgeFaces for the walks that run in every piece check.
  std::vector<std::array<int, 3>> faceAcross;
  std::vector<std::vector<int>> vertexNeighbours;  // 1-ring, sorted
  std::vector<std::vector<int>> vertexFaces;    // faces incident to each vertex
  std::vector<std::vector<int>> vertexEdges;    // edges incident to each vertex

  int numEdges() const { return static_cast<int>(edges.size()); }
};

/// Builds the topology. Vertex indices must be in range (readers guarantee it).
MeshTopology buildTopology(const TriMesh& mesh);

/// Vertices within `rings` edges of v, v excluded.
std::vector<int> ringNeighbourhood(const MeshTopology& topo, int v, int rings,
                                   std::vector<int>& scratchMark);

/// The topology edge joining vertices a and b, or -1 when they are not neighbours.
int edgeBetween(const MeshTopology& topo, int a, int b);

/// 3D length of every topology edge.
std::vector<double> edgeLengths(const TriMesh& mesh, const MeshTopology& topo);

/// Connected components over shared edges: component id per face, returns the count.
int faceComponents(const MeshTopology& topo, int numFaces, std::vector<int>& componentOfFace);

}  // namespace plush
