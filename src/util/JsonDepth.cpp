#include "util/JsonDepth.h"

#include "mesh/Errors.h"

#include <algorithm>

namespace plush {

void checkJsonDepth(const std::string& text, const std::string& sourceName, const char* kind) {
  int depth = 0, deepest = 0;
  long long line = 1, deepLine = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth && deepLine == 0) deepLine = line;
      deepest = std::max(deepest, depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  if (deepLine > 0)
    throw InvalidInput(sourceName + ": arrays and objects nest " + std::to_string(deepest) + " levels deep, more than the " +
                       std::to_string(kMaxJsonDepth) + " " + kind + " may (e.g. from line " +
                       std::to_string(deepLine) + " on)");
}

}  // namespace plush
