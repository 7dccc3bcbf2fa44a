// plushlab: the command-line program.
//   plushlab info MESH               the input check report
//   plushlab fields MESH -o DIR      the weight fields as VTK files
//   plushlab pattern MESH -o DIR     seams, pieces and the flat pattern (pattern.json)
//   plushlab report MESH -o DIR      the pattern's pictures and figures as report.html and report.pdf
//   plushlab make-toy --seed N -o DIR  a generated toy: its parts, their union and the part of each face
//   plushlab parts MESH              the parts of a model (face labels, else the refined segmentation)
//   plushlab edit-part MESH --part N -o OUT.obj  a part moved, turned or scaled and merged back
//   plushlab make-templates -o DIR   the seam template library (resources/templates)
//   plushlab train-segmenter -o DIR  the part segmenter's network (resources/segmenter)
//   plushlab params                  the default parameters as params.json
// Exit codes (DESIGN.md section 7): 0 done, 1 bad input, 2 bad arguments, 3 internal failure.
#include "MeshFileIO.h"
#include "Parameters.h"
#include "PlushPipeline.h"
#include "TrainSegmenter.h"
#include "Report.h"
#include "StuffedToyData.h"
#include "ViewImage.h"
#include "vtkPlushLayout.h"
#include "vtkPlushPrepare.h"
#include "mesh/MeshWriter.h"
#include "parts/EditPart.h"
#include "parts/MakeToy.h"
#include "parts/ToyPoints.h"
#include "seams/CentreSeams.h"
#include "templates/MakeTemplates.h"
#include "templates/TemplateSeams.h"
#include "mesh/MeshReader.h"
#include "mesh/Prepare.h"
#include "mesh/Errors.h"
#include "mesh/MeshCheck.h"
#include "pattern/MakerMetrics.h"
#include "pattern/NarrowPieces.h"
#include "pattern/StuffingCompensation.h"
#include "util/OutputDirectory.h"
#include "util/StagedFiles.h"
#include "simulate/ReadPattern.h"
#include "simulate/Simulate.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <vtkObject.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <malloc.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace {

enum ExitCode { kDone = 0, kBadInput = 1, kBadArguments = 2, kInternal = 3, kNotConverged = 4 };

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

// --threads as given (0: the pipeline's default, all cores). Not a
// parameter: the pattern is the same for any count.
int seamThreads = 0;

// Above this many vertices the CLI suggests --wrap (docs/experiments.md,
// "The subdivided teddy through --wrap").
constexpr vtkIdType kLargeMesh = 50000;

// --segmenter: where the parts of a model without face labels come from.
void addSegmenterOption(CLI::App* cmd, std::string& segmenter) {
  cmd->add_option("--segmenter", segmenter,
                  "the parts of a model without face labels: sdf (shape diameter function split at creases) or "
                  "learned (the point network trained on generated toys); the graph cut refines both")
      ->default_val(plush::nameOf(plush::kSegmenters, plush::Parameters{}.segmenter))
      ->check(CLI::IsMember(plush::namesOf(plush::kSegmenters)));
}

// --template names templates of the library, for the template method: a
// name the library does not have, or the choice with another method, is a
// bad argument (exit 2) before any work.
void checkTemplateChoices(const plush::Parameters& p) {
  if (p.method != plush::SeamMethod::Template)
    throw CLI::ValidationError("--template", "picks templates for --method template (the method is " +
                                                 std::string(plush::nameOf(plush::kSeamMethods, p.method)) + ")");
  const auto library = plush::loadTemplateLibrary(p.templatesDir);
  for (const auto& [part, name] : plush::parseTemplateChoices(p.templateChoices, "--template")) {
    std::string names;
    bool known = false;
    for (const plush::SeamTemplate& t : library->templates) {
      known = known || t.name == name;
      names += (names.empty() ? "" : ", ") + t.name;
    }
    if (!known)
      throw CLI::ValidationError("--template", std::to_string(part) + "=" + name + ": the library has no template \"" +
                                                   name + "\" (it has " + names + ")");
  }
}

// The parameter options shared by every command that runs the pipeline.
struct ParameterOptions {
  std::string paramsFile;
  plush::Parameters values;
  bool noSmoothSeams = false;
  bool noSecondRemoval = false;
  bool noStructuralSeams = false;
  bool centreSeamsOnAnyPlane = false;
  bool noCentreSeams = false;
  std::vector<std::string> templateChoices;
  int threads = 0;
  // The choices by name (Choices.h), turned into values in resolve.
  std::string rotations, paper, method, flattener, segmenter;

  void addTo(CLI::App* cmd) {
    const plush::Parameters d;
    cmd->add_option("--params", paramsFile, "params.json, or a workbench project, with parameters and seam edits (options given here win)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--alpha", values.alpha, "exponent of the geodesic-length weight Wg")
        ->default_val(d.alpha)->check(CLI::Range(0.0, 10.0));
    cmd->add_option("--beta", values.beta, "exponent of the skeleton-direction weight Ws")
        ->default_val(d.beta)->check(CLI::Range(0.0, 10.0));
    cmd->add_option("--gamma", values.gamma, "exponent of the curvature weight Wc")
        ->default_val(d.gamma)->check(CLI::Range(0.0, 10.0));
    cmd->add_flag("--fill-holes", values.fillHoles, "close open boundaries with faired patches");
    cmd->add_option("--threads", threads, "threads of the seam stages (default: all cores; the pattern is the same for any count)")
        ->check(CLI::Range(1, 64));
    cmd->add_flag("--wrap", values.wrap,
                  "wrap any triangle soup (holes, non-manifold or degenerate faces, overlapping parts) into one closed "
                  "surface, written as wrapped.obj");
    cmd->add_option("--wrap-alpha", values.wrapAlpha,
                    "the wrap's alpha (carving ball radius: gaps narrower than about twice it are bridged), share of the diagonal; 0: 1 %")
        ->default_val(d.wrapAlpha)->check(CLI::Range(0.0, 0.2));
    cmd->add_option("--wrap-offset", values.wrapOffset, "the wrap's offset from the input, share of the diagonal; 0: alpha / 30")
        ->default_val(d.wrapOffset)->check(CLI::Range(0.0, 0.05));
    cmd->add_option("--max-extreme-points", values.maxExtremePoints, "at most this many extreme points (0: sqrt(V), at most 48)")
        ->default_val(d.maxExtremePoints)->check(CLI::NonNegativeNumber);
    cmd->add_option("--extreme-threshold", values.extremeMinMagnitude,
                    "ignore conformal-factor extrema with |u| below this")
        ->default_val(d.extremeMinMagnitude)->check(CLI::NonNegativeNumber);
    cmd->add_option("--bone-tolerance", values.boneTolerance,
                    "bone straightness tolerance, fraction of the bounding-box diagonal")
        ->default_val(d.boneTolerance)->check(CLI::Range(1e-4, 1.0));
    cmd->add_option("--bone-smoothing", values.boneSmoothing,
                    "vertex-bone weight diffusion length, fraction of the diagonal")
        ->default_val(d.boneSmoothing)->check(CLI::Range(1e-4, 1.0));
  }

  void addPatternOptionsTo(CLI::App* cmd) {
    const plush::Parameters d;
    cmd->add_option("--h", values.h, "largest area change of a flattened piece, |A2D - A3D| / A3D")
        ->default_val(d.h)->check(CLI::Range(1e-3, 0.5));
    cmd->add_option("--max-distortion", values.maxDistortion,
                    "largest mean local area distortion of a piece (area-weighted mean |a2D/a3D - 1|)")
        ->default_val(d.maxDistortion)->check(CLI::Range(1e-3, 0.5));
    cmd->add_option("--allowance", values.allowanceMm, "seam allowance in mm (0: none)")
        ->default_val(d.allowanceMm)->check(CLI::Range(0.0, 50.0));
    cmd->add_option("--size", values.sizeMm, "largest extent of the sewn toy in mm")
        ->default_val(d.sizeMm)->check(CLI::Range(10.0, 10000.0));
    cmd->add_option("--height", values.heightMm, "height of the sewn toy along --up in mm (instead of --size)")
        ->check(CLI::Range(10.0, 10000.0));
    cmd->add_option("--up", values.upAxis, "the model's up axis")
        ->default_val(d.upAxis)->check(CLI::IsMember({"+x", "-x", "+y", "-y", "+z", "-z", "x", "y", "z"}));
    cmd->add_option("--grain", values.grainAxis,
                    "model direction the grain (pile) arrows follow: down, or an axis such as +x")
        ->default_val(d.grainAxis)->check(CLI::IsMember({"down", "+x", "-x", "+y", "-y", "+z", "-z", "x", "y", "z"}));
    cmd->add_option("--notch-spacing", values.notchSpacingMm, "arc length between notches in mm (0: seam ends only)")
        ->default_val(d.notchSpacingMm)->check(CLI::Range(0.0, 1000.0));
    cmd->add_option("--fabric-width", values.fabricWidthMm, "fabric width in mm for nesting the pieces")
        ->default_val(d.fabricWidthMm)->check(CLI::Range(100.0, 10000.0));
    cmd->add_option("--rotations", rotations,
                    "turning pieces on the fabric: grain (every grain arrow down the fabric, for a pile), "
                    "90 (steps of 90 degrees) or free (15)")
        ->default_val(plush::nameOf(plush::kNestRotations, d.rotations))
        ->check(CLI::IsMember(plush::namesOf(plush::kNestRotations)));
    cmd->add_option("--paper", paper, "pattern.pdf paper")
        ->default_val(plush::nameOf(plush::kPapers, d.paper))->check(CLI::IsMember(plush::namesOf(plush::kPapers)));
    cmd->add_flag("--segmentation", values.segmentation, "add part boundaries (SDF segmentation) to the seam candidates");
    cmd->add_flag("--keep-part-boundaries", values.keepPartBoundaries,
                  "with --segmentation: part boundaries are never removed, so every part gets pieces of its own");
    cmd->add_flag("--no-structural-seams", noStructuralSeams,
                  "no shortest paths between extreme points as candidates (with --segmentation: part boundaries alone)");
    cmd->add_flag("--centre-seams", centreSeamsOnAnyPlane,
                  "centre-front and centre-back seams on the best mirror plane of any symmetric model, kept (by "
                  "default only a model with one mirror plane better than the others, an animal's left to right, "
                  "gets them)");
    cmd->add_flag("--no-centre-seams", noCentreSeams, "no centre seams, not even on a toy with one mirror plane")
        ->excludes("--centre-seams");
    cmd->add_flag("--darts", values.darts,
                  "a seam the removal cannot take whole may go in part, the rest left as a dart (shorter seams, "
                  "fewer pieces, slower)");
    cmd->add_flag("--bay-cuts", values.bayCuts,
                  "a seam whose removal makes a piece's outline cross itself at a bay may go with a shorter cut from "
                  "the bay (shorter seams on most meshes, longer on some)");
    cmd->add_flag("--reroute-seams", values.rerouteSeams,
                  "after the removal, a long seam that opens a tube (a limb, a body) may move to a cheaper path "
                  "along the tube (shorter seams on most meshes, slower)");
    cmd->add_flag("--no-second-removal", noSecondRemoval,
                  "the removal runs once: not again from its seams pulled taut where they shipped longer than taut");
    cmd->add_flag("--no-smooth-seams", noSmoothSeams,
                  "leave the final seams on the mesh edges (no straightening, no refinement)");
    cmd->add_option("--segmentation-parts", values.segmentationClusters, "clusters of the SDF segmentation")
        ->default_val(d.segmentationClusters)->check(CLI::Range(1, 50));
    cmd->add_option("--method", method,
                    "parts: every part of the model (as plushlab parts finds them) its own pieces, seams inside "
                    "each under W; appearance: the seed's seams under W over the whole model; template: each part "
                    "given the seams of its most similar template")
        ->default_val(plush::nameOf(plush::kSeamMethods, d.method))
        ->check(CLI::IsMember(plush::namesOf(plush::kSeamMethods)));
    cmd->add_option("--templates", values.templatesDir, "template library directory (default: the shipped one)")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--template", templateChoices,
                    "PART=NAME: give part PART (as plushlab pattern --method template lists them) template NAME")
        ->delimiter(',');
    addSegmenterOption(cmd, segmenter);
    cmd->add_option("--flattener", flattener,
                    "length-preserving (Boundary First Flattening) or mass-spring (the same, relaxed by a multilevel "
                    "mass-spring model)")
        ->default_val(plush::nameOf(plush::kFlatteners, d.flattener))
        ->check(CLI::IsMember(plush::namesOf(plush::kFlatteners)));
  }

  // params.json first, then every option the user typed on top of it.
  plush::Parameters resolve(CLI::App* cmd) const {
    plush::Parameters p;
    if (!paramsFile.empty()) {
      std::string text = readTextFile(paramsFile);
      plush::checkJsonDepth(text, paramsFile);
      // A workbench project keeps its parameters (seam edits too) under "parameters".
      const nlohmann::json project = nlohmann::json::parse(text, nullptr, false);
      if (project.is_object() && project.contains("mesh") && project.contains("parameters"))
        text = project["parameters"].dump();
      p = plush::parametersFromJson(text, paramsFile);
    }
    auto given = [&](const char* name) {
      const CLI::Option* option = cmd->get_option_no_throw(name);
      return option != nullptr && option->count() > 0;
    };
    if (given("--alpha")) p.alpha = values.alpha;
    if (given("--beta")) p.beta = values.beta;
    if (given("--gamma")) p.gamma = values.gamma;
    if (given("--fill-holes")) p.fillHoles = values.fillHoles;
    if (given("--threads")) seamThreads = threads;
    if (given("--wrap")) p.wrap = values.wrap;
    if (given("--wrap-alpha")) p.wrapAlpha = values.wrapAlpha, p.wrap = p.wrap || values.wrapAlpha > 0;
    if (given("--wrap-offset")) p.wrapOffset = values.wrapOffset, p.wrap = p.wrap || values.wrapOffset > 0;
    if (given("--max-extreme-points")) p.maxExtremePoints = values.maxExtremePoints;
    if (given("--extreme-threshold")) p.extremeMinMagnitude = values.extremeMinMagnitude;
    if (given("--bone-tolerance")) p.boneTolerance = values.boneTolerance;
    if (given("--bone-smoothing")) p.boneSmoothing = values.boneSmoothing;
    if (given("--h")) p.h = values.h;
    if (given("--max-distortion")) p.maxDistortion = values.maxDistortion;
    if (given("--size")) p.sizeMm = values.sizeMm;
    if (given("--allowance")) p.allowanceMm = values.allowanceMm;
    if (given("--fabric-width")) p.fabricWidthMm = values.fabricWidthMm;
    if (given("--height")) p.heightMm = values.heightMm;
    if (given("--up")) p.upAxis = values.upAxis;
    if (given("--grain")) p.grainAxis = values.grainAxis;
    if (given("--notch-spacing")) p.notchSpacingMm = values.notchSpacingMm;
    if (given("--rotations")) plush::valueOf(plush::kNestRotations, rotations, p.rotations);
    if (given("--paper")) plush::valueOf(plush::kPapers, paper, p.paper);
    if (given("--segmentation")) p.segmentation = values.segmentation;
    if (given("--no-smooth-seams")) p.smoothSeams = false;
    if (given("--darts")) p.darts = values.darts;
    if (given("--bay-cuts")) p.bayCuts = values.bayCuts;
    if (given("--reroute-seams")) p.rerouteSeams = values.rerouteSeams;
    if (given("--no-second-removal")) p.secondRemoval = false;
    if (given("--centre-seams")) p.centreSeams = plush::CentreSeamMode::AnyPlane;
    if (given("--no-centre-seams")) p.centreSeams = plush::CentreSeamMode::Off;
    if (given("--no-structural-seams")) p.structuralSeams = false;
    if (given("--keep-part-boundaries")) p.keepPartBoundaries = values.keepPartBoundaries;
    if (given("--segmentation-parts")) p.segmentationClusters = values.segmentationClusters;
    if (given("--method")) plush::valueOf(plush::kSeamMethods, method, p.method);
    if (given("--templates")) p.templatesDir = values.templatesDir;
    if (given("--flattener")) plush::valueOf(plush::kFlatteners, flattener, p.flattener);
    if (given("--segmenter")) plush::valueOf(plush::kSegmenters, segmenter, p.segmenter);
    if (given("--template")) {
      p.templateChoices.clear();
      for (const std::string& choice : templateChoices)
        p.templateChoices += (p.templateChoices.empty() ? "" : ",") + choice;
    }
    try {
      plush::validateParameters(p, "the command line");
    } catch (const plush::InvalidInput& e) {
      throw CLI::ValidationError(e.what());
    }
    if (given("--template")) checkTemplateChoices(p);
    return p;
  }
};

int runInfo(const std::string& mesh, bool selfIntersections, bool fillHoles, bool wrap) {
  const plush::TriMesh raw = plush::readMeshFile(mesh);
  plush::CheckOptions options;
  options.checkSelfIntersections = selfIntersections && !wrap;
  options.fillHoles = fillHoles;
  options.wrap = wrap;
  const plush::MeshCheckReport report =
      plush::checkMesh(raw, std::filesystem::path(mesh).filename().string(), options);
  std::cout << report.text();
  if (report.hasFatal()) return kBadInput;
  // Whether the pattern will be mirror pairs (the default centre seams).
  plush::PrepareOptions prepare;
  prepare.fillHoles = fillHoles;
  prepare.checkSelfIntersections = false;
  prepare.mirror = plush::CentreSeamMode::Bilateral;
  prepare.wrap = wrap;
  try {
    const plush::PreparedMesh prepared = plush::prepareMesh(raw, std::filesystem::path(mesh).filename().string(), prepare);
    if (prepared.wrap) std::cout << "  wrap: " << plush::describeWrap(*prepared.wrap) << "\n";
    const std::string symmetry =
        plush::describeSymmetry(prepared.symmetry.has_value(), prepared.mirrorResidual, prepared.symmetryRefusal);
    std::cout << "  symmetry: ";
    if (!symmetry.empty())
      std::cout << symmetry << "\n";
    else if (prepared.mirrorPlanes > 1)
      std::cout << "not made symmetric: " << prepared.mirrorPlanes
                << " mirror planes as good as each other, not one left to right (--centre-seams uses the best)\n";
    else
      std::cout << "no mirror plane (under " << 100.0 * plush::kSymmetricResidual
                << " % of the diagonal): the pattern is not made of mirror pairs\n";
  } catch (const plush::InvalidInput&) {
    // A union the check did not foresee failing: the pattern says so.
  }
  return kDone;
}

// Reads the mesh and brings the field stages up to date, reporting progress.
void runFieldStages(plush::PlushPipeline& pipeline, const std::string& mesh, const plush::Parameters& params,
                    bool quiet) {
  pipeline.setParameters(params);
  if (seamThreads > 0) pipeline.setThreads(seamThreads);
  if (!quiet) {
    pipeline.setProgressCallback([](const std::string& stage) { std::cerr << "  " << stage << "...\n"; });
    std::cerr << "plushlab: reading " << mesh << "\n";
  }
  pipeline.setInputFile(mesh);
  const vtkIdType vertices = vtkPolyData::SafeDownCast(pipeline.prepareFilter()->GetInput())->GetNumberOfPoints();
  if (!quiet && !params.wrap && vertices > kLargeMesh)
    std::cerr << "plushlab: " << std::filesystem::path(mesh).filename().string() << " has " << vertices
              << " vertices; the seam stages take long on a mesh this big (minutes), and --wrap patterns a working "
                 "surface of about 10,000 to 20,000 vertices wrapped around it instead\n";
  pipeline.update();
}

int runFields(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
              bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const plush::OutputDirectory claimed(outDir, plush::PlushPipeline::fieldFileNames(), {mesh});
  plush::PlushPipeline pipeline;
  runFieldStages(pipeline, mesh, params, quiet);
  pipeline.writeFields(outDir);
  if (!quiet) {
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const vtkPlushPrepare* prepared = pipeline.prepareFilter();
    const std::string& surface = prepared->GetSurfaceFile();
    std::cerr << "plushlab: wrote fields.vtp, edges.vtp, skeleton.vtp, extreme_points.vtp"
              << (prepared->GetWrapFigures() ? ", wrapped.obj" : "")
              << (surface.empty() ? "" : ", " + surface + " (the closed surface the sources refer to)") << " to "
              << outDir << "\n";
    if (const auto& wrap = prepared->GetWrapFigures()) std::cerr << "  " << plush::describeWrap(*wrap) << "\n";
    std::cerr << std::fixed << std::setprecision(3);
    for (const auto& [stage, seconds] : pipeline.stageSeconds())
      std::cerr << "  " << std::setw(22) << std::left << stage << seconds << " s\n";
    std::cerr << "  " << std::setw(22) << std::left << "total" << total << " s\n";
  }
  return kDone;
}

// The template method's choice per part, with the next best (what --template can pick).
void printTemplateParts(const plush::PatternResult& result, const plush::Parameters& params) {
  if (result.templateParts.empty()) return;
  const auto library = plush::loadTemplateLibrary(params.templatesDir);
  std::cerr << "  templates (part: share of the surface, template [shape/structure similarity]; next best):\n";
  for (const plush::PartTemplate& part : result.templateParts) {
    std::cerr << "    part " << part.part << ": " << std::setprecision(1) << 100.0 * part.areaFraction << " %, ";
    if (part.chosen < 0) {
      std::cerr << part.note << "\n";
      continue;
    }
    std::cerr << library->templates[part.chosen].name << ";";
    for (const plush::TemplateMatch& m : part.best)
      std::cerr << " " << library->templates[m.index].name << " [" << std::setprecision(0) << m.shape << "/"
                << m.structure << "]";
    std::cerr << "\n";
  }
  std::cerr << std::setprecision(3);
}

int runMakeTemplates(const std::string& outDir, bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const plush::OutputDirectory claimed(outDir, {}, {});
  const std::vector<plush::SeamTemplate> library = plush::makeTemplateLibrary();
  plush::StagingDirectory stage{std::filesystem::path(outDir)};
  plush::writeTemplateLibrary(library, stage.path().string());
  stage.commit();
  if (!quiet) {
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: wrote " << library.size() << " templates (library.json, README.md, a mesh and a sphere "
              << "per template) to " << outDir << " in " << std::fixed << std::setprecision(1) << total << " s\n";
    for (const plush::SeamTemplate& t : library)
      std::cerr << "  " << std::setw(18) << std::left << t.name << std::setw(7) << t.category << t.seams.size()
                << " seams, " << t.structureLines.size() << " structure lines: " << t.design << "\n";
  }
  return kDone;
}

// Names the pieces too narrow to sew (pattern/NarrowPieces.h), the
// narrowest first, a few of them.
void printNarrowPieces(const plush::Pattern& pattern) {
  const std::string narrow = plush::describeNarrowPieces(pattern, plush::piecesTooNarrowToSew(pattern), 4);
  if (!narrow.empty()) std::cerr << "plushlab: warning: " << narrow << "; a larger --size makes every piece larger\n";
}

// What to stuff a pattern with, and how often to compensate for it.
struct StuffingRequest {
  std::string fabric = "cotton", stuffing = "firm";
  plush::SolveOptions solve;
  int compensateRounds = 0;
  plush::Fabric cloth() const { return plush::fabricByName(fabric); }
  double pressurePa() const { return plush::stuffingPressurePa(stuffing); }
};

// Newton steps on one line of a terminal, ended by endProgressLine before
// anything else is printed.
bool progressLineOpen = false;

void showSolveProgress(plush::SolveOptions& options, bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return;
  options.onStep = [](int step, double ratio, double, double) {
    std::cerr << "\rplushlab: stuffing, Newton step " << step << ", unbalanced force " << std::scientific
              << std::setprecision(1) << ratio << " of the stuffing's   " << std::defaultfloat << std::flush;
    progressLineOpen = true;
  };
}

void endProgressLine() {
  if (progressLineOpen) std::cerr << "\n";
  progressLineOpen = false;
}

// stuffed.vtp and stuffed.json into `dir`, and the summary; kNotConverged
// (with the figures reached) when the solve stopped short.
int writeStuffed(const std::string& dir, const plush::StuffedToy& toy, const plush::Fabric& fabric, double pressurePa,
                 const plush::SolveOptions& solve, bool quiet, bool timings,
                 const std::vector<plush::StuffedRound>& rounds = {}, int kept = -1) {
  endProgressLine();
  const vtkSmartPointer<vtkPolyData> surface = plush::stuffedToyPolyData(toy);
  plush::writePolyDataFiles(
      dir, {{"stuffed.vtp", surface}},
      {{"stuffed.json", plush::stuffedToJson(toy, fabric, pressurePa, "pattern.json", solve, timings, rounds, kept)}});
  if (!quiet) {
    std::cerr << "plushlab: wrote stuffed.vtp, stuffed.json to " << dir << "\n";
    std::cerr << "  stuffed in " << fabric.name << " at " << std::fixed << std::setprecision(0) << pressurePa
              << " Pa: " << toy.surface.numVertices() << " vertices, " << toy.solve.iterations << " Newton steps, "
              << std::setprecision(1) << toy.metrics.seconds << " s\n";
    std::cerr << "  " << plush::stuffedSummary(toy) << "\n" << std::defaultfloat;
  }
  if (!toy.solve.converged) {
    std::cerr << "plushlab: warning: the stuffing did not settle (" << toy.solve.stopReason << "): the force left "
              << "unbalanced is " << std::scientific << std::setprecision(2) << toy.solve.gradientRatio
              << " of the stuffing's, the tolerance " << solve.gradientTolerance
              << "; the files hold where it stopped\n" << std::defaultfloat;
    return kNotConverged;
  }
  return kDone;
}

// `stuffing` null: the pattern only. Else the pattern is stuffed too, and
// compensated for it first when the request asks.
int runPattern(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
               bool quiet, bool timings, const StuffingRequest* stuffing) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> outputs = plush::PlushPipeline::patternFileNames();
  if (stuffing) outputs.insert(outputs.end(), {"stuffed.vtp", "stuffed.json"});
  const plush::OutputDirectory claimed(outDir, outputs, {mesh});
  plush::Fabric fabric;
  double pressurePa = 0;
  if (stuffing) fabric = stuffing->cloth(), pressurePa = stuffing->pressurePa();
  plush::PlushPipeline pipeline;
  runFieldStages(pipeline, mesh, params, quiet);
  plush::PatternResult result = pipeline.makePattern();
  std::optional<plush::StuffingCompensation> stuffed;
  if (stuffing) {
    plush::SolveOptions solve = stuffing->solve;
    showSolveProgress(solve, quiet);
    const auto onRound = [quiet](int round, const plush::StuffedRound& r) {
      if (quiet) return;
      endProgressLine();
      std::cerr << "plushlab: " << (round == 0 ? std::string("as flattened") : "compensation round " + std::to_string(round))
                << ": stuffed toy " << std::fixed << std::setprecision(2) << r.metrics.meanDeviationMm
                << " mm from the model on average (largest " << r.metrics.maxDeviationMm << " mm), volume "
                << std::setprecision(3) << r.metrics.volumeRatio << (r.converged ? "" : ", did not settle") << "\n"
                << std::defaultfloat;
    };
    stuffed = plush::compensateForStuffing(result.pattern, mesh, fabric, pressurePa, stuffing->compensateRounds,
                                           pipeline.layoutFilter()->GetOptions(), solve, onRound);
    result.pattern = stuffed->pattern;
  }
  const std::vector<std::string> written = pipeline.writePattern(outDir, result, timings);
  endProgressLine();
  if (!quiet) {
    const plush::Pattern& p = result.pattern;
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: wrote";
    for (std::size_t k = 0; k < written.size(); ++k) std::cerr << (k ? ", " : " ") << written[k];
    std::cerr << " to " << outDir << "\n";
    std::cerr << "  pieces " << p.pieces.size() << ", seams " << p.seams.size() << ", seam length "
              << std::fixed << std::setprecision(0) << p.seamLengthMm << " mm, largest area change "
              << std::setprecision(3) << p.maxAreaChange << ", largest seam mismatch " << p.maxSeamMismatch << "\n";
    std::cerr << "  " << plush::makerSummary(p) << "\n";
    const vtkPlushPrepare* prepared = pipeline.prepareFilter();
    if (const auto& wrap = prepared->GetWrapFigures())
      std::cerr << "  " << plush::describeWrap(*wrap)
                << (prepared->GetSymmetric() ? " (wrapped.obj; then made symmetric)"
                                             : ": the pattern's faces are those of wrapped.obj")
                << "\n";
    if (const std::string symmetry = pipeline.symmetrySummary(result); !symmetry.empty())
      std::cerr << "  " << symmetry << "\n";
    if (const plush::HoleFillResult& holes = prepared->GetHoleFill(); holes.addedTriangles > 0 && !prepared->GetSymmetric())
      std::cerr << "  " << holes.holes << (holes.holes == 1 ? " hole was" : " holes were")
                << " closed: the pattern's faces and vertices are those of filled.obj (the input's, then "
                << holes.addedTriangles << " patch triangles and " << holes.addedVertices << " vertices)\n";
    else if (const int united = pipeline.prepareFilter()->GetUnitedComponents())
      std::cerr << "  the input's " << united << " closed components were unioned into one surface"
                << (prepared->GetSymmetric() ? " (then made symmetric)"
                                             : ": the pattern's faces are those of union.obj (a group per component)")
                << ", and every intersection curve is a seam\n";
    std::cerr << "  zig-zag (length / pulled taut): candidates on the mesh edges " << p.candidateZigZagRatio
              << ", seams shipped " << p.zigZagRatio;
    if (result.structureLines > 0) std::cerr << "; " << result.structureLines << " part boundaries as structure lines";
    std::cerr << "\n";
    if (params.centreSeams != plush::CentreSeamMode::Off) {
      if (result.centreSeamShare > 0)
        std::cerr << "  centre seams on the mirror plane: " << std::setprecision(0) << 100.0 * result.centreSeamShare
                  << " % of the seam length\n" << std::setprecision(3);
      else if (result.mirrorPlanes == 0)
        std::cerr << "  no centre seams: the model has no mirror plane\n";
      else if (params.centreSeams == plush::CentreSeamMode::Bilateral &&
               result.mirrorPlanes > 1)
        std::cerr << "  no centre seams: the model has " << result.mirrorPlanes
                  << " mirror planes as good as each other, not one left to right (--centre-seams puts them on the "
                     "best)\n";
      else
        std::cerr << "  no centre seams: the mirror plane cuts the model in no closed loop\n";
    }
    int pairs = 0;
    for (const auto& piece : p.pieces) pairs += piece.mirrorOf.empty() ? 0 : 1;
    std::cerr << "  fabric " << std::setprecision(0) << p.layout.fabricWidthMm << " mm wide, "
              << p.layout.fabricLengthMm << " mm long, " << std::setprecision(0) << 100.0 * p.layout.fabricUse
              << " % used; " << pairs << " mirror pairs; sewing about " << p.sewingMinutes << " minutes\n"
              << std::setprecision(3);
    const plush::SeamRemovalStats& r = result.removal;
    std::cerr << "  removal: " << r.cutsAdded << " starting cuts, " << r.segmentsRemoved << " of "
              << r.segmentsTried << " segments removed in " << r.passes << " passes";
    if (r.ordersTried > 1)
      std::cerr << " (of " << r.ordersTried << " removal orders, length^" << std::setprecision(1) << r.lengthExponent
                << " left the shortest seams)" << std::setprecision(3);
    else
      std::cerr << " (one removal order: the mesh is too large for a second)";
    std::cerr << ", " << r.pieceChecks << " piece flattenings (" << r.facesFlattened << " faces), " << r.dartsOpened << " opened into darts, " << r.baysCut << " bay cuts, " << r.crumbsAbsorbed << " crumbs absorbed, " << r.seamsRerouted << " seams rerouted, " << r.seamsMoved << " seams moved to shorter cuts, " << result.recutRounds
              << " recut rounds";
    if (result.cutToFitFabric > 0)
      std::cerr << " (" << result.cutToFitFabric << " cuts of a piece wider than the " << std::setprecision(0)
                << p.layout.fabricWidthMm << " mm fabric)" << std::setprecision(3);
    std::cerr << "\n";
    if (const plush::TautSeamRemoval& second = result.secondRemoval; second.tried && second.lengthFirst > 0) {
      const double change = 100.0 * (second.lengthSecond / second.lengthFirst - 1.0);
      std::cerr << "  second removal on the taut seams: " << second.stats.cutsAdded << " starting cuts, "
                << second.stats.segmentsRemoved << " of " << second.stats.segmentsTried << " segments removed; seams "
                << std::setprecision(1) << std::fabs(change) << (change < 0 ? " % shorter, kept" : " % longer, not kept")
                << std::setprecision(3) << "\n";
    }
    for (const plush::SeamEditOutcome& edit : result.seamEdits)
      if (edit.applied) std::cerr << "  seam edit: " << edit.message << "\n";
    printTemplateParts(result, params);
    for (const auto& [stage, seconds] : p.seconds)
      std::cerr << "  " << std::setw(22) << std::left << stage << seconds << " s\n";
    std::cerr << "  " << std::setw(22) << std::left << "total" << total << " s\n";
  }
  for (const plush::SeamEditOutcome& edit : result.seamEdits)
    if (!edit.applied) std::cerr << "plushlab: warning: seam edit not applied: " << edit.message << "\n";
  for (const plush::PatternPiece& piece : result.pattern.pieces)
    if (piece.grainTurnDeg != 0)
      std::cerr << "plushlab: warning: " << piece.id << " is wider across its grain than the "
                << std::lround(result.pattern.layout.fabricWidthMm) << " mm fabric: its grain is turned "
                << std::lround(piece.grainTurnDeg) << " degrees from the model's (a pile strokes that much off on it)\n";
  printNarrowPieces(result.pattern);
  if (result.removal.budgetSpent || (result.secondRemoval.taken && result.secondRemoval.stats.budgetSpent))
    std::cerr << "plushlab: warning: seam removal stopped when its work budget was spent ("
              << plush::kRemovalWorkBudgetFaces << " faces flattened); the pattern is valid, the same on every "
                 "machine, but has more seams than it would with more work\n";
  if (!stuffed) return kDone;
  if (!stuffed->stoppedBecause.empty())
    std::cerr << "plushlab: warning: compensation stopped: " << stuffed->stoppedBecause << "\n";
  if (stuffing->compensateRounds > 0 && !quiet)
    std::cerr << "plushlab: the sheets are the pattern "
              << (stuffed->best == 0 ? std::string("as flattened (no compensation round came closer)")
                                     : "of compensation round " + std::to_string(stuffed->best))
              << "\n";
  return writeStuffed(outDir, stuffed->toy, fabric, pressurePa, stuffing->solve, quiet, timings,
                      stuffing->compensateRounds > 0 ? stuffed->rounds : std::vector<plush::StuffedRound>{},
                      stuffing->compensateRounds > 0 ? stuffed->best : -1);
}

namespace fs = std::filesystem;

// "--sweep alpha=0,0.3,0.6": a parameter name and its values.
struct Sweep {
  std::string name;
  std::vector<double> values;
};

Sweep parseSweep(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw CLI::ValidationError("--sweep", "expected NAME=V1,V2,... (got \"" + text + "\")");
  Sweep sweep{text.substr(0, equals), {}};
  std::istringstream values(text.substr(equals + 1));
  for (std::string v; std::getline(values, v, ',');) {
    try {
      std::size_t used = 0;
      sweep.values.push_back(std::stod(v, &used));
      if (used != v.size() || !std::isfinite(sweep.values.back())) throw std::invalid_argument(v);
    } catch (const std::exception&) {
      throw CLI::ValidationError("--sweep", "\"" + v + "\" in \"" + text + "\" is not a finite number");
    }
    if (std::count(sweep.values.begin(), sweep.values.end(), sweep.values.back()) > 1)
      throw CLI::ValidationError("--sweep", v + " stands twice in \"" + text + "\"");
  }
  return sweep;
}

// The shortest text that reads back as `value`, so two values never share a
// run's label (and its folder): 0.3000001 and 0.3000002 stay apart.
std::string exactNumber(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

int runReport(const std::string& mesh, const std::string& outDir, const plush::Parameters& params,
              const std::vector<std::string>& sweepTexts, int imageSize, bool quiet, const StuffingRequest* stuffing) {
  if (!plush::hasDisplay()) throw CLI::ValidationError("report", plush::kNoDisplayMessage);
  std::vector<std::string> written = plush::PlushPipeline::patternFileNames();
  written.insert(written.end(), {"report.html", "report.pdf"});
  const plush::OutputDirectory claimed(outDir, written, {mesh}, {"runs"});
  std::vector<Sweep> sweeps;
  for (const auto& text : sweepTexts) sweeps.push_back(parseSweep(text));
  // Every combination; the sweep named last varies fastest.
  std::vector<std::vector<double>> combinations{{}};
  for (const Sweep& sweep : sweeps) {
    std::vector<std::vector<double>> next;
    for (const auto& c : combinations)
      for (double v : sweep.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    combinations = next;
  }
  // Sweep values go through params.json's reader, so every numeric key is checked as there.
  auto withValues = [&](const std::vector<double>& values, std::string& label) {
    nlohmann::json j = nlohmann::json::parse(plush::parametersToJson(params));
    label.clear();
    for (std::size_t k = 0; k < sweeps.size(); ++k) {
      if (!j.contains(sweeps[k].name))
        throw CLI::ValidationError("--sweep", "unknown parameter \"" + sweeps[k].name + "\"");
      if (j[sweeps[k].name].is_number_integer()) j[sweeps[k].name] = static_cast<int>(values[k]);
      else j[sweeps[k].name] = values[k];
      label += (label.empty() ? "" : ", ") + sweeps[k].name + "=" + exactNumber(values[k]);
    }
    return plush::parametersFromJson(j.dump(), "--sweep");
  };
  std::vector<std::pair<plush::Parameters, std::string>> runs;
  for (const auto& values : combinations) {
    std::string label;
    const plush::Parameters p = withValues(values, label);
    runs.push_back({p, label});
  }
  plush::PlushPipeline pipeline;
  runFieldStages(pipeline, mesh, runs.front().first, quiet);
  // Everything goes into a folder beside the output first and moves in when
  // whole, so a run that fails half way leaves nothing behind.
  plush::StagingDirectory stage{fs::path(outDir)};
  const fs::path& staging = stage.path();
  const std::string work = staging.string();
  plush::ReportBuilder report(work, {imageSize});
  std::vector<std::string> swept;
  for (const Sweep& s : sweeps) swept.push_back(s.name);
  bool firstRun = true;
  for (const auto& [p, label] : runs) {
    if (!quiet) std::cerr << "plushlab: report run " << (label.empty() ? "(no sweep)" : label) << "\n";
    pipeline.setParameters(p);  // only the stages downstream of a changed parameter run again
    pipeline.update();
    const plush::PatternResult result = pipeline.makePattern();
    // Each combination's outputs, pattern.json with them, beside the report.
    pipeline.writePattern(label.empty() ? work : (staging / "runs" / plush::fileNameOf(label)).string(), result, false);
    report.addRun(label, plush::reportRunOf(pipeline, result));
    if (stuffing && firstRun) {
      const plush::Fabric fabric = stuffing->cloth();
      const double pressurePa = stuffing->pressurePa();
      plush::SolveOptions solve = stuffing->solve;
      showSolveProgress(solve, quiet);
      const plush::StuffedToy toy = plush::stuffPattern(result.pattern, mesh, fabric, pressurePa, solve);
      endProgressLine();
      if (!quiet) std::cerr << "plushlab: stuffed: " << plush::stuffedSummary(toy) << "\n";
      report.addStuffedToy(plush::sewnModelPolyData(toy), plush::stuffedToyPolyData(toy), toy, fabric.name, pressurePa);
    }
    firstRun = false;
  }
  report.write(pipeline.inputName(), pipeline.checkReport().text(), swept);
  stage.commit();  // an older report's runs/ is replaced
  if (!quiet)
    std::cerr << "plushlab: wrote report.html and " << report.images().size() << " images to " << outDir << "\n";
  return kDone;
}

// The toy of one seed: toy.off (the union), toy.obj (the union with a group
// per part and a material per category), components/ (each part closed) and
// toy.json (the parts and the part of every face of toy.off).
int runMakeToy(unsigned seed, double edgeLength, double blend, const std::string& outDir, bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const plush::OutputDirectory claimed(outDir, {}, {});
  plush::Toy toy = plush::makeToy(seed, edgeLength);
  if (blend > 0) {
    // Smooth junctions: the union's creases become fillets, and each face
    // belongs to the part it now lies nearest.
    toy.united = plush::blendJunctions(toy.united, toy.model, blend);
    toy.facePart = plush::labelFacesByPart(toy.united, toy.model);
  }
  plush::StagingDirectory stage{fs::path(outDir)};
  auto write = [&](const fs::path& name, const std::string& text) {
    fs::create_directories((stage.path() / name).parent_path());
    std::ofstream out(stage.path() / name, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error((fs::path(outDir) / name).string() + ": cannot write");
  };
  std::vector<std::string> groups, materials;
  nlohmann::json parts = nlohmann::json::array();
  std::vector<double> area(toy.model.parts.size(), 0.0);
  for (int f = 0; f < toy.united.numTriangles(); ++f) area[toy.facePart[f]] += plush::triangleArea(toy.united, f);
  for (std::size_t k = 0; k < toy.model.parts.size(); ++k) {
    const plush::ToyPart& part = toy.model.parts[k];
    char file[64];
    std::snprintf(file, sizeof file, "components/%02zu_%s.off", k, part.name.c_str());
    write(file, plush::offText(toy.components[k]));
    groups.push_back(part.name);
    materials.push_back(plush::partCategoryName(part.category));
    parts.push_back({{"name", part.name},
                     {"category", plush::partCategoryName(part.category)},
                     {"shape", part.shape == plush::ToyPart::Shape::Capsule ? "capsule" : "ellipsoid"},
                     {"file", file},
                     {"area", area[k]}});
  }
  write("toy.off", plush::offText(toy.united));
  {
    // The parts as one file of intersecting closed components, as a designer's model is.
    plush::TriMesh all;
    for (const plush::TriMesh& c : toy.components) {
      const int offset = all.numVertices();
      all.positions.insert(all.positions.end(), c.positions.begin(), c.positions.end());
      for (auto t : c.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }
    write("components.off", plush::offText(all));
  }
  write("toy.obj", plush::objText(toy.united, toy.facePart, groups, materials));
  const nlohmann::json manifest = {{"format", "plushlab-toy"}, {"version", 1},       {"seed", seed},
                                   {"edge_length", edgeLength}, {"blend", blend},  {"parts", parts},
                                   {"face_part", toy.facePart}};
  write("toy.json", manifest.dump(1) + "\n");
  stage.commit();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: toy " << seed << ": " << toy.model.parts.size() << " parts, union of "
              << toy.united.numVertices() << " vertices and " << toy.united.numTriangles() << " faces in "
              << std::fixed << std::setprecision(2) << seconds << " s; wrote toy.off, toy.obj, toy.json, components.off and "
              << toy.components.size() << " components to " << outDir << "\n";
  }
  return kDone;
}

// The model as the pipeline sees it (checked, oriented, unioned, unit
// diagonal) and its parts.
struct PreparedParts {
  plush::PreparedMesh prepared;
  plush::ModelParts parts;
};

PreparedParts preparedParts(const std::string& mesh, plush::Segmenter segmenter) {
  PreparedParts out;
  out.prepared = plush::prepareMesh(plush::readMeshFile(mesh), fs::path(mesh).filename().string());
  out.parts = plush::modelParts(out.prepared.mesh, segmenter);
  return out;
}

// The parts of a model, one line each, in the input's units.
int runParts(const std::string& mesh, plush::Segmenter segmenter) {
  const PreparedParts p = preparedParts(mesh, segmenter);
  const std::vector<plush::PartSummary> summaries = plush::summarizeParts(p.prepared.mesh, p.parts);
  std::cout << fs::path(mesh).filename().string() << ": " << p.parts.parts << " parts (from the " << p.parts.source
            << ")\n" << std::fixed;
  for (int k = 0; k < p.parts.parts; ++k) {
    const Eigen::Vector3d c = p.prepared.transform.toOriginal(summaries[k].centroid);
    std::cout << "  part " << k << (p.parts.categories.empty() ? "" : " (" + p.parts.categories[k] + ")") << ": "
              << std::setprecision(1) << 100.0 * summaries[k].areaFraction
              << " % of the surface, centre " << std::setprecision(4) << c.x() << " " << c.y() << " " << c.z() << "\n";
  }
  return kDone;
}

// Part `part` moved by `placement` (translation in the input's units) and
// merged back, written as OBJ with a group and material per face label.
int runEditPart(const std::string& mesh, int part, plush::PartPlacement placement, const std::string& output,
                plush::Segmenter segmenter, bool quiet) {
  std::error_code ignored;
  if (fs::equivalent(mesh, output, ignored))
    throw CLI::ValidationError("--output", output + " is the input mesh; write the edited model to another file");
  // A folder cannot be the file written: refused before the work, as an
  // output directory that cannot be used is.
  if (output.empty() || output.back() == '/' || fs::is_directory(output))
    throw CLI::ValidationError("--output", output + " is a directory, not a file: name the OBJ file to write (e.g. " +
                                               (fs::path(output) / "edited.obj").lexically_normal().string() + ")");
  if (const fs::path folder = fs::absolute(output).parent_path(); fs::is_directory(folder) && ::access(folder.c_str(), W_OK) != 0)
    throw CLI::ValidationError("--output", output + ": cannot write into " + folder.string() + " (" + std::strerror(errno) + ")");
  const auto start = std::chrono::steady_clock::now();
  const PreparedParts p = preparedParts(mesh, segmenter);
  // A part the model does not have is a bad argument (exit 2), as a bad
  // --scale is; plushlab parts lists them.
  const int parts = p.parts.facePart.empty() ? 0 : *std::max_element(p.parts.facePart.begin(), p.parts.facePart.end()) + 1;
  if (part < 0 || part >= parts)
    throw CLI::ValidationError("--part", std::to_string(part) + " is not a part of " + fs::path(mesh).filename().string() +
                                             " (it has parts 0 to " + std::to_string(parts - 1) + "; plushlab parts lists them)");
  placement.translation *= p.prepared.transform.scale;
  plush::EditedModel edited = plush::editPart(p.prepared.mesh, p.parts.facePart, part, placement);
  for (auto& v : edited.mesh.positions) v = p.prepared.transform.toOriginal(v);
  plush::StagedFiles staged;
  staged.write(output, plush::labelledObjText(edited.mesh));
  staged.commit();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "plushlab: part " << part << " of " << p.parts.parts << " (from the " << p.parts.source
              << ") merged back: " << edited.mesh.numVertices() << " vertices, " << edited.mesh.numTriangles()
              << " faces, in " << std::fixed << std::setprecision(2) << seconds
              << " s; wrote " << output << "\n";
  }
  return kDone;
}

// The toy DIR/pattern.json sews into, stuffed: stuffed.vtp and stuffed.json
// beside it.
int runSimulate(const std::string& dir, StuffingRequest request, bool quiet, bool timings) {
  const std::string patternPath = (fs::path(dir) / "pattern.json").string();
  if (!fs::is_regular_file(patternPath))
    throw plush::InvalidInput(patternPath + ": no such file (plushlab simulate reads the pattern.json that "
                              "plushlab pattern writes into DIR)");
  const plush::Fabric fabric = request.cloth();
  const double pressurePa = request.pressurePa();
  const plush::OutputDirectory claimed(dir, {"stuffed.vtp", "stuffed.json"}, {patternPath});
  const plush::Pattern pattern = plush::readPatternFile(patternPath);
  showSolveProgress(request.solve, quiet);
  const plush::StuffedToy toy = plush::stuffPattern(pattern, patternPath, fabric, pressurePa, request.solve);
  return writeStuffed(dir, toy, fabric, pressurePa, request.solve, quiet, timings);
}

// --fabric, --stuffing, --tolerance, --max-steps.
void addStuffingOptions(CLI::App* command, StuffingRequest& request) {
  command->add_option("--fabric", request.fabric, "cotton, fleece or minky")
      ->check(CLI::IsMember(plush::fabricNames()))
      ->capture_default_str();
  command->add_option("--stuffing", request.stuffing, "soft, firm or a pressure in Pa")
      ->check([](const std::string& value) {
        try {
          plush::stuffingPressurePa(value);
        } catch (const plush::InvalidInput& e) {
          return std::string(e.what());
        }
        return std::string();
      })
      ->capture_default_str();
  command->add_option("--tolerance", request.solve.gradientTolerance,
                      "settled when the unbalanced force is this share of the stuffing's")
      ->check(CLI::Range(1e-12, 1e-1))
      ->capture_default_str();
  command->add_option("--max-steps", request.solve.maxIterations, "give up after this many Newton steps (exit 4)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  vtkObject::GlobalWarningDisplayOff();  // failures reach the user as messages below, once
  // The seam removal flattens thousands of pieces, each with large short-lived
  // buffers; glibc would map and unmap every one of them (page faults on each
  // use). Kept in the heap instead, which makes a big mesh's removal much
  // faster.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"PlushLab: plush sewing patterns from closed triangle meshes"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "plushlab " PLUSH_VERSION);

  std::string mesh, outDir;
  bool noSelfIntersections = false, infoFillHoles = false, infoWrap = false, quiet = false;

  CLI::App* info = app.add_subcommand("info", "check a mesh and print the report (exit 1 if it would be refused)");
  info->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  info->add_flag("--no-self-intersections", noSelfIntersections, "skip the self-intersection test");
  info->add_flag("--fill-holes", infoFillHoles, "treat open boundaries as repairable");
  info->add_flag("--wrap", infoWrap, "wrap the mesh as plushlab pattern --wrap would, and say how far the wrap is from it");

  CLI::App* fields = app.add_subcommand("fields", "compute curvature, conformal factor, skeleton and edge weights");
  fields->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  fields->add_option("-o,--output", outDir, "output directory (created when missing)")->required();
  fields->add_flag("-q,--quiet", quiet, "print nothing but errors");
  ParameterOptions parameterOptions;
  parameterOptions.addTo(fields);

  CLI::App* pattern = app.add_subcommand("pattern", "place seams, cut and flatten the pieces, write pattern.json");
  pattern->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  pattern->add_option("-o,--output", outDir, "output directory (created when missing)")->required();
  pattern->add_flag("-q,--quiet", quiet, "print nothing but errors");
  bool noTimings = false;
  pattern->add_flag("--no-timings", noTimings, "leave the per-stage seconds out of pattern.json (byte-identical runs)");
  ParameterOptions patternParameters;
  patternParameters.addTo(pattern);
  patternParameters.addPatternOptionsTo(pattern);
  bool patternSimulate = false;
  StuffingRequest patternStuffing;
  pattern->add_flag("--simulate", patternSimulate, "stuff the pattern too: stuffed.vtp and stuffed.json (see simulate)");
  pattern->add_option("--compensate", patternStuffing.compensateRounds,
                      "N: change the pieces, up to N rounds, until the stuffed toy comes closer to the model; the "
                      "sheets are the closest round's (implies --simulate)")
      ->expected(0, 1)
      ->default_str("2")
      ->check(CLI::Range(1, 10));
  addStuffingOptions(pattern, patternStuffing);

  CLI::App* reportCommand = app.add_subcommand(
      "report", "pattern a mesh and write report.html with its fields, seams and pattern as pictures (needs a display: "
                "run under xvfb-run when there is none)");
  reportCommand->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  reportCommand->add_option("-o,--output", outDir, "output directory (created when missing)")->required();
  reportCommand->add_flag("-q,--quiet", quiet, "print nothing but errors");
  std::vector<std::string> sweepTexts;
  reportCommand->add_option("--sweep", sweepTexts,
                            "NAME=V1,V2,...: run every combination of the swept values (repeatable)");
  int imageSize = 600;
  reportCommand->add_option("--image-size", imageSize, "pictures are this many pixels square")
      ->check(CLI::Range(64, 4096));
  ParameterOptions reportParameters;
  reportParameters.addTo(reportCommand);
  reportParameters.addPatternOptionsTo(reportCommand);
  bool reportSimulate = false;
  StuffingRequest reportStuffing;
  reportCommand->add_flag("--simulate", reportSimulate,
                          "stuff the first run's pattern and show the model and the stuffed toy side by side");
  addStuffingOptions(reportCommand, reportStuffing);

  CLI::App* makeToyCommand = app.add_subcommand(
      "make-toy", "generate a toy from primitives (body, head, arms, legs, ears, snout, tail) with the part of every face");
  unsigned toySeed = 1;
  double toyEdge = 0.035;
  makeToyCommand->add_option("--seed", toySeed, "the toy's seed: the same seed gives the same toy")->required();
  makeToyCommand->add_option("-o,--output", outDir, "output directory (created when missing)")->required();
  makeToyCommand->add_option("--edge-length", toyEdge, "edge length of the meshes (the toy stands about 2 tall)")
      ->check(CLI::Range(0.01, 0.2))
      ->default_val(0.035);
  double toyBlend = 0.0;
  makeToyCommand->add_option("--blend", toyBlend,
                             "smooth junctions: the parts blend into each other in fillets about this wide (0: creases)")
      ->check(CLI::Range(0.0, 0.3))
      ->default_val(0.0);
  makeToyCommand->add_flag("-q,--quiet", quiet, "print nothing but errors");

  CLI::App* partsCommand =
      app.add_subcommand("parts", "list the parts of a model: its face labels, else the refined segmentation");
  partsCommand->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  std::string partsSegmenter = plush::nameOf(plush::kSegmenters, plush::Parameters{}.segmenter);
  addSegmenterOption(partsCommand, partsSegmenter);

  CLI::App* editPartCommand = app.add_subcommand(
      "edit-part", "move, turn or scale one part of a model (see plushlab parts) and merge it back into one surface");
  int editedPart = 0;
  std::vector<double> translate{0, 0, 0}, rotate{0, 0, 0};
  double partScale = 1.0;
  std::string editOutput;
  editPartCommand->add_option("MESH", mesh, "mesh file (.off .obj .ply .stl .vtp .vtk)")->required();
  addSegmenterOption(editPartCommand, partsSegmenter);
  editPartCommand->add_option("--part", editedPart, "the part, as plushlab parts numbers them")->required();
  editPartCommand->add_option("--translate", translate, "X,Y,Z in the mesh's units")
      ->delimiter(',')
      ->expected(3)
      ->check(finiteWithin(plush::kLargestCoordinate));
  editPartCommand->add_option("--rotate", rotate, "degrees about x, then y, then z, through the part's centre")
      ->delimiter(',')
      ->expected(3)
      ->check(finiteWithin(3600.0));
  editPartCommand->add_option("--scale", partScale, "about the part's centre")->check(CLI::Range(1e-3, 1e3));
  editPartCommand->add_option("-o,--output", editOutput, "the edited model (.obj, a group per part)")->required();
  editPartCommand->add_flag("-q,--quiet", quiet, "print nothing but errors");

  CLI::App* makeTemplatesCommand = app.add_subcommand(
      "make-templates", "generate the seam template library (the shipped one is resources/templates)");
  makeTemplatesCommand->add_option("-o,--output", outDir, "output directory (created when missing)")->required();
  makeTemplatesCommand->add_flag("-q,--quiet", quiet, "print nothing but errors");

  CLI::App* simulateCommand = app.add_subcommand(
      "simulate", "sew DIR/pattern.json into the toy, stuff it, and write stuffed.vtp and stuffed.json: how far the "
                  "stuffed toy is from the model");
  std::string simulateDir;
  StuffingRequest stuffing;
  simulateCommand->add_option("DIR", simulateDir, "the folder plushlab pattern wrote")->required();
  addStuffingOptions(simulateCommand, stuffing);
  simulateCommand->add_flag("--no-timings", noTimings, "leave the seconds out of stuffed.json (byte-identical runs)");
  simulateCommand->add_flag("-q,--quiet", quiet, "print nothing but errors");

  CLI::App* trainCommand = app.add_subcommand(
      "train-segmenter", "train the part segmenter's point network from scratch on generated toys (the shipped one is "
                         "resources/segmenter/pointnet.pt)");
  TrainSegmenterRequest train;
  trainCommand->add_option("-o,--output", train.outDir, "output directory (created when missing)")->required();
  trainCommand->add_option("--toys", train.toys.toys, "generated toys to learn from (seeds 10000 on)")
      ->default_val(train.toys.toys)->check(CLI::Range(1, 1000000));
  trainCommand->add_option("--steps", train.training.steps, "optimiser steps")
      ->default_val(train.training.steps)->check(CLI::Range(1, 10000000));
  trainCommand->add_option("--batch", train.training.batch, "clouds per step")
      ->default_val(train.training.batch)->check(CLI::Range(1, 256));
  trainCommand->add_option("--points", train.toys.points, "points per cloud")
      ->default_val(train.toys.points)->check(CLI::Range(300, 16384));
  trainCommand->add_option("--halving-steps", train.training.halvingSteps, "the learning rate is halved every this many steps")
      ->default_val(train.training.halvingSteps)->check(CLI::Range(1, 10000000));
  trainCommand->add_option("--seed", train.training.seed, "the weights' and libtorch's seed")->default_val(train.training.seed);
  trainCommand->add_option("--threads", train.training.threads, "libtorch threads (the same threads give the same weights)")
      ->default_val(train.training.threads)->check(CLI::Range(1, 256));
  trainCommand->add_flag("-q,--quiet", train.quiet, "print nothing but errors");

  app.add_subcommand("params", "print the default parameters as params.json");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kDone : kBadArguments;
  }

  try {
    if (app.got_subcommand("info")) return runInfo(mesh, !noSelfIntersections, infoFillHoles, infoWrap);
    if (app.got_subcommand("fields"))
      return runFields(mesh, outDir, parameterOptions.resolve(fields), quiet);
    if (app.got_subcommand("pattern"))
      return runPattern(mesh, outDir, patternParameters.resolve(pattern), quiet, !noTimings,
                        patternSimulate || patternStuffing.compensateRounds > 0 ? &patternStuffing : nullptr);
    if (app.got_subcommand("make-toy")) return runMakeToy(toySeed, toyEdge, toyBlend, outDir, quiet);
    plush::Segmenter chosenSegmenter = plush::Segmenter::Sdf;
    plush::valueOf(plush::kSegmenters, partsSegmenter, chosenSegmenter);
    if (app.got_subcommand("parts")) return runParts(mesh, chosenSegmenter);
    if (app.got_subcommand("make-templates")) return runMakeTemplates(outDir, quiet);
    if (app.got_subcommand("train-segmenter")) return runTrainSegmenter(train);
    if (app.got_subcommand("edit-part")) {
      plush::PartPlacement placement;
      placement.translation = Eigen::Vector3d(translate[0], translate[1], translate[2]);
      placement.rotationDegrees = Eigen::Vector3d(rotate[0], rotate[1], rotate[2]);
      placement.scale = partScale;
      return runEditPart(mesh, editedPart, placement, editOutput, chosenSegmenter, quiet);
    }
    if (app.got_subcommand("simulate")) return runSimulate(simulateDir, stuffing, quiet, !noTimings);
    if (app.got_subcommand("report"))
      return runReport(mesh, outDir, reportParameters.resolve(reportCommand), sweepTexts, imageSize, quiet,
                       reportSimulate ? &reportStuffing : nullptr);
    std::cout << plush::parametersToJson(plush::Parameters{}) << "\n";
    return kDone;
  } catch (const CLI::ValidationError& e) {
    std::cerr << "plushlab: error: " << e.what() << "\n";
    return kBadArguments;
  } catch (const plush::UnusableOutput& e) {
    std::cerr << "plushlab: error: " << e.what() << "\n";
    return kBadArguments;
  } catch (const plush::InvalidInput& e) {
    std::cerr << "plushlab: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const plush::SolverFailure& e) {
    std::cerr << "plushlab: internal failure: " << e.what() << "\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "plushlab: internal failure: " << e.what() << "\n";
    return kInternal;
  }
}
