// plushlab-render: renders a fields.vtp to PNG (needs a display: run under xvfb-run).
//   plushlab-render fields.vtp --array ConformalFactor --extreme-points extreme_points.vtp
//                   --skeleton skeleton.vtp -o view.png [--width W --height H] [--look -z --up x]
#include "FieldView.h"
#include "ViewImage.h"

#include <CLI/CLI.hpp>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <iostream>

namespace {

vtkSmartPointer<vtkPolyData> readVtp(const std::string& path) {
  if (path.empty()) return nullptr;
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": cannot open file");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (std::filesystem::path(path).extension() == ".vtk") {
    vtkNew<vtkPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    out->ShallowCopy(reader->GetOutput());
  } else {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    out->ShallowCopy(reader->GetOutput());
  }
  if (out->GetNumberOfPoints() == 0) throw std::runtime_error(path + ": no points");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a PlushLab field to PNG"};
  std::string meshPath, extremePath, skeletonPath, outPath;
  plush::CameraAxes axes;
  plush::FieldViewOptions options;
  int width = 1000, height = 800;
  app.add_option("MESH", meshPath, "fields.vtp (or any .vtp or legacy .vtk mesh)")->required();
  app.add_option("--array", options.array, "point or cell array to colour by");
  app.add_option("--extreme-points", extremePath, "extreme_points.vtp to overlay");
  app.add_option("--skeleton", skeletonPath, "skeleton.vtp (or any lines, e.g. seams.vtp) to overlay");
  app.add_option("-o,--output", outPath, "PNG file to write")->required();
  app.add_option("--width", width, "image width in pixels")->check(CLI::Range(64, 8192));
  app.add_option("--height", height, "image height in pixels")->check(CLI::Range(64, 8192));
  const auto axisNames = CLI::IsMember({"x", "y", "z", "-x", "-y", "-z"});
  app.add_option("--look", axes.look, "axis the camera looks along (default: the thinnest extent)")->check(axisNames);
  app.add_option("--up", axes.up, "axis pointing up on screen (default: the middle extent)")->check(axisNames);
  app.add_option("--opacity", options.meshOpacity, "mesh opacity, below 1 shows the skeleton inside")
      ->check(CLI::Range(0.0, 1.0));
  app.set_version_flag("--version", "plushlab-render " PLUSH_VERSION);
  CLI11_PARSE(app, argc, argv);
  if (!plush::hasDisplay()) {
    std::cerr << "plushlab-render: error: " << plush::kNoDisplayMessage << "\n";
    return 2;
  }
  try {
    auto mesh = readVtp(meshPath);
    auto extremes = readVtp(extremePath);
    auto skeleton = readVtp(skeletonPath);
    auto renderer = plush::makeFieldView(mesh, extremes, skeleton, options);
    plush::setCameraAxes(renderer, axes);
    plush::writeViewPng(renderer, outPath, width, height);
  } catch (const std::exception& e) {
    std::cerr << "plushlab-render: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
