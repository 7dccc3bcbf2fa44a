// pattern.json (version 1) from a Pattern. Doubles are written with a fixed
// number of digits, so the same pattern gives the same bytes.
#pragma once

#include "pattern/Pattern.h"

#include <string>

namespace plush {

std::string patternToJson(const Pattern& pattern);

}  // namespace plush
