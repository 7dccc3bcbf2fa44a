#include "CliCommon.h"

#include "Parameters.h"
#include "mesh/Errors.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace plushcli {

int seamThreads = 0;

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw plush::InvalidInput(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A number within +-limit (CLI::Range lets NaN through).
CLI::Validator finiteWithin(double limit) {
  return CLI::Validator(
      [limit](std::string& text) {
        double value = 0;
        try {
          value = std::stod(text);
        } catch (const std::exception&) {
          return std::string("not a number: ") + text;
        }
        if (std::isfinite(value) && std::abs(value) <= limit) return std::string();
        std::ostringstream s;
        s << "Value " << text << " is not a finite number within +-" << limit;
        return s.str();
      },
      "FINITE");
}

// --segmenter: where the parts of a model without face labels come from.
void addSegmenterOption(CLI::App* cmd, std::string& segmenter) {
  cmd->add_option("--segmenter", segmenter,
                  "the parts of a model without face labels: sdf (shape diameter function split at creases) or "
                  "learned (the point network trained on generated toys); the graph cut refines both")
      ->default_val(plush::nameOf(plush::kSegmenters, plush::Parameters{}.segmenter))
      ->check(CLI::IsMember(plush::namesOf(plush::kSegmenters)));
}

}  // namespace plushcli
