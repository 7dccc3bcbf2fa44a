// What the plushlab commands share: exit codes, small option helpers.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace plushcli {

enum ExitCode { kDone = 0, kBadInput = 1, kBadArguments = 2, kInternal = 3, kNotConverged = 4 };

// The whole file; InvalidInput naming it when it cannot be opened.
std::string readTextFile(const std::string& path);

// A number within +-limit (CLI::Range lets NaN through).
CLI::Validator finiteWithin(double limit);

// --segmenter: where the parts of a model without face labels come from.
void addSegmenterOption(CLI::App* cmd, std::string& segmenter);

// --threads as given (0: the pipeline's default, all cores). Not a
// parameter: the pattern is the same for any count.
extern int seamThreads;

}  // namespace plushcli
