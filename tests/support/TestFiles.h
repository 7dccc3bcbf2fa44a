// Small file helpers shared by the end-to-end tests.
#pragma once

#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace plush::testing {

/// The surface a pattern written to `dir` refers to: symmetric.obj,
/// wrapped.obj, filled.obj or union.obj beside it when the run wrote one,
/// else `mesh` (the input).
inline std::string patternSurface(const std::filesystem::path& dir, const std::string& mesh) {
  for (const char* name : {"symmetric.obj", "wrapped.obj", "filled.obj", "union.obj"})
    if (std::filesystem::exists(dir / name)) return (dir / name).string();
  return mesh;
}

/// An empty place in the temporary directory for a test's output: what an
/// earlier run left there is removed; the directory itself is not made.
inline std::filesystem::path freshDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("plushlab-e2e-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

/// The whole file, or "" when it cannot be read.
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `compressed` (a zlib stream) inflated, or "" when it is not one.
inline std::string inflated(const std::string& compressed) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return "";
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size());
  std::string out;
  char buffer[1 << 16];
  int status = Z_OK;
  while (status == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    status = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
  }
  inflateEnd(&z);
  return status == Z_STREAM_END ? out : "";
}

/// A PDF with its compressed page streams (`/Filter /FlateDecode >>`, as
/// PlushLab writes them) inflated in place, for tests that read what the
/// pages draw. The byte offsets no longer hold.
inline std::string withPagesInflated(const std::string& pdf) {
  const std::string marker = " /Filter /FlateDecode >>\nstream\n";
  std::string out;
  std::size_t at = 0;
  for (std::size_t found; (found = pdf.find(marker, at)) != std::string::npos;) {
    const std::size_t begin = found + marker.size(), end = pdf.find("\nendstream", begin);
    if (end == std::string::npos) break;
    out += pdf.substr(at, found - at) + " >>\nstream\n" + inflated(pdf.substr(begin, end - begin));
    at = end;
  }
  return out + pdf.substr(at);
}

}  // namespace plush::testing
