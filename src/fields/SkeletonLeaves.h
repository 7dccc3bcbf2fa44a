// Clean-up of a curve skeleton's leaves.
//
// Mean curvature flow leaves short spurs (a heel, a bump on the belly) and
// retracts real leaves from the tips of limbs by about the limb's radius.
// Spurs are pruned first; the remaining leaves are then moved out to the
// tips, where the protrusions (and the extreme points) are.
#pragma once

#include "fields/CurveSkeleton.h"

namespace plush {

/// Removes spurs. For a terminal chain (leaf up to the first junction J) let
/// d = unit(leaf - J) and reach = max (p - J) . d over the mesh vertices that
/// collapsed onto the chain: how far the limb sticks out of J along its own
/// direction. The chain is a spur when reach < minReach * r(J), r(J) being
/// J's distance to the nearest mesh vertex. Real limbs (ears, feet, horns)
/// reach more than twice the radius of the body they leave, a heel a little
/// less; the default lies between. The chain's vertices go to J; nodes are
/// renumbered. Returns the number of chains removed.
int pruneSpurs(CurveSkeleton& skeleton, const TriMesh& mesh, double minReach = 1.8);

/// For each node of degree 1: among the mesh vertices collapsed onto the
/// last `lookBack` nodes of its chain, the one farthest from the node
/// `lookBack` steps inward becomes the leaf's position, when it is farther
/// than the leaf (a foot whose chain ends at the sole reaches its toes).
/// Returns the number of leaves moved.
int extendLeavesToSurface(CurveSkeleton& skeleton, const TriMesh& mesh, int lookBack = 8);

}  // namespace plush
