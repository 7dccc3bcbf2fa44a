// Entry points of the mesh readers: file access and dispatch by format.
// The formats themselves are in OffReader/ObjReader/PlyReader/StlReader.cpp.
#include "mesh/MeshReader.h"

#include <filesystem>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "mesh/Errors.h"
#include "mesh/ReaderSupport.h"

namespace plush {

TriMesh readMesh(const std::string& path) {
  std::error_code ec;
  // An ifstream "opens" a directory on Linux and then reads nothing: say so.
  if (std::filesystem::is_directory(path, ec))
    throw InvalidInput(path + ": cannot open file (it is a directory)");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open file" + (errno ? " (" + std::string(std::strerror(errno)) + ")" : ""));
  std::string bytes;
  // Read into one allocation of the file's size: grown by doubling, the
  // string of a 100 MB file held 64 + 128 MB at its last step.
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec) bytes.reserve(static_cast<size_t>(size));
  }
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    bytes.append(buffer, static_cast<size_t>(in.gcount()));
  if (in.bad()) throw InvalidInput(path + ": cannot open file (read error)");

  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty() && extension[0] == '.') extension.erase(0, 1);
  return readMeshFromMemory(bytes, extension, path);
}

TriMesh readMeshFromMemory(const std::string& bytes, const std::string& formatHint,
                           const std::string& nameForMessages) {
  std::string format = detail::toLower(formatHint);
  if (!format.empty() && format[0] == '.') format.erase(0, 1);

  using Reader = TriMesh (*)(std::string_view, std::string_view);
  Reader reader = nullptr;
  if (format == "off")
    reader = detail::readOff;
  else if (format == "obj")
    reader = detail::readObj;
  else if (format == "ply")
    reader = detail::readPly;
  else if (format == "stl")
    reader = detail::readStl;
  else
    detail::fail(nameForMessages,
                 "unsupported file extension " +
                     (format.empty() ? std::string("(none)") : detail::quoteToken("." + format)) +
                     " (supported: .off, .obj, .ply, .stl)");

  if (detail::isBlank(bytes)) detail::fail(nameForMessages, "empty file");
  std::string_view content = bytes;
  // Text files saved by some Windows tools start with a UTF-8 byte order mark.
  // (Not for STL: there the first 80 bytes are an opaque binary header.)
  if (format != "stl" && content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  TriMesh mesh = reader(content, nameForMessages);
  // A file without faces is well-formed but useless for every later step.
  if (mesh.triangles.empty())
    detail::fail(nameForMessages,
                 "no faces found (" + std::to_string(mesh.positions.size()) + " vertices)");
  ensureFaceArrays(mesh);
  return mesh;
}

}  // namespace plush
