#include "ModelCommands.h"

#include "CliCommon.h"

#include "MeshFileIO.h"
#include "mesh/Errors.h"
#include "mesh/MeshWriter.h"
#include "mesh/Prepare.h"
#include "parts/MakeToy.h"
#include "parts/ToyPoints.h"
#include "templates/MakeTemplates.h"
#include "util/OutputDirectory.h"
#include "util/StagedFiles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <unistd.h>

namespace plushcli {

namespace fs = std::filesystem;

namespace {

// The model as the pipeline sees it (checked, oriented, unioned, unit
// diagonal) and its parts.
struct PreparedParts {
  plush::PreparedMesh prepared;
  plush::ModelParts parts;
};

PreparedParts preparedParts(const std::string& mesh, plush::Segmenter segmenter) {
  PreparedParts out;
  out.prepared = plush::prepareMesh(plush::readMeshFile(mesh), fs::path(mesh).filename().string());
  out.parts = plush::modelParts(out.prepared.mesh, segmenter);
  return out;
}

}  // namespace

// The toy of one seed: toy.off (the union), toy.obj (the union with a group
// per part and a material per category), components/ (each part closed) and
// toy.json (the parts and the part of every face of toy.off).
int runMakeToy(unsigned seed, double edgeLength, double blend, const std::string& outDir, bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const plush::OutputDirectory claimed(outDir, {}, {});
  plush::Toy toy = plush::makeToy(seed, edgeLength);
  if (blend > 0) {
    // Smooth junctions: the union's creases become fillets, and each face
    // belongs to the part it now lies nearest.
    toy.united = plush::blendJunctions(toy.united, toy.model, blend);
    toy.facePart = plush::labelFacesByPart(toy.united, toy.model);
  }
  plush::StagingDirectory stage{fs::path(outDir)};
  auto write = [&](const fs::path& name, const std::string& text) {
    fs::create_directories((stage.path() / name).parent_path());
    std::ofstream out(stage.path() / name, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error((fs::path(outDir) / name).string() + ": cannot write");
  };
  std::vector<std::string> groups, materials;
  nlohmann::json parts = nlohmann::json::array();
  std::vector<double> area(toy.model.parts.size(), 0.0);
  for (int f = 0; f < toy.united.numTriangles(); ++f) area[toy.facePart[f]] += plush::triangleArea(toy.united, f);
  for (std::size_t k = 0; k < toy.model.parts.size(); ++k) {
    const plush::ToyPart& part = toy.model.parts[k];
    char file[64];
    std::snprintf(file, sizeof file, "components/%02zu_%s.off", k, part.name.c_str());
    write(file, plush::offText(toy.components[k]));
    groups.push_back(part.name);
    materials.push_back(plush::partCategoryName(part.category));
    parts.push_back({{"name", part.name},
                     {"category", plush::partCategoryName(part.category)},
                     {"shape", part.shape == plush::ToyPart::Shape::Capsule ? "capsule" : "ellipsoid"},
                     {"file", file},
                     {"area", area[k]}});
  }
  write("toy.off", plush::offText(toy.united));
  {
    // The parts as one file of intersecting closed components, as a designer's model is.
    plush::TriMesh all;
    for (const plush::TriMesh& c : toy.components) {
      const int offset = all.numVertices();
      all.positions.insert(all.positions.end(), c.positions.begin(), c.positions.end());
      for (auto t : c.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }
    write("components.off", plush::offText(all));
  }
  write("toy.obj", plush::objText(toy.united, toy.facePart, groups, materials));
  const nlohmann::json manifest = {{"format", "plushlab-toy"}, {"version", 1},       {"seed", seed},
                                   {"edge_length", edgeLength}, {"blend", blend},  {"parts", parts},
                                   {"face_part", toy.facePart}};
  write("toy.json", manifest.dump(1) + "\n");
  stage.commit();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: toy " << seed << ": " << toy.model.parts.size() << " parts, union of "
              << toy.united.numVertices() << " vertices and " << toy.united.numTriangles() << " faces in "
              << std::fixed << std::setprecision(2) << seconds << " s; wrote toy.off, toy.obj, toy.json, components.off and "
              << toy.components.size() << " components to " << outDir << "\n";
  }
  return kDone;
}

int runMakeTemplates(const std::string& outDir, bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const plush::OutputDirectory claimed(outDir, {}, {});
  const std::vector<plush::SeamTemplate> library = plush::makeTemplateLibrary();
  plush::StagingDirectory stage{std::filesystem::path(outDir)};
  plush::writeTemplateLibrary(library, stage.path().string());
  stage.commit();
  if (!quiet) {
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: wrote " << library.size() << " templates (library.json, README.md, a mesh and a sphere "
              << "per template) to " << outDir << " in " << std::fixed << std::setprecision(1) << total << " s\n";
    for (const plush::SeamTemplate& t : library)
      std::cerr << "  " << std::setw(18) << std::left << t.name << std::setw(7) << t.category << t.seams.size()
                << " seams, " << t.structureLines.size() << " structure lines: " << t.design << "\n";
  }
  return kDone;
}

// The parts of a model, one line each, in the input's units.
int runParts(const std::string& mesh, plush::Segmenter segmenter) {
  const PreparedParts p = preparedParts(mesh, segmenter);
  const std::vector<plush::PartSummary> summaries = plush::summarizeParts(p.prepared.mesh, p.parts);
  std::cout << fs::path(mesh).filename().string() << ": " << p.parts.parts << " parts (from the " << p.parts.source
            << ")\n" << std::fixed;
  for (int k = 0; k < p.parts.parts; ++k) {
    const Eigen::Vector3d c = p.prepared.transform.toOriginal(summaries[k].centroid);
    std::cout << "  part " << k << (p.parts.categories.empty() ? "" : " (" + p.parts.categories[k] + ")") << ": "
              << std::setprecision(1) << 100.0 * summaries[k].areaFraction
              << " % of the surface, centre " << std::setprecision(4) << c.x() << " " << c.y() << " " << c.z() << "\n";
  }
  return kDone;
}

// Part `part` moved by `placement` (translation in the input's units) and
// merged back, written as OBJ with a group and material per face label.
int runEditPart(const std::string& mesh, int part, plush::PartPlacement placement, const std::string& output,
                plush::Segmenter segmenter, bool quiet) {
  std::error_code ignored;
  if (fs::equivalent(mesh, output, ignored))
    throw CLI::ValidationError("--output", output + " is the input mesh; write the edited model to another file");
  // A folder cannot be the file written: refused before the work, as an
  // output directory that cannot be used is.
  if (output.empty() || output.back() == '/' || fs::is_directory(output))
    throw CLI::ValidationError("--output", output + " is a directory, not a file: name the OBJ file to write (e.g. " +
                                               (fs::path(output) / "edited.obj").lexically_normal().string() + ")");
  if (const fs::path folder = fs::absolute(output).parent_path(); fs::is_directory(folder) && ::access(folder.c_str(), W_OK) != 0)
    throw CLI::ValidationError("--output", output + ": cannot write into " + folder.string() + " (" + std::strerror(errno) + ")");
  const auto start = std::chrono::steady_clock::now();
  const PreparedParts p = preparedParts(mesh, segmenter);
  // A part the model does not have is a bad argument (exit 2), as a bad
  // --scale is; plushlab parts lists them.
  const int parts = p.parts.facePart.empty() ? 0 : *std::max_element(p.parts.facePart.begin(), p.parts.facePart.end()) + 1;
  if (part < 0 || part >= parts)
    throw CLI::ValidationError("--part", std::to_string(part) + " is not a part of " + fs::path(mesh).filename().string() +
                                             " (it has parts 0 to " + std::to_string(parts - 1) + "; plushlab parts lists them)");
  placement.translation *= p.prepared.transform.scale;
  plush::EditedModel edited = plush::editPart(p.prepared.mesh, p.parts.facePart, part, placement);
  for (auto& v : edited.mesh.positions) v = p.prepared.transform.toOriginal(v);
  plush::StagedFiles staged;
  staged.write(output, plush::labelledObjText(edited.mesh));
  staged.commit();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: part " << part << " of " << p.parts.parts << " (from the " << p.parts.source
              << ") merged back: " << edited.mesh.numVertices() << " vertices, " << edited.mesh.numTriangles()
              << " faces, in " << std::fixed << std::setprecision(2) << seconds
              << " s; wrote " << output << "\n";
  }
  return kDone;
}

}  // namespace plushcli
