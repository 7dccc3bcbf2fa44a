// libFuzzer target for the VTP and legacy VTK inputs: readMeshFile's VTK
// path (vtkXMLPolyDataReader / vtkPolyDataReader, vtkTriangleFilter, then
// our conversion to TriMesh). The first byte picks the format (vtp, vtk),
// the rest is the file. The bytes go to a file of this process because the
// VTK readers take a file name and readMeshFile checks it. InvalidInput is
// the expected answer to bad bytes; any other exception, a crash, a
// sanitizer report, a timeout or running out of memory is a finding.
//
// Only our code (filters/MeshFileIO.cxx, filters/PolyDataConversion.cxx and
// the core readers) is instrumented; the Debian VTK libraries are not, so a
// bad read inside VTK shows only when it faults (ASan still sees every
// allocation, so a huge one is an out-of-memory finding).
//
// Run: ./fuzz_vtk_readers -rss_limit_mb=512 -timeout=2 CORPUS_COPY tests/fuzz/corpus_vtk
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "MeshFileIO.h"
#include "mesh/Errors.h"

#include <vtkObject.h>

namespace {
std::string scratchName(const char* ext) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/fuzz_vtk_" + std::to_string(getpid()) + "." + ext;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (!std::getenv("FUZZ_VTK_VERBOSE")) vtkObject::GlobalWarningDisplayOff();  // the readers' messages reach us through observers
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kFormats[] = {"vtp", "vtk"};
  const char* format = kFormats[data[0] % 2];
  const std::string path = scratchName(format);
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 1 && std::fwrite(data + 1, 1, size - 1, f) != size - 1) __builtin_trap();
  std::fclose(f);
  try {
    const plush::TriMesh mesh = plush::readMeshFile(path);
    // What readMeshFile promises: valid indices and complete per-face arrays.
    if (mesh.faceLabel.size() != mesh.triangles.size() ||
        mesh.sourceFace.size() != mesh.triangles.size())
      __builtin_trap();
    if (!mesh.sourceVertex.empty() && mesh.sourceVertex.size() != mesh.positions.size())
      __builtin_trap();
    for (const auto& t : mesh.triangles)
      for (int v : t)
        if (v < 0 || v >= mesh.numVertices()) __builtin_trap();
  } catch (const plush::InvalidInput&) {
    // expected for malformed input
  }
  std::remove(path.c_str());
  return 0;
}
