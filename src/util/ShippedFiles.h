// Where the files PlushLab ships (the seam templates, the segmenter's
// weights, the point network's module) are: installed (cmake --install),
// they lie under the program's prefix, <prefix>/share/plushlab and
// <prefix>/lib/plushlab beside <prefix>/bin; in the build tree, where the
// build compiled in.
#pragma once

#include <string>

namespace plush {

/// `installed` (relative to the prefix, e.g. "share/plushlab/templates")
/// under the running program's prefix when it exists there, else `built`.
std::string shippedFile(const std::string& installed, const std::string& built);

}  // namespace plush
