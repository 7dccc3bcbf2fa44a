// ViewImage: a renderer drawn off screen to pixels or a PNG file (needs a
// display: run under xvfb-run when there is none). Files are written whole
// or not at all.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;

namespace plush {

/// Whether there is an X display to draw on: VTK's windows need one, off
/// screen too, and abort the program without it.
bool hasDisplay();

/// What a program that draws says without a display.
inline constexpr const char* kNoDisplayMessage =
    "there is no display to draw the pictures on (DISPLAY is not set): run it under xvfb-run -a";

/// `renderer` drawn at width x height pixels in an off-screen window of its
/// own (rows from the bottom, RGB); the renderer is free again afterwards.
vtkSmartPointer<vtkImageData> renderViewImage(vtkRenderer* renderer, int width, int height);

/// Renders `renderer` at width x height pixels into `path` (via a temporary
/// name). Throws std::runtime_error when the file cannot be written.
void writeViewPng(vtkRenderer* renderer, const std::string& path, int width, int height);

/// What `window` shows (rendered) into `path`, the same way.
void writeWindowPng(vtkRenderWindow* window, const std::string& path);

}  // namespace plush
