// Hand labels of a sample mesh's parts (tests/data/labels/NAME.parts, made
// by tests/tools/label_real_meshes.py): a part per face of the sample as
// libcgal-demo ships it, with each part's name and category.
#pragma once

#include "parts/ToyModel.h"

#include <string>
#include <vector>

namespace shapes {

struct PartLabels {
  std::string mesh;                                // the sample's file name
  std::vector<std::string> names;                  // per part
  std::vector<plush::PartCategory> categories;     // per part
  std::vector<int> facePart;                       // per face of the sample
};

/// Throws std::runtime_error naming `path` when it is not a labels file.
PartLabels readPartLabels(const std::string& path);

}  // namespace shapes
