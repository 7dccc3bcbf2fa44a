#include "MeshFileIO.h"

#include "PolyDataConversion.h"
#include "mesh/Errors.h"
#include "mesh/MeshReader.h"
#include "util/StagedFiles.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkCommand.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>

namespace fs = std::filesystem;

namespace plush {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// VTK readers report problems through events, not exceptions: collect the first message.
struct ErrorCollector {
  std::string message;
  static void OnError(vtkObject*, unsigned long, void* self, void* callData) {
    auto* collector = static_cast<ErrorCollector*>(self);
    if (collector->message.empty() && callData) collector->message = static_cast<const char*>(callData);
  }
};

template <class Reader>
vtkSmartPointer<vtkPolyData> readWithVtk(const std::string& path) {
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&ErrorCollector::OnError);
  callback->SetClientData(&errors);
  vtkNew<Reader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->AddObserver(vtkCommand::WarningEvent, callback);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  if (!errors.message.empty() || !output) {
    std::string first = errors.message.substr(0, errors.message.find('\n'));
    throw InvalidInput(path + ": not a readable VTK poly data file" +
                       (first.empty() ? std::string() : " (" + first + ")"));
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(output);
  return copy;
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> extensions{"off", "obj", "ply", "stl", "vtp", "vtk"};
  return extensions;
}

TriMesh readMeshFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != "vtp" && ext != "vtk") return readMesh(path);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InvalidInput(path + ": cannot open file");
  if (fs::file_size(path, ec) == 0) throw InvalidInput(path + ": empty file");
  vtkSmartPointer<vtkPolyData> raw = ext == "vtp" ? readWithVtk<vtkXMLPolyDataReader>(path)
                                                  : readWithVtk<vtkPolyDataReader>(path);
  // Strips and polygons become triangles and the cell arrays are carried
  // along, so a SourceFace array made first keeps the file's face ids.
  if (!raw->GetCellData()->GetArray("SourceFace")) {
    vtkNew<vtkIntArray> ids;
    ids->SetName("SourceFace");
    ids->SetNumberOfValues(raw->GetNumberOfCells());
    for (vtkIdType c = 0; c < raw->GetNumberOfCells(); ++c) ids->SetValue(c, static_cast<int>(c));
    raw->GetCellData()->AddArray(ids);
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(raw);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  TriMesh mesh = toTriMesh(triangulate->GetOutput());
  if (mesh.triangles.empty() && raw->GetNumberOfCells() > 0)
    throw InvalidInput(path + ": the file has " + std::to_string(raw->GetNumberOfCells()) +
                       " cells but no polygons");
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (v < 0 || v >= mesh.numVertices())
        throw InvalidInput(path + ": a polygon uses vertex " + std::to_string(v) + " outside 0.." +
                           std::to_string(mesh.numVertices() - 1));
  return mesh;
}

namespace {

// Writes `files`, then the texts `texts()` gives once they are written
// (a throw from it writes nothing), all under temporary names first.
void writeFiles(const std::string& directory, const std::vector<std::pair<std::string, vtkPolyData*>>& files,
                const std::function<const TextFiles&()>& texts) {
  StagedFiles staged;
  for (const auto& [name, data] : files) {
    const fs::path final = fs::path(directory) / name;
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(staged.stage(final).string().c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error("cannot write " + final.string());
  }
  for (const auto& [name, text] : texts()) staged.write(fs::path(directory) / name, text);
  staged.commit();
}

}  // namespace

void writePolyDataFiles(const std::string& directory,
                        const std::vector<std::pair<std::string, vtkPolyData*>>& files,
                        const TextFiles& textFiles) {
  writeFiles(directory, files, [&]() -> const TextFiles& { return textFiles; });
}

void writePolyDataFiles(const std::string& directory,
                        const std::vector<std::pair<std::string, vtkPolyData*>>& files,
                        const std::function<TextFiles()>& makeTexts) {
  std::future<TextFiles> pending = std::async(std::launch::async, makeTexts);
  TextFiles made;
  writeFiles(directory, files, [&]() -> const TextFiles& { return made = pending.get(); });
}

}  // namespace plush
