// Report: report.html and report.pdf with the pictures of a pattern run (each field with
// its scalar bar, the seams from four sides, the flat pattern) and its
// tables (input, parameters, metrics, stage timings); with a sweep, a
// contact sheet of the seams and a metrics row per combination. Images are
// PNG files beside the report, named after what they show. Rendering needs
// a display (xvfb-run when there is none).
#pragma once

#include "PlushPipeline.h"
#include "simulate/Simulate.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkRenderer;

namespace plush {

/// A file name from a run's label: "alpha=0.3, gamma=0.8" -> "alpha0.3_gamma0.8".
std::string fileNameOf(const std::string& label);

/// What a report shows of one run: the stages' outputs and the pattern.
struct ReportRun {
  Parameters parameters;
  vtkPolyData *fields = nullptr, *edges = nullptr, *skeleton = nullptr, *extremePoints = nullptr;
  vtkPolyData *pieces = nullptr, *seams = nullptr;                  // vtkPlushFlatten ports 0 and 2
  vtkPolyData *pieces2d = nullptr, *lines = nullptr, *texts = nullptr;  // vtkPlushLayout ports 0..2
  const Pattern* pattern = nullptr;
};

/// The pipeline's current outputs (valid until it runs again).
ReportRun reportRunOf(PlushPipeline& pipeline, const PatternResult& result);

struct ReportOptions {
  int imageSize = 600;  // pixels, square
};

class ReportBuilder {
 public:
  ReportBuilder(std::string directory, ReportOptions options);

  /// Renders the pictures of the pipeline's current outputs and records the
  /// run's tables. `label`: the swept values ("alpha=0.3, gamma=0.8"), empty
  /// without a sweep. The first run gets every picture, later ones the seams
  /// from the front for the contact sheet.
  void addRun(const std::string& label, const ReportRun& run);

  /// The first run's pattern sewn and stuffed: the model and the stuffed toy
  /// (coloured by Deviation) from the front and the back, and its figures.
  /// `model`, `stuffed`: their surfaces (filters/StuffedToyData.h).
  void addStuffedToy(vtkPolyData* model, vtkPolyData* stuffed, const StuffedToy& toy, const std::string& fabric,
                     double pressurePa);

  /// Writes report.html and report.pdf (each atomically): the PDF has the
  /// tables as text lines (one metrics line per run), then the pictures six
  /// to a page. `swept`: the swept parameter names.
  void write(const std::string& meshName, const std::string& checkText, const std::vector<std::string>& swept);

  /// The image files written so far, relative to the directory.
  const std::vector<std::string>& images() const { return images_; }

 private:
  struct Run {
    std::string label, seamImage;
    Parameters parameters;
    Pattern pattern;
    std::vector<std::pair<std::string, double>> seconds;
  };
  std::string image(const std::string& name, vtkRenderer* renderer);
  std::string pdf(const std::string& meshName, const std::string& checkText, const std::vector<std::string>& swept) const;
  void writeFile(const std::string& name, const std::string& bytes) const;
  void plots(const std::vector<std::string>& swept);

  std::string directory_;
  ReportOptions options_;
  std::vector<Run> runs_;
  std::vector<std::string> images_;
  std::vector<std::pair<std::string, std::string>> fieldImages_, seamImages_;  // (caption, file)
  std::vector<std::pair<std::string, std::string>> plotImages_;
  std::string patternImage_;
  std::vector<std::pair<std::string, std::string>> stuffedImages_;  // (caption, file)
  std::vector<std::string> stuffedLines_;                           // the figures, one line each
};

}  // namespace plush
