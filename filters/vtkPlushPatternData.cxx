#include "vtkPlushPatternData.h"

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPlushPatternData);
vtkInformationKeyMacro(vtkPlushPatternData, PATTERN, ObjectBase);

void vtkPlushPatternData::Attach(vtkDataObject* data, const plush::Pattern& pattern) {
  vtkNew<vtkPlushPatternData> carried;
  carried->Pattern = pattern;
  data->GetInformation()->Set(PATTERN(), carried);
}

const plush::Pattern* vtkPlushPatternData::Find(vtkDataObject* data) {
  if (!data) return nullptr;
  auto* carried = vtkPlushPatternData::SafeDownCast(data->GetInformation()->Get(PATTERN()));
  return carried ? &carried->Pattern : nullptr;
}
