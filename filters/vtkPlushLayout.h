// vtkPlushLayout: the flat pieces made into sheets (core: pattern/Layout.h):
// scaled to size, seam allowance, notches, grain lines, labels, mirror
// pairs, sewing order, nesting on the fabric and on the paper canvas.
//
// Input port 0: flat pieces carrying the pattern document
// (vtkPlushPatternData; vtkPlushFlatten's output port 1 does), so a size or
// allowance change re-runs this filter only. Output port 0: the pieces as placed on
// the fabric, mm (PieceId, AreaDistortion, point data SourceVertex). Output
// port 1: the fabric drawing's lines (cell data LineKind: 0 cut, 1 sew,
// 2 notch, 3 grain, 4 internal; PieceId). Output port 2: its texts as
// vertices (point data Label, LabelKind, LabelHeight in mm). GetPattern()
// holds the document.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "pattern/Layout.h"
#include "pattern/Pattern.h"

class vtkPlushLayout : public vtkPlushAlgorithm {
 public:
  static vtkPlushLayout* New();
  vtkTypeMacro(vtkPlushLayout, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest extent of the sewn toy, mm. Default 300.
  vtkSetClampMacro(SizeMm, double, 10.0, 10000.0);
  vtkGetMacro(SizeMm, double);
  /// > 0: the toy's height along the up axis instead, mm. Default 0.
  vtkSetClampMacro(HeightMm, double, 0.0, 10000.0);
  vtkGetMacro(HeightMm, double);
  /// Model up axis and grain axis (input coordinates), unit vectors.
  vtkSetVector3Macro(Up, double);
  vtkGetVector3Macro(Up, double);
  vtkSetVector3Macro(GrainAxis, double);
  vtkGetVector3Macro(GrainAxis, double);
  /// Seam allowance, mm (0: none). Default 6.
  vtkSetClampMacro(AllowanceMm, double, 0.0, 50.0);
  vtkGetMacro(AllowanceMm, double);
  /// Arc length between notches, mm (0: end notches only). Default 40.
  vtkSetClampMacro(NotchSpacingMm, double, 0.0, 1000.0);
  vtkGetMacro(NotchSpacingMm, double);
  /// Fabric width, mm. Default 1100.
  vtkSetClampMacro(FabricWidthMm, double, 100.0, 10000.0);
  vtkGetMacro(FabricWidthMm, double);
  /// Rotations on the fabric: every grain arrow down the fabric (Fixed, the
  /// default: a pile runs one way), steps of 90 degrees or of 15 degrees.
  vtkSetEnumMacro(Rotations, plush::NestRotations);
  vtkGetEnumMacro(Rotations, plush::NestRotations);
  /// Printable width of a page, mm (the paper canvas is a whole number of pages wide). Default 190 (A4).
  vtkSetClampMacro(PageWidthMm, double, 50.0, 2000.0);
  vtkGetMacro(PageWidthMm, double);

  /// The properties above as the core's layout options.
  plush::LayoutOptions GetOptions() const;

  /// The last successful execution's pattern.
  const plush::Pattern& GetPattern() const { return this->Pattern; }

  vtkPlushLayout(const vtkPlushLayout&) = delete;
  void operator=(const vtkPlushLayout&) = delete;

 protected:
  vtkPlushLayout();
  ~vtkPlushLayout() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;

 private:
  double SizeMm = 300.0;
  double HeightMm = 0.0;
  double Up[3] = {0.0, 1.0, 0.0};
  double GrainAxis[3] = {0.0, -1.0, 0.0};
  double AllowanceMm = 6.0;
  double NotchSpacingMm = 40.0;
  double FabricWidthMm = 1100.0;
  plush::NestRotations Rotations = plush::NestRotations::Fixed;
  double PageWidthMm = 190.0;
  plush::Pattern Pattern;
};
