// ViewImage: a renderer drawn off screen to a PNG file (needs a display:
// run under xvfb-run when there is none). Written whole or not at all.
#pragma once

#include <string>

class vtkRenderWindow;
class vtkRenderer;

namespace plush {

/// Renders `renderer` at width x height pixels into `path` (via a temporary
/// name). Throws std::runtime_error when the file cannot be written.
void writeViewPng(vtkRenderer* renderer, const std::string& path, int width, int height);

/// What `window` shows (rendered) into `path`, the same way.
void writeWindowPng(vtkRenderWindow* window, const std::string& path);

}  // namespace plush
