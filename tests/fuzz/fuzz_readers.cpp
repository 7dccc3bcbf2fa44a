// libFuzzer target for the mesh readers. The first byte picks the format
// (off, obj, ply, stl), the rest is the file. InvalidInput is the expected
// answer to bad bytes; any other exception, a crash, a sanitizer report, a
// timeout or running out of memory is a finding.
//
// Build: clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined
//        -Isrc -I/usr/include/eigen3 tests/fuzz/fuzz_readers.cpp src/mesh/*Reader*.cpp
//        src/mesh/ReaderSupport.cpp src/mesh/TriMesh.cpp
// Run:   ./fuzz_readers -rss_limit_mb=512 -timeout=2 CORPUS_COPY tests/fuzz/corpus
#include <cstddef>
#include <cstdint>
#include <string>

#include "mesh/Errors.h"
#include "mesh/MeshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kFormats[] = {"off", "obj", "ply", "stl"};
  const std::string format = kFormats[data[0] % 4];
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const plush::TriMesh mesh = plush::readMeshFromMemory(bytes, format, "fuzz." + format);
    // What the readers promise: valid indices and complete per-face arrays.
    if (mesh.faceLabel.size() != mesh.triangles.size() ||
        mesh.sourceFace.size() != mesh.triangles.size())
      __builtin_trap();
    for (const auto& t : mesh.triangles)
      for (int v : t)
        if (v < 0 || v >= mesh.numVertices()) __builtin_trap();
  } catch (const plush::InvalidInput&) {
    // expected for malformed input
  }
  return 0;
}
