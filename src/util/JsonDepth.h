// How deep a JSON text the programs read may nest, checked before it is
// parsed: nlohmann's parser takes memory and time by the level (a 10 MB
// params.json of '[' took 725 MB).
#pragma once

#include <string>

namespace plush {

/// How deep params.json (or a workbench project holding it) and pattern.json
/// may nest arrays and objects: params.json's own keys need 4 levels,
/// pattern.json's 8.
inline constexpr int kMaxJsonDepth = 64;

/// Throws InvalidInput naming `sourceName`, the depth and where the text goes
/// deeper than kMaxJsonDepth. Linear in the text, no allocation. `kind`
/// names the file in the message ("a parameter file", "a pattern file").
/// Every JSON the programs read passes it first: params.json, workbench
/// projects (CLI --params and the workbench's loader), pattern.json
/// (simulate's reader).
void checkJsonDepth(const std::string& text, const std::string& sourceName, const char* kind = "a parameter file");

}  // namespace plush
