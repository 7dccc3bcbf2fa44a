// The commands on models and their parts: make-toy, make-templates,
// parts, edit-part.
#pragma once

#include "Choices.h"
#include "parts/EditPart.h"

#include <string>

namespace plushcli {

// The toy of one seed: toy.off (the union), toy.obj (the union with a group
// per part and a material per category), components/ (each part closed) and
// toy.json (the parts and the part of every face of toy.off).
int runMakeToy(unsigned seed, double edgeLength, double blend, const std::string& outDir, bool quiet);

// The seam template library (resources/templates) written to outDir.
int runMakeTemplates(const std::string& outDir, bool quiet);

// The parts of a model, one line each, in the input's units.
int runParts(const std::string& mesh, plush::Segmenter segmenter);

// Part `part` moved by `placement` (translation in the input's units) and
// merged back, written as OBJ with a group and material per face label.
int runEditPart(const std::string& mesh, int part, plush::PartPlacement placement, const std::string& output,
                plush::Segmenter segmenter, bool quiet);

}  // namespace plushcli
