#include "Report.h"

#include "FieldView.h"
#include "MetricsPlot.h"
#include "PatternView.h"
#include "SeamsView.h"
#include "ViewImage.h"
#include "pattern/PdfFile.h"
#include "util/StagedFiles.h"
#include "util/XmlEscape.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"

#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plush {
namespace {


std::string number(double v, const char* format = "%.4g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}


// A parameter by its params.json key (null when there is none).
nlohmann::json parameter(const Parameters& p, const std::string& name) {
  const nlohmann::json j = nlohmann::json::parse(parametersToJson(p));
  return j.contains(name) ? j[name] : nlohmann::json();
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

ReportRun reportRunOf(PlushPipeline& pipeline, const PatternResult& result) {
  ReportRun r;
  r.parameters = pipeline.parameters();
  r.fields = pipeline.fields(), r.edges = pipeline.edges(), r.skeleton = pipeline.skeleton();
  r.extremePoints = pipeline.extremePoints();
  r.pieces = pipeline.flattenFilter()->GetOutput(0), r.seams = pipeline.flattenFilter()->GetOutput(2);
  r.pieces2d = pipeline.layoutFilter()->GetOutput(0), r.lines = pipeline.layoutFilter()->GetOutput(1);
  r.texts = pipeline.layoutFilter()->GetOutput(2);
  r.pattern = &result.pattern;
  return r;
}

void ReportBuilder::addRun(const std::string& label, const ReportRun& data) {
  Run run;
  run.label = label;
  run.parameters = data.parameters;
  run.pattern = *data.pattern;
  const Pattern& resultPattern = *data.pattern;
  for (const auto& [stage, s] : resultPattern.seconds) run.seconds.push_back({stage, s});  // the field stages too
  vtkPolyData* pieces = data.pieces;
  vtkPolyData* seams = data.seams;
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
        {kAllBonesField, "skeleton with its bone weights: each vertex in the colours of its bones", false, true, false},
        {"Wg", "Wg, edge length term", false, false, true},
        {"Ws", "Ws, skeleton direction term", false, false, true},
        {"Wc", "Wc, curvature term", false, false, true},
        {"W", "W = Wg^alpha Ws^beta Wc^gamma (low: a good place for a seam)", false, false, true},
    };
    for (const Field& f : fields) {
      FieldViewOptions options;
      options.array = f.array;
      if (f.skeleton) options.meshOpacity = 0.5;
      if (f.edges) options.underlay = data.fields;
      auto renderer = makeFieldView(f.edges ? data.edges : data.fields, f.extremes ? data.extremePoints : nullptr,
                                    f.skeleton ? data.skeleton : nullptr, options);
      setCameraAxes(renderer, sideView(up, "front"));
      fieldImages_.push_back({f.caption, image(std::string("field_") + f.array + ".png", renderer)});
    }
    for (const char* which : {"front", "back", "left", "right"}) {
      auto renderer = makeSeamsView(pieces, seams, nullptr, {});
      setCameraAxes(renderer, sideView(up, which));
      seamImages_.push_back({which, image(std::string("seams_") + which + ".png", renderer)});
    }
    auto pattern = makePatternView(data.pieces2d, data.lines, data.texts, {});
    patternImage_ = image("pattern.png", pattern);
  }
  if (!label.empty()) {
    auto renderer = makeSeamsView(pieces, seams, nullptr, {});
    setCameraAxes(renderer, sideView(up, "front"));
    run.seamImage = image("sweep_" + fileNameOf(label) + ".png", renderer);
  }
  runs_.push_back(std::move(run));
}

void ReportBuilder::addStuffedToy(vtkPolyData* model, vtkPolyData* stuffed, const StuffedToy& toy,
                                  const std::string& fabric, double pressurePa) {
  const std::string up = runs_.empty() ? std::string("y") : runs_.front().parameters.upAxis;
  for (const char* side : {"front", "back"}) {
    auto modelView = makeFieldView(model, nullptr, nullptr, {});
    setCameraAxes(modelView, sideView(up, side));
    stuffedImages_.push_back({std::string("the model from the ") + side, image(std::string("model_") + side + ".png", modelView)});
    FieldViewOptions deviation;
    deviation.array = "Deviation";
    deviation.title = "Deviation, mm";
    deviation.clampOutliers = false;
    auto stuffedView = makeFieldView(stuffed, nullptr, nullptr, deviation);
    setCameraAxes(stuffedView, sideView(up, side));
    stuffedImages_.push_back({std::string("stuffed, from the ") + side + ", coloured by its distance from the model",
                              image(std::string("stuffed_") + side + ".png", stuffedView)});
  }
  const StuffedMetrics& m = toy.metrics;
  const double d = m.diagonalMm > 0 ? m.diagonalMm : 1.0;
  stuffedLines_ = {
      fabric + " at " + number(pressurePa, "%.0f") + " Pa: " + std::to_string(toy.surface.numVertices()) + " vertices, " +
          std::to_string(toy.solve.iterations) + " Newton steps, " +
          (toy.solve.converged ? std::string("settled") : "did not settle (" + toy.solve.stopReason + ")"),
      "deviation from the model: mean " + number(m.meanDeviationMm, "%.2f") + " mm (" + number(100 * m.meanDeviationMm / d, "%.2f") +
          " % of the diagonal), 95 % " + number(m.p95DeviationMm, "%.2f") + " mm (" + number(100 * m.p95DeviationMm / d, "%.2f") +
          " %), largest " + number(m.maxDeviationMm, "%.2f") + " mm (" + number(100 * m.maxDeviationMm / d, "%.2f") + " %)",
      "volume " + number(m.volumeRatio, "%.3f") + " of the model's; cloth strain along the grain up to " +
          number(100 * m.maxStrainAlong, "%.1f") + " % (99 %: " + number(100 * m.p99StrainAlong, "%.1f") + " %), across " +
          number(100 * m.maxStrainAcross, "%.1f") + " % (" + number(100 * m.p99StrainAcross, "%.1f") + " %)"};
}

void ReportBuilder::plots(const std::vector<std::string>& swept) {
  if (swept.empty() || runs_.size() < 2) return;
  // x: the first swept parameter; one line per value of the others.
  auto value = [](const Parameters& p, const std::string& name) {
    const nlohmann::json v = parameter(p, name);
    return v.is_number() ? v.get<double>() : 0.0;
  };
  struct Metric {
    const char* file;
    const char* title;
    double (*of)(const Pattern&);
  };
  const Metric metrics[] = {
      {"plot_pieces.png", "pieces", [](const Pattern& p) { return static_cast<double>(p.pieces.size()); }},
      {"plot_seam_length.png", "seam length (mm)", [](const Pattern& p) { return p.seamLengthMm; }},
      {"plot_mean_w.png", "mean W along the seams", [](const Pattern& p) { return p.meanSeamCost; }},
  };
  for (const Metric& metric : metrics) {
    std::vector<PlotLine> lines;
    for (const Run& run : runs_) {
      std::string rest;
      for (std::size_t k = 1; k < swept.size(); ++k)
        rest += (rest.empty() ? "" : ", ") + swept[k] + "=" + number(value(run.parameters, swept[k]));
      auto line = std::find_if(lines.begin(), lines.end(), [&](const PlotLine& l) { return l.name == rest; });
      if (line == lines.end()) lines.push_back({rest, {}, {}}), line = lines.end() - 1;
      line->x.push_back(value(run.parameters, swept[0]));
      line->y.push_back(metric.of(run.pattern));
    }
    writeMetricsPlot((std::filesystem::path(directory_) / metric.file).string(), metric.title, swept[0], metric.title,
                     lines, options_.imageSize, options_.imageSize);
    images_.push_back(metric.file);
    plotImages_.push_back({std::string(metric.title) + " against " + swept[0], metric.file});
  }
}

// One line per seam edit by hand: what it asked and what became of it.
static std::vector<std::string> seamEditLines(const Pattern& p) {
  std::vector<std::string> out;
  for (const SeamEditOutcome& e : p.seamEdits)
    out.push_back(std::to_string(out.size() + 1) + ". " + (e.applied ? "" : "not applied: ") + e.message);
  return out;
}

void ReportBuilder::write(const std::string& meshName, const std::string& checkText, const std::vector<std::string>& swept) {
  plots(swept);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>PlushLab report: " << xmlEscaped(meshName)
       << "</title>\n<style>body{font-family:sans-serif;margin:2em}img{width:" << options_.imageSize / 2
       << "px;border:1px solid #ccc}figure{display:inline-block;margin:0.5em;text-align:center}"
          "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:0.2em 0.6em;text-align:right}"
          "th{background:#eee}</style></head><body>\n";
  html << "<h1>PlushLab report: " << xmlEscaped(meshName) << "</h1>\n<h2>Input</h2>\n<pre>" << xmlEscaped(checkText)
       << "</pre>\n";
  auto figures = [&](const std::vector<std::pair<std::string, std::string>>& list) {
    for (const auto& [caption, file] : list)
      html << "<figure><img src=\"" << file << "\" alt=\"" << xmlEscaped(caption) << "\"><figcaption>" << xmlEscaped(caption)
           << "</figcaption></figure>\n";
  };
  html << "<h2>Fields</h2>\n";
  figures(fieldImages_);
  html << "<h2>Seams and pieces</h2>\n";
  figures(seamImages_);
  html << "<h2>Pattern</h2>\n";
  figures({{"the pieces nested on the fabric", patternImage_}});
  if (!stuffedLines_.empty()) {
    html << "<h2>Sewn and stuffed</h2>\n<ul id=\"stuffed\">\n";
    for (const std::string& line : stuffedLines_) html << "<li>" << xmlEscaped(line) << "</li>\n";
    html << "</ul>\n";
    figures(stuffedImages_);
  }

  const Run& first = runs_.front();
  html << "<h2>Parameters</h2>\n<table id=\"parameters\"><tr><th>key</th><th>value</th></tr>\n";
  const nlohmann::json parameters = nlohmann::json::parse(parametersToJson(first.parameters));
  for (const auto& [key, value] : parameters.items())
    if (key != "seam_edits")  // listed below with what became of them
      html << "<tr><td>" << xmlEscaped(key) << "</td><td>"
           << xmlEscaped(value.is_string() ? value.get<std::string>() : value.dump()) << "</td></tr>\n";
  html << "</table>\n";
  if (!first.pattern.seamEdits.empty()) {
    html << "<h2>Seam edits</h2>\n<ol id=\"seam-edits\">\n";
    for (const std::string& line : seamEditLines(first.pattern)) html << "<li>" << xmlEscaped(line) << "</li>\n";
    html << "</ol>\n";
  }

  html << "<h2>Metrics</h2>\n<table id=\"metrics\"><tr>";
  for (const auto& name : swept) html << "<th>" << xmlEscaped(name) << "</th>";
  html << "<th>pieces</th><th>seam length (mm)</th><th>mean W along seams</th><th>largest area change</th>"
          "<th>largest seam mismatch</th><th>fabric length (mm)</th></tr>\n";
  for (const Run& run : runs_) {
    const Pattern& p = run.pattern;
    html << "<tr class=\"run\" data-run=\"" << (run.label.empty() ? "" : fileNameOf(run.label)) << "\" data-pieces=\""
         << p.pieces.size() << "\" data-seam-length=\"" << number(p.seamLengthMm, "%.3f") << "\">";
    for (const auto& name : swept) html << "<td>" << xmlEscaped(parameter(run.parameters, name).dump()) << "</td>";
    html << "<td>" << p.pieces.size() << "</td><td>" << number(p.seamLengthMm, "%.1f") << "</td><td>"
         << number(p.meanSeamCost) << "</td><td>" << number(p.maxAreaChange) << "</td><td>" << number(p.maxSeamMismatch)
         << "</td><td>" << number(p.layout.fabricLengthMm, "%.0f") << "</td></tr>\n";
  }
  html << "</table>\n";
  html << "<h2>As a maker sees it</h2>\n<table id=\"maker\"><tr>";
  for (const auto& name : swept) html << "<th>" << xmlEscaped(name) << "</th>";
  html << "<th>drawings</th><th>mean Q</th><th>least Q</th><th>mean turning</th><th>most turning</th>"
          "<th>in mirror pairs</th><th>symmetric pieces</th><th>too narrow</th><th>stretch along grain</th>"
          "<th>stretch across</th></tr>\n";
  for (const Run& run : runs_) {
    const MakerFigures& m = run.pattern.maker;
    html << "<tr>";
    for (const auto& name : swept) html << "<td>" << xmlEscaped(parameter(run.parameters, name).dump()) << "</td>";
    html << "<td>" << m.drawings << "</td><td>" << number(m.meanQ) << "</td><td>" << number(m.minQ) << "</td><td>"
         << number(m.meanTurning, "%.1f") << "</td><td>" << number(m.maxTurning, "%.1f") << "</td><td>"
         << number(100 * m.mirroredShare, "%.0f") << " %</td><td>" << number(100 * m.selfSymmetricShare, "%.0f")
         << " %</td><td>" << m.narrowPieces << "</td><td>" << number(100 * m.stretchAlong, "%.1f") << " %</td><td>"
         << number(100 * m.stretchAcross, "%.1f") << " %</td></tr>\n";
  }
  html << "</table>\n";
  if (runs_.size() > 1 || !runs_.front().label.empty()) {
    html << "<h2>Sweep</h2>\n<p>The seams from the front for every combination.</p>\n";
    std::vector<std::pair<std::string, std::string>> sheet;
    for (const Run& run : runs_) sheet.push_back({run.label, run.seamImage});
    figures(sheet);
    figures(plotImages_);
  }
  html << "<h2>Stage timings (first run)</h2>\n<table id=\"timings\"><tr><th>stage</th><th>seconds</th></tr>\n";
  for (const auto& [stage, s] : first.seconds)
    html << "<tr><td>" << xmlEscaped(stage) << "</td><td>" << number(s, "%.3f") << "</td></tr>\n";
  html << "</table>\n</body></html>\n";
  writeFile("report.pdf", pdf(meshName, checkText, swept));
  writeFile("report.html", html.str());
}

void ReportBuilder::writeFile(const std::string& name, const std::string& bytes) const {
  StagedFiles staged;
  staged.write(std::filesystem::path(directory_) / name, bytes);
  staged.commit();
}

static std::string metricsLine(const std::string& label, const Pattern& p) {
  return (label.empty() ? std::string("run") : label) + ": pieces " + std::to_string(p.pieces.size()) + ", seam length " +
         number(p.seamLengthMm, "%.1f") + " mm, mean W " + number(p.meanSeamCost) + ", largest area change " +
         number(p.maxAreaChange) + ", largest seam mismatch " + number(p.maxSeamMismatch) + ", fabric length " +
         number(p.layout.fabricLengthMm, "%.0f") + " mm";
}

std::string ReportBuilder::pdf(const std::string& meshName, const std::string& checkText,
                               const std::vector<std::string>& swept) const {
  const double width = 595.276, height = 841.89, margin = 40;
  PdfFile file(width, height);
  // Text pages: the input, the parameters, the metrics and the timings, as lines.
  std::vector<std::pair<double, std::string>> lines;  // (font size in pt, text)
  lines.push_back({16, "PlushLab report: " + meshName});
  lines.push_back({11, "Input"});
  std::istringstream check(checkText);
  for (std::string line; std::getline(check, line);) lines.push_back({8, line});
  lines.push_back({11, "Parameters"});
  nlohmann::json parameters = nlohmann::json::parse(parametersToJson(runs_.front().parameters));
  parameters.erase("seam_edits");
  std::istringstream json(parameters.dump(2));
  for (std::string line; std::getline(json, line);)
    if (line.find(':') != std::string::npos) lines.push_back({8, line});
  if (!runs_.front().pattern.seamEdits.empty()) {
    lines.push_back({11, "Seam edits"});
    for (const std::string& line : seamEditLines(runs_.front().pattern)) lines.push_back({8, line});
  }
  lines.push_back({11, "Metrics" + std::string(swept.empty() ? "" : " (one line per combination)")});
  for (const Run& run : runs_) {
    lines.push_back({8, metricsLine(run.label, run.pattern)});
    const MakerFigures& m = run.pattern.maker;
    lines.push_back({8, "    as a maker sees it: " + std::to_string(m.drawings) + " drawings, Q " + number(m.meanQ) +
                            " mean (" + number(m.minQ) + " least), turning " + number(m.meanTurning, "%.1f") +
                            " mean (" + number(m.maxTurning, "%.1f") + " most)"});
    lines.push_back({8, "    " + number(100 * m.mirroredShare, "%.0f") + " % of the area in mirror pairs, " +
                            number(100 * m.selfSymmetricShare, "%.0f") + " % in symmetric pieces, " +
                            std::to_string(m.narrowPieces) + " too narrow, fabric stretch " +
                            number(100 * m.stretchAlong, "%.1f") + " % along the grain, " +
                            number(100 * m.stretchAcross, "%.1f") + " % across"});
  }
  if (!stuffedLines_.empty()) {
    lines.push_back({11, "Sewn and stuffed (the first run's pattern)"});
    for (const std::string& line : stuffedLines_) lines.push_back({8, line});
  }
  lines.push_back({11, "Stage timings (first run), seconds"});
  for (const auto& [stage, seconds] : runs_.front().seconds) lines.push_back({8, stage + " " + number(seconds, "%.3f")});
  std::string page = "0 g\n";
  double y = height - margin;
  for (const auto& [size, text] : lines) {
    const double step = 1.35 * size + (size > 9 ? 6 : 0);
    if (y - step < margin) {
      file.addPage(page);
      page = "0 g\n";
      y = height - margin;
    }
    y -= step;
    page += "BT /F1 " + number(size, "%.1f") + " Tf " + number(margin, "%.2f") + " " + number(y, "%.2f") + " Td " +
            pdfString(text) + " Tj ET\n";
  }
  file.addPage(page);
  // Picture pages: two columns, three rows, each picture with its caption.
  std::vector<std::pair<std::string, std::string>> pictures = fieldImages_;
  pictures.insert(pictures.end(), seamImages_.begin(), seamImages_.end());
  pictures.push_back({"the pieces nested on the fabric", patternImage_});
  pictures.insert(pictures.end(), stuffedImages_.begin(), stuffedImages_.end());
  for (const Run& run : runs_)
    if (!run.seamImage.empty()) pictures.push_back({run.label, run.seamImage});
  pictures.insert(pictures.end(), plotImages_.begin(), plotImages_.end());
  const double cell = (width - 2 * margin) / 2, side = cell - 20, rowHeight = (height - 2 * margin) / 3;
  for (std::size_t k = 0; k < pictures.size(); k += 6) {
    std::string content = "0 g\n";
    for (std::size_t i = k; i < pictures.size() && i < k + 6; ++i) {
      const int column = static_cast<int>((i - k) % 2), row = static_cast<int>((i - k) / 2);
      const double x = margin + column * cell, top = height - margin - row * rowHeight;
      const std::string bytes = [&] {
        std::ifstream in(std::filesystem::path(directory_) / pictures[i].second, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
      }();
      const std::string name = file.addPng(bytes);
      content += "q " + number(side, "%.2f") + " 0 0 " + number(side, "%.2f") + " " + number(x, "%.2f") + " " +
                 number(top - side, "%.2f") + " cm " + name + " Do Q\n";
      content += "BT /F1 8 Tf " + number(x, "%.2f") + " " + number(top - side - 11, "%.2f") + " Td " +
                 pdfString(pictures[i].first) + " Tj ET\n";
    }
    file.addPage(content);
  }
  return file.bytes("PlushLab report: " + meshName);
}

}  // namespace plush
