// check_pattern PATTERN.json INPUT_MESH
// Runs the independent pattern checker (PatternCheck.h) on a pattern.json and
// the mesh it was made from. Prints one line per violation, then the figures
// recomputed from the geometry. Exit: 0 when the pattern passes, 1 when it has
// violations or cannot be parsed, 2 on bad arguments, 3 if the checker failed.
#include "PatternCheck.h"

#include <exception>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--version")) {
    std::cout << "check_pattern " PLUSH_VERSION "\n";
    return 0;
  }
  if (argc != 3) {
    std::cerr << "usage: check_pattern PATTERN.json INPUT_MESH\n";
    return 2;
  }
  std::ifstream file(argv[1]);
  if (!file) {
    std::cerr << argv[1] << ": cannot be opened\n";
    return 1;
  }
  nlohmann::json pattern;
  try {
    pattern = nlohmann::json::parse(file);
  } catch (const nlohmann::json::parse_error& e) {
    std::cerr << argv[1] << ": not valid JSON: " << e.what() << "\n";
    return 1;
  }
  plush::check::PatternReport report;
  try {
    report = plush::check::checkPattern(pattern, argv[2]);
  } catch (const std::exception& e) {  // the checker reports problems, it should never throw
    std::cerr << "check_pattern: internal failure: " << e.what() << "\n";
    return 3;
  }
  for (const auto& violation : report.violations) std::cout << violation << "\n";
  std::cout << "pieces " << report.pieces << ", seams " << report.seams
            << ", max area change " << report.maxAreaChange << ", max seam mismatch "
            << report.maxSeamMismatch << ", seam length " << report.seamLengthMm
            << " mm, surface " << report.surfaceAreaMm2 << " mm^2\n";
  std::cout << (report.ok() ? "OK" : "FAILED: " + std::to_string(report.violations.size()) +
                                         " violation(s)")
            << "\n";
  return report.ok() ? 0 : 1;
}
