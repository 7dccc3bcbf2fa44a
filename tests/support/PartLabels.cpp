#include "PartLabels.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shapes {

PartLabels readPartLabels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  auto fail = [&path](const std::string& why) { return std::runtime_error(path + ": " + why); };
  PartLabels out;
  std::string line, word;
  std::size_t faces = 0;
  bool runs = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    if (runs) {
      int part = -1;
      std::size_t count = 0;
      if (!(fields >> part >> count) || part < 0 || part >= static_cast<int>(out.names.size()))
        throw fail("bad run '" + line + "'");
      out.facePart.insert(out.facePart.end(), count, part);
      continue;
    }
    fields >> word;
    if (word == "mesh") {
      fields >> out.mesh;
    } else if (word == "faces") {
      fields >> faces;
    } else if (word == "part") {
      int id = -1;
      std::string name, category;
      fields >> id >> name >> category;
      if (id != static_cast<int>(out.names.size())) throw fail("parts must be numbered 0, 1, ... in order");
      plush::PartCategory value = plush::PartCategory::Other;
      for (int c = 0; c <= static_cast<int>(plush::PartCategory::Other); ++c)
        if (category == plush::partCategoryName(static_cast<plush::PartCategory>(c))) value = static_cast<plush::PartCategory>(c);
      out.names.push_back(name);
      out.categories.push_back(value);
    } else if (word == "runs") {
      runs = true;
    }
  }
  if (out.facePart.size() != faces || faces == 0)
    throw fail("the runs cover " + std::to_string(out.facePart.size()) + " faces, the header says " + std::to_string(faces));
  return out;
}

}  // namespace shapes
