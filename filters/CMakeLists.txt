# plushfilters: thin VTK filters around plushcore, and the pipeline object.
add_library(plushfilters STATIC
  PolyDataConversion.cxx
  MeshFileIO.cxx
  vtkPlushAlgorithm.cxx
  vtkPlushPrepare.cxx
  vtkPlushCurvature.cxx
  vtkPlushConformalFactor.cxx
  vtkPlushSkeleton.cxx
  vtkPlushEdgeWeights.cxx
  vtkPlushSeamCandidates.cxx
  vtkPlushSeamRemoval.cxx
  vtkPlushFlatten.cxx
  vtkPlushLayout.cxx
  vtkPlushPatternData.cxx
  SeamMeshData.cxx
  PatternExport.cxx
  StuffedToyData.cxx
  PlushPipeline.cxx
)
target_include_directories(plushfilters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plushfilters PUBLIC plushcore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::IOXML VTK::IOLegacy)
# Position-independent, as plushcore: the Python package (python/) links
# these objects into a shared extension module.
set_target_properties(plushfilters PROPERTIES POSITION_INDEPENDENT_CODE ON)
