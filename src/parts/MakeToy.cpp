#include "parts/MakeToy.h"

#include "mesh/MeshRepair.h"
#include "parts/MeshUnion.h"

namespace plush {

Toy makeToy(unsigned seed, double edgeLength) {
  Toy toy;
  toy.model = makeToyModel(seed);
  for (const ToyPart& part : toy.model.parts) toy.components.push_back(partSurface(part, edgeLength));
  toy.united = meshUnion(toy.components);
  // The union's faces along the intersection curves are slivers; an even
  // remeshing makes a mesh the pattern stages take (and rounds the creases a
  // little, as stuffing does).
  remeshIsotropic(toy.united, edgeLength, 3);
  toy.facePart = labelFacesByPart(toy.united, toy.model);
  return toy;
}

}  // namespace plush
