// The sewing order: darts first, then small pieces onto their neighbours
// (ears, paws and limbs are finished before they join the body), and last a
// long, straight, low-lying seam sewn only partly, left open for stuffing.
#pragma once

#include "pattern/Pattern.h"

#include <string>
#include <vector>

namespace plush {

/// Fills `sewingOrder`, `openingSeam` with its range (`openingFromMm`,
/// `openingToMm`, seam arc lengths) and `sewingMinutes`. `up` is the model's
/// up direction (vertices_3d coordinates); the opening goes on the seam with
/// the best length x straightness, favouring low seams.
void planSewing(Pattern& pattern, const Eigen::Vector3d& up);

/// The printable sewing sheet: pieces to cut, then the steps, as text lines.
std::vector<std::string> sewingSheet(const Pattern& pattern);

}  // namespace plush
