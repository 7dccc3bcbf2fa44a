#include "ViewImage.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <stdexcept>

namespace plush {

void writeViewPng(vtkRenderer* renderer, const std::string& path, int width, int height) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  writeWindowPng(window, path);
  window->RemoveRenderer(renderer);  // the renderer may be drawn again elsewhere
}

void writeWindowPng(vtkRenderWindow* window, const std::string& path) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  const std::string partial = path + ".partial";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(partial.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error || writer->GetErrorCode() != 0) throw std::runtime_error(path + ": cannot write the image");
}

}  // namespace plush
