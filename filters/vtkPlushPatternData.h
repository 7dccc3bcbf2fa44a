// The pattern document on the pipeline. vtkPlushFlatten's flat pieces
// (output port 1) carry the pattern in their vtkInformation under
// vtkPlushPatternData::PATTERN(), so the filter downstream (vtkPlushLayout)
// reads it from its input, whichever filter or program produced it: the
// filters work in any VTK pipeline, not only PlushPipeline's.
#pragma once

#include "pattern/Pattern.h"

#include <vtkObject.h>

class vtkDataObject;
class vtkInformationObjectBaseKey;

class vtkPlushPatternData : public vtkObject {
 public:
  static vtkPlushPatternData* New();
  vtkTypeMacro(vtkPlushPatternData, vtkObject);

  /// The key under which a data object's information holds the pattern.
  static vtkInformationObjectBaseKey* PATTERN();

  /// Puts `pattern` on `data` (replacing what it carried).
  static void Attach(vtkDataObject* data, const plush::Pattern& pattern);
  /// The pattern `data` carries, or null.
  static const plush::Pattern* Find(vtkDataObject* data);

  plush::Pattern Pattern;

  vtkPlushPatternData(const vtkPlushPatternData&) = delete;
  void operator=(const vtkPlushPatternData&) = delete;

 protected:
  vtkPlushPatternData() = default;
  ~vtkPlushPatternData() override = default;
};
