#include "Report.h"

#include "FieldView.h"
#include "PatternView.h"
#include "SeamsView.h"
#include "ViewImage.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"
#include "vtkPlushSeamCandidates.h"

#include <vtkCellData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plush {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string number(double v, const char* format = "%.4g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// The camera looking at the model from a side, with its up axis up.
CameraAxes side(const std::string& upAxis, const std::string& which) {
  std::string up = upAxis;
  if (!up.empty() && up[0] == '+') up.erase(0, 1);
  const bool zUp = !up.empty() && up.back() == 'z';
  const std::string front = zUp ? "y" : "-z", back = zUp ? "-y" : "z", left = zUp ? "x" : "x", right = zUp ? "-x" : "-x";
  return {which == "front" ? front : which == "back" ? back : which == "left" ? left : right, up};
}

}  // namespace

std::string fileNameOf(const std::string& label) {
  std::string out;
  for (char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') out += c;
    else if (c == ',' && (out.empty() || out.back() != '_')) out += '_';
  }
  return out.empty() ? "run" : out;
}

ReportBuilder::ReportBuilder(std::string directory, ReportOptions options)
    : directory_(std::move(directory)), options_(options) {
  std::filesystem::create_directories(directory_);
}

std::string ReportBuilder::image(const std::string& name, vtkRenderer* renderer) {
  writeViewPng(renderer, (std::filesystem::path(directory_) / name).string(), options_.imageSize, options_.imageSize);
  images_.push_back(name);
  return name;
}

void ReportBuilder::addRun(const std::string& label, PlushPipeline& pipeline, const PatternResult& result) {
  Run run;
  run.label = label;
  run.parameters = pipeline.parameters();
  run.pattern = result.pattern;
  run.seconds = pipeline.stageSeconds();
  for (const auto& [stage, s] : result.pattern.seconds) run.seconds.push_back({stage, s});
  vtkPolyData* pieces = pipeline.flattenFilter()->GetOutput(0);
  vtkPolyData* seams = pipeline.flattenFilter()->GetOutput(2);
  const std::string up = run.parameters.upAxis;
  if (runs_.empty()) {
    struct Field {
      const char* array;
      const char* caption;
      bool extremes, skeleton, edges;
    };
    const Field fields[] = {
        {"MeanCurvature", "mean curvature H", false, false, false},
        {"GaussianCurvature", "Gaussian curvature K", false, false, false},
        {"ConformalFactor", "conformal factor u with the extreme points (blue: tips)", true, false, false},
        {"BoneAgreement", "skeleton bones over the bone-weight agreement", false, true, false},
        {"Wg", "Wg, edge length term", false, false, true},
        {"Ws", "Ws, skeleton direction term", false, false, true},
        {"Wc", "Wc, curvature term", false, false, true},
        {"W", "W = Wg^alpha Ws^beta Wc^gamma (low: a good place for a seam)", false, false, true},
    };
    for (const Field& f : fields) {
      FieldViewOptions options;
      options.array = f.array;
      if (f.skeleton) options.meshOpacity = 0.5;
      if (f.edges) options.underlay = pipeline.fields();
      auto renderer = makeFieldView(f.edges ? pipeline.edges() : pipeline.fields(),
                                    f.extremes ? pipeline.extremePoints() : nullptr,
                                    f.skeleton ? pipeline.skeleton() : nullptr, options);
      setCameraAxes(renderer, side(up, "front"));
      fieldImages_.push_back({f.caption, image(std::string("field_") + f.array + ".png", renderer)});
    }
    for (const char* which : {"front", "back", "left", "right"}) {
      auto renderer = makeSeamsView(pieces, seams, nullptr, {});
      setCameraAxes(renderer, side(up, which));
      seamImages_.push_back({which, image(std::string("seams_") + which + ".png", renderer)});
    }
    auto pattern = makePatternView(pipeline.layoutFilter()->GetOutput(0), pipeline.layoutFilter()->GetOutput(1),
                                   pipeline.layoutFilter()->GetOutput(2), {});
    patternImage_ = image("pattern.png", pattern);
  }
  if (!label.empty()) {
    auto renderer = makeSeamsView(pieces, seams, nullptr, {});
    setCameraAxes(renderer, side(up, "front"));
    run.seamImage = image("sweep_" + fileNameOf(label) + ".png", renderer);
  }
  runs_.push_back(std::move(run));
}

void ReportBuilder::write(const std::string& meshName, const MeshCheckReport& check, const std::vector<std::string>& swept) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>PlushLab report: " << escaped(meshName)
       << "</title>\n<style>body{font-family:sans-serif;margin:2em}img{width:" << options_.imageSize / 2
       << "px;border:1px solid #ccc}figure{display:inline-block;margin:0.5em;text-align:center}"
          "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:0.2em 0.6em;text-align:right}"
          "th{background:#eee}</style></head><body>\n";
  html << "<h1>PlushLab report: " << escaped(meshName) << "</h1>\n<h2>Input</h2>\n<pre>" << escaped(check.text())
       << "</pre>\n";
  auto figures = [&](const std::vector<std::pair<std::string, std::string>>& list) {
    for (const auto& [caption, file] : list)
      html << "<figure><img src=\"" << file << "\" alt=\"" << escaped(caption) << "\"><figcaption>" << escaped(caption)
           << "</figcaption></figure>\n";
  };
  html << "<h2>Fields</h2>\n";
  figures(fieldImages_);
  html << "<h2>Seams and pieces</h2>\n";
  figures(seamImages_);
  html << "<h2>Pattern</h2>\n";
  figures({{"the pieces nested on the fabric", patternImage_}});

  const Run& first = runs_.front();
  html << "<h2>Parameters</h2>\n<table id=\"parameters\"><tr><th>key</th><th>value</th></tr>\n";
  std::istringstream json(parametersToJson(first.parameters));
  for (std::string line; std::getline(json, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    auto trim = [](std::string s) {
      while (!s.empty() && (s.front() == ' ' || s.front() == '"')) s.erase(0, 1);
      while (!s.empty() && (s.back() == ' ' || s.back() == ',' || s.back() == '"')) s.pop_back();
      return s;
    };
    html << "<tr><td>" << escaped(trim(key)) << "</td><td>" << escaped(trim(value)) << "</td></tr>\n";
  }
  html << "</table>\n";

  html << "<h2>Metrics</h2>\n<table id=\"metrics\"><tr>";
  for (const auto& name : swept) html << "<th>" << escaped(name) << "</th>";
  html << "<th>pieces</th><th>seam length (mm)</th><th>mean W along seams</th><th>largest area change</th>"
          "<th>largest seam mismatch</th><th>fabric length (mm)</th></tr>\n";
  for (const Run& run : runs_) {
    const Pattern& p = run.pattern;
    html << "<tr class=\"run\" data-run=\"" << (run.label.empty() ? "" : fileNameOf(run.label)) << "\" data-pieces=\""
         << p.pieces.size() << "\" data-seam-length=\"" << number(p.seamLengthMm, "%.3f") << "\">";
    const std::string json = parametersToJson(run.parameters);
    for (const auto& name : swept) {
      const auto at = json.find("\"" + name + "\":");
      html << "<td>" << (at == std::string::npos ? "" : escaped(json.substr(at + name.size() + 3, json.find_first_of(",\n", at) - at - name.size() - 3)))
           << "</td>";
    }
    html << "<td>" << p.pieces.size() << "</td><td>" << number(p.seamLengthMm, "%.1f") << "</td><td>"
         << number(p.meanSeamCost) << "</td><td>" << number(p.maxAreaChange) << "</td><td>" << number(p.maxSeamMismatch)
         << "</td><td>" << number(p.layout.fabricLengthMm, "%.0f") << "</td></tr>\n";
  }
  html << "</table>\n";
  if (runs_.size() > 1 || !runs_.front().label.empty()) {
    html << "<h2>Sweep</h2>\n<p>The seams from the front for every combination.</p>\n";
    std::vector<std::pair<std::string, std::string>> sheet;
    for (const Run& run : runs_) sheet.push_back({run.label, run.seamImage});
    figures(sheet);
  }
  html << "<h2>Stage timings (first run)</h2>\n<table id=\"timings\"><tr><th>stage</th><th>seconds</th></tr>\n";
  for (const auto& [stage, s] : first.seconds)
    html << "<tr><td>" << escaped(stage) << "</td><td>" << number(s, "%.3f") << "</td></tr>\n";
  html << "</table>\n</body></html>\n";
  const auto path = std::filesystem::path(directory_) / "report.html";
  const std::string partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << html.str();
    if (!out) throw std::runtime_error(partial + ": cannot write");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace plush
