// Image regression of the views, in the manner of VTK's own tests: each view
// of a capsule (made in code, patterned by the pipeline) is rendered and
// compared with its baseline PNG under tests/baselines/. A pixel differs when
// a channel is off by more than 40; a view fails when more than 1 % of its
// pixels differ, and then the rendering and a difference image are kept in
// the build folder (view_baselines/). PLUSH_UPDATE_BASELINES=1 rewrites the
// baselines instead (look at them before committing).
#include "FieldView.h"
#include "PatternView.h"
#include "PlushPipeline.h"
#include "PolyDataConversion.h"
#include "SeamsView.h"
#include "Shapes.h"
#include "ViewImage.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

constexpr int kSize = 240;

vtkSmartPointer<vtkImageData> readPng(const fs::path& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

// Renders `renderer` and compares it with baselines/<name>.png.
void compareWithBaseline(vtkRenderer* renderer, const std::string& name) {
  const fs::path kept = fs::current_path() / "view_baselines";
  fs::create_directories(kept);
  const fs::path rendered = kept / (name + ".png");
  plush::writeViewPng(renderer, rendered.string(), kSize, kSize);
  const fs::path baseline = fs::path(PLUSH_BASELINES_DIR) / (name + ".png");
  if (std::getenv("PLUSH_UPDATE_BASELINES")) {
    fs::copy_file(rendered, baseline, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "baseline written: " << baseline;
  }
  ASSERT_TRUE(fs::exists(baseline)) << baseline << " missing (PLUSH_UPDATE_BASELINES=1 writes it)";
  auto a = readPng(rendered), b = readPng(baseline);
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  ASSERT_EQ(da[0], db[0]);
  ASSERT_EQ(da[1], db[1]);
  vtkNew<vtkImageData> diff;
  diff->SetDimensions(da[0], da[1], 1);
  diff->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  int differing = 0;
  for (int y = 0; y < da[1]; ++y)
    for (int x = 0; x < da[0]; ++x) {
      const auto* p = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* q = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      auto* d = static_cast<unsigned char*>(diff->GetScalarPointer(x, y, 0));
      int worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(p[c]) - int(q[c])));
      differing += worst > 40;
      for (int c = 0; c < 3; ++c) d[c] = static_cast<unsigned char>(255 - std::min(255, 4 * worst));
    }
  const double fraction = double(differing) / (da[0] * da[1]);
  if (fraction > 0.01) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((kept / (name + ".diff.png")).string().c_str());
    writer->SetInputData(diff);
    writer->Write();
  }
  EXPECT_LE(fraction, 0.01) << name << ": " << differing << " pixels differ; see " << kept;
}

class ViewBaselines : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pipeline_ = new plush::PlushPipeline;
    pipeline_->setInputMesh(plush::toPolyData(plush::shapes::capsule(1.2, 0.4, 0.08)), "capsule");
    pipeline_->update();
    pipeline_->makePattern();
  }
  static void TearDownTestSuite() { delete pipeline_; }
  static plush::PlushPipeline* pipeline_;
};
plush::PlushPipeline* ViewBaselines::pipeline_ = nullptr;

}  // namespace

TEST_F(ViewBaselines, ConformalFactorWithExtremePoints) {
  plush::FieldViewOptions options;
  options.array = "ConformalFactor";
  auto renderer = plush::makeFieldView(pipeline_->fields(), pipeline_->extremePoints(), nullptr, options);
  plush::setCameraAxes(renderer, {"-y", "z"});
  compareWithBaseline(renderer, "fields_conformal_factor");
}

TEST_F(ViewBaselines, SeamsAndPieces) {
  auto renderer = plush::makeSeamsView(pipeline_->flattenFilter()->GetOutput(0), pipeline_->flattenFilter()->GetOutput(2),
                                       nullptr, {});
  plush::setCameraAxes(renderer, {"-y", "z"});
  compareWithBaseline(renderer, "seams_front");
}

TEST_F(ViewBaselines, Pattern) {
  auto renderer = plush::makePatternView(pipeline_->layoutFilter()->GetOutput(0), pipeline_->layoutFilter()->GetOutput(1),
                                         pipeline_->layoutFilter()->GetOutput(2), {});
  compareWithBaseline(renderer, "pattern");
}
