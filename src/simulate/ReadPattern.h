// Reading pattern.json (DESIGN.md section 5, version 1) back into a Pattern,
// as far as sewing it needs: the source, every piece's flat and 3D vertices,
// triangles, outline and grain, and every seam's sides. Layout, sewing order,
// notches and metrics are not read.
//
// The reader refuses (plush::InvalidInput, the message naming the file, the
// problem and one example) a file that is not JSON, another format or
// version, a piece whose triangles or outline name vertices it does not have,
// a seam side naming a piece that does not exist or outline positions out of
// range. Whether the seams close the pieces into one surface is the sewing's
// check (simulate/Sew.h).
#pragma once

#include "pattern/Pattern.h"

#include <string>

namespace plush {

/// Reads `path`; throws InvalidInput naming `path`.
Pattern readPatternFile(const std::string& path);

/// The same from the file's text; `name` stands for the file in messages.
Pattern readPatternJson(const std::string& text, const std::string& name);

}  // namespace plush
