// The commands that run the pipeline: info, fields, pattern, report.
#pragma once

#include "Parameters.h"
#include "PlushPipeline.h"
#include "Stuffing.h"

#include <string>
#include <vector>

namespace plushcli {

// plushlab info: the check report of MESH and whether its pattern will be mirror pairs.
int runInfo(const std::string& mesh, bool selfIntersections, bool fillHoles, bool wrap);

// Reads the mesh and brings the field stages up to date, reporting progress.
void runFieldStages(plush::PlushPipeline& pipeline, const std::string& mesh, const plush::Parameters& params,
                    bool quiet);

// plushlab fields: the field stages' outputs written to outDir.
int runFields(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
              bool quiet);

// `stuffing` null: the pattern only. Else the pattern is stuffed too, and
// compensated for it first when the request asks.
int runPattern(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
               bool quiet, bool timings, const StuffingRequest* stuffing);

// plushlab report: a pattern run per combination of the sweeps, their
// pictures and figures as report.html and report.pdf.
int runReport(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
              const std::vector<std::string>& sweepTexts, int imageSize, bool quiet, const StuffingRequest* stuffing);

}  // namespace plushcli
