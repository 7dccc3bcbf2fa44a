// plushlab train-segmenter: the point network trained from scratch on
// generated toys, written as DIR/pointnet.pt with DIR/training.json.
#pragma once

#include "learn/SegmenterTraining.h"
#include "parts/ToyPoints.h"

#include <string>

struct TrainSegmenterRequest {
  plush::ToyTrainingSet toys;
  plush::SegmenterTrainingOptions training;
  std::string outDir;
  bool quiet = false;
};

/// Trains and writes; returns the CLI's exit code (0 done).
int runTrainSegmenter(const TrainSegmenterRequest& request);
