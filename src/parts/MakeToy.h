// A generated toy made whole: each part's closed surface, their union
// (watertight, remeshed to an even edge length) and, per face of the union,
// the part it came from.
#pragma once

#include "parts/ToyModel.h"

#include <vector>

namespace plush {

struct Toy {
  ToyModel model;
  std::vector<TriMesh> components;  // per part, closed
  TriMesh united;                   // the union, remeshed
  std::vector<int> facePart;        // per triangle of `united`: index into model.parts
};

/// `edgeLength` in the model's units (the toy stands about 2 tall).
Toy makeToy(unsigned seed, double edgeLength = 0.035);

}  // namespace plush
