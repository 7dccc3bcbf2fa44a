// Readers for the mesh formats the core understands: OFF/COFF, OBJ, PLY, STL.
// (VTP/VTK are read in filters/ with VTK's readers.)
#pragma once

#include "mesh/TriMesh.h"

#include <string>

namespace plush {

/// Reads a mesh file, choosing the format by extension (case-insensitive):
/// .off (OFF, COFF, with optional face colours), .obj (usemtl/g groups become
/// face labels), .ply (ascii and binary, face or vertex colours), .stl (ascii
/// and binary; identical positions are welded into one vertex).
/// Polygons are triangulated as fans; sourceFace records the polygon index.
/// Face labels: distinct material/group names or colours numbered 0, 1, ...
/// in order of first appearance; with vertex colours only, the majority
/// colour of a triangle's corners.
/// Never allocates more than the file can hold: counts in headers are checked
/// against the bytes that are actually there.
/// Throws InvalidInput naming the file, the problem and an example
/// (line number or element index) on any malformed content.
TriMesh readMesh(const std::string& path);

/// Same, from bytes in memory; `formatHint` is the extension ("off", "obj",
/// "ply", "stl") and `nameForMessages` is what errors call the source.
TriMesh readMeshFromMemory(const std::string& bytes, const std::string& formatHint,
                           const std::string& nameForMessages);

}  // namespace plush
