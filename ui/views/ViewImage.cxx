#include "ViewImage.h"

#include "util/StagedFiles.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace plush {
namespace {

vtkSmartPointer<vtkImageData> windowImage(vtkRenderWindow* window) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto pixels = vtkSmartPointer<vtkImageData>::New();
  pixels->DeepCopy(grab->GetOutput());
  return pixels;
}

void writePng(vtkImageData* pixels, const std::string& path) {
  StagedFiles staged;
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(staged.stage(path).string().c_str());
  writer->SetInputData(pixels);
  writer->Write();
  if (writer->GetErrorCode() != 0) throw std::runtime_error(path + ": cannot write the image");
  staged.commit();
}

}  // namespace

bool hasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

vtkSmartPointer<vtkImageData> renderViewImage(vtkRenderer* renderer, int width, int height) {
  // One off-screen window for every picture of the process: VTK aborts the
  // process when the X server refuses it a GL context, which a loaded
  // machine does now and then (a report asked for one per picture, twenty).
  // It lives until the process ends.
  static vtkRenderWindow* const window = [] {
    vtkRenderWindow* made = vtkRenderWindow::New();
    made->SetOffScreenRendering(1);
    return made;
  }();
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkImageData> pixels = windowImage(window);
  window->RemoveRenderer(renderer);  // the renderer may be drawn again elsewhere
  return pixels;
}

void writeViewPng(vtkRenderer* renderer, const std::string& path, int width, int height) {
  writePng(renderViewImage(renderer, width, height), path);
}

void writeWindowPng(vtkRenderWindow* window, const std::string& path) { writePng(windowImage(window), path); }

}  // namespace plush
