#include "mesh/MeshWriter.h"

#include <map>
#include <sstream>

namespace plush {
namespace {
void writeVertices(std::ostringstream& out, const std::vector<Eigen::Vector3d>& positions, const char* prefix) {
  for (const auto& p : positions) out << prefix << p.x() << " " << p.y() << " " << p.z() << "\n";
}
}  // namespace

std::string offText(const TriMesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << mesh.numVertices() << " " << mesh.numTriangles() << " 0\n";
  writeVertices(out, mesh.positions, "");
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

std::string objText(const TriMesh& mesh, const std::vector<int>& faceGroup, const std::vector<std::string>& groups,
                    const std::vector<std::string>& materials) {
  std::ostringstream out;
  out.precision(17);
  writeVertices(out, mesh.positions, "v ");
  int current = -1;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const int g = f < static_cast<int>(faceGroup.size()) ? faceGroup[f] : 0;
    if (g != current && g >= 0 && g < static_cast<int>(groups.size())) {
      out << "g " << groups[g] << "\nusemtl " << materials[g] << "\n";
      current = g;
    }
    const auto& t = mesh.triangles[f];
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return out.str();
}

std::string polygonObjText(const std::vector<Eigen::Vector3d>& positions, const std::vector<std::vector<int>>& faces) {
  std::ostringstream out;
  out.precision(17);
  writeVertices(out, positions, "v ");
  for (const auto& face : faces) {
    out << "f";
    for (int v : face) out << " " << v + 1;
    out << "\n";
  }
  return out.str();
}

std::string labelledObjText(const TriMesh& mesh) {
  std::map<int, int> group;
  for (int l : mesh.faceLabel) group.emplace(l, 0);
  std::vector<std::string> names;
  for (auto& [label, index] : group) {
    index = static_cast<int>(names.size());
    names.push_back("part_" + std::to_string(label));
  }
  std::vector<int> faceGroup;
  for (int l : mesh.faceLabel) faceGroup.push_back(group[l]);
  if (mesh.faceLabel.empty()) faceGroup.assign(mesh.numTriangles(), 0), names.push_back("part_0");
  return objText(mesh, faceGroup, names, names);
}

}  // namespace plush
