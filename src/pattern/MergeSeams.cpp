#include "pattern/MergeSeams.h"

#include <string>

namespace plush {
namespace {

bool isDart(const PatternSeam& seam) { return seam.sides.size() == 2 && seam.sides[0].piece == seam.sides[1].piece; }

// Whether `next` continues `seam`: on one piece it starts where `seam`
// ends, on the other it ends where `seam` starts (the second piece walks
// its outline the other way along the seam).
bool continues(const PatternSeam& seam, const PatternSeam& next, int& first, int& second) {
  if (seam.type != next.type || seam.sides.size() != 2 || next.sides.size() != 2 || isDart(seam) != isDart(next))
    return false;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const PatternSeamSide& s0 = seam.sides[a];
      const PatternSeamSide& s1 = seam.sides[1 - a];
      const PatternSeamSide& n0 = next.sides[b];
      const PatternSeamSide& n1 = next.sides[1 - b];
      if (s0.piece == n0.piece && s1.piece == n1.piece && s0.outlineTo == n0.outlineFrom &&
          n1.outlineTo == s1.outlineFrom && s0.outlineFrom != n0.outlineTo &&
          n1.outlineFrom != s1.outlineTo) {  // never a whole loop: a side needs two ends
        first = a, second = b;
        return true;
      }
    }
  return false;
}

}  // namespace

int mergeConsecutiveSeams(Pattern& pattern) {
  int merged = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < pattern.seams.size() && !changed; ++i)
      for (std::size_t j = 0; j < pattern.seams.size() && !changed; ++j) {
        int a = 0, b = 0;
        if (i == j || !continues(pattern.seams[i], pattern.seams[j], a, b)) continue;
        PatternSeam& seam = pattern.seams[i];
        const PatternSeam& next = pattern.seams[j];
        seam.sides[a].outlineTo = next.sides[b].outlineTo;
        seam.sides[a].length2d += next.sides[b].length2d;
        seam.sides[1 - a].outlineFrom = next.sides[1 - b].outlineFrom;
        seam.sides[1 - a].length2d += next.sides[1 - b].length2d;
        seam.length3d += next.length3d;
        pattern.seams.erase(pattern.seams.begin() + static_cast<std::ptrdiff_t>(j));
        ++merged;
        changed = true;
      }
  }
  for (std::size_t i = 0; i < pattern.seams.size(); ++i) pattern.seams[i].id = "S" + std::to_string(i + 1);
  return merged;
}

}  // namespace plush
