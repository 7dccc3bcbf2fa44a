// Mesh files as text: OFF, and OBJ with a group and a material per face
// label (which the OBJ reader turns back into FaceLabel).
#pragma once

#include "mesh/TriMesh.h"

#include <string>
#include <vector>

namespace plush {

/// OFF with 17 significant digits, so reading it back gives the same numbers.
std::string offText(const TriMesh& mesh);

/// OBJ; faces in runs of `faceGroup` (per triangle, an index into `groups`),
/// each run under "g <groups[k]>" and "usemtl <materials[k]>".
std::string objText(const TriMesh& mesh, const std::vector<int>& faceGroup, const std::vector<std::string>& groups,
                    const std::vector<std::string>& materials);

/// OBJ of polygons: `faces` index `positions` (from 0; written from 1).
std::string polygonObjText(const std::vector<Eigen::Vector3d>& positions, const std::vector<std::vector<int>>& faces);

/// OBJ with a group and a material "part_<label>" per face label.
std::string labelledObjText(const TriMesh& mesh);

}  // namespace plush
