// A minimum cut over the faces of a mesh region whose capacities come from
// the dihedral angles, and the distances over faces that choose the region
// and its ties (Katz and Tal's AngDist, as the data-driven paper's
// section 4.1 uses it): cutting across a concave crease is cheap, across a
// smooth or convex edge dear. Boost's Boykov-Kolmogorov max-flow.
#pragma once

#include "mesh/MeshTopology.h"

#include <limits>
#include <vector>

namespace plush {

struct AngDistWeights {
  double concaveMu = 1.0;  // AngDist = mu (1 - cos alpha) across a concave edge
  double convexMu = 0.1;   // and across a convex one
};

/// True when the faces on edge e meet in a concave fold (a valley, seen from outside).
bool isConcaveEdge(const TriMesh& mesh, const MeshTopology& topo, int e);
/// The cosine of the angle between the normals of the two faces on edge e (1: flat).
double foldCosine(const TriMesh& mesh, const MeshTopology& topo, int e);

/// Distances between face centroids across shared edges, from `sources`
/// (distance 0), through the faces with in[f] only, and no farther than
/// `reach`; infinity elsewhere.
std::vector<double> faceDistances(const TriMesh& mesh, const MeshTopology& topo, const std::vector<char>& in,
                                  const std::vector<int>& sources,
                                  double reach = std::numeric_limits<double>::infinity());

struct FaceCut {
  std::vector<char> sourceSide;  // per face of the mesh: 1 on the source's side (region faces only)
  double cost = 0.0;             // the cut's capacity
};

/// What it costs to put a face on either side, beside the edges' costs
/// (per face of the mesh; a segmenter's -log probabilities).
struct FaceSideCosts {
  std::vector<double> source, sink;
};

/// The minimum cut of `region` (faces of the mesh; cut edges only between
/// two region faces) separating the faces tied to the source (tie[f] & 1)
/// from those tied to the sink (tie[f] & 2). Capacity of an edge: 1 / (1 + AngDist /
/// mean AngDist over the region); with `sides`, a face on the source side
/// also costs sides->source[f], on the sink side sides->sink[f].
FaceCut minimumFaceCut(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& region,
                       const std::vector<char>& tie, const AngDistWeights& weights = {},
                       const FaceSideCosts* sides = nullptr);

}  // namespace plush
