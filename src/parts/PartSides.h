// Part sides: each part of a toy cut into the sides a plush designer gives
// it before any seam cost is asked. A flat part (an ear, a fin) becomes a
// front and a back; a round part (a body, a head) a front and a back about
// its silhouette, seen along the direction it faces most (on a symmetric
// toy, a direction in the mirror plane, so the sides are symmetric too); a
// limb (an arm, a leg) inner and outer sides or front and back, and a pad
// where its end is blunt (a sole, a paw). The sides' boundaries are then
// seams like the part boundaries, and W decides the seams inside them.
#pragma once

#include "fields/MirrorPlane.h"
#include "mesh/MeshTopology.h"

#include <vector>

namespace plush {

enum class PartShape { Limb, Flat, Round };

struct PartSidesOptions {
  // Of the normal tensor's eigenvalues (they sum to 1): a part whose
  // normals crowd along one direction (the largest over this) is flat.
  double flatShare = 0.55;
  // A part with one neighbour and less of the surface than this is a limb.
  double maxLimbShare = 0.15;
  // A limb's end facing along its axis by more than this cosine (give or
  // take tiedCosine) is a pad when it holds this share of the limb's area.
  double padCosine = 0.55;
  double minPadShare = 0.08;
  // A limb pointing this far from the mirror plane's normal (sine) has inner
  // and outer sides.
  double limbAwaySine = 0.6;
  // Faces facing the side direction this much (cosine) are tied to their
  // side; between them the minimum cut finds the side seam.
  double tiedCosine = 0.35;
  // A face on the side it does not face costs this times its area over the
  // mean face area times the cosine, against edge capacities of at most 1.
  double facingWeight = 0.5;
  // Sides are kept when each is this wide (twice its area over its
  // outline's length: a strip's width, a disc's radius), as a share of the
  // model's largest extent; pads when they and the rest are. 0.05: 15 mm on
  // a toy of 300 mm (docs/experiments.md, "Part sides").
  double minSideShare = 0.05;
  // A patch of a side under this share of the side's largest patch goes to
  // the other side (docs/experiments.md, "Part sides on every closed sample").
  double islandShare = 0.25;
  // Parts with less of the surface than this stay whole.
  double minPartShare = 0.004;
};

struct PartSide {
  int part = -1;
  PartShape shape = PartShape::Round;
  Eigen::Vector3d facing = Eigen::Vector3d::Zero();  // the side direction (zero: no sides)
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();    // a limb's: from where it joins to its centroid
  bool pad = false;                                  // a limb's blunt end is a piece of its own
};

struct PartSidesResult {
  std::vector<int> faceSide;      // per face: its part's id, or a new id (>= the part count) for a back side or a pad
  std::vector<PartSide> parts;    // per part id of the input
};

/// `facePart`: a part id per face, 0..parts-1. `plane`: the toy's mirror
/// plane, if it has one. Deterministic.
PartSidesResult splitPartSides(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                               const MirrorPlane* plane, const PartSidesOptions& options = {});

}  // namespace plush
