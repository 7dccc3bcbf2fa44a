# The filters' headers as a VTK module, for VTK's wrappers only: the code is
# plushfilters' (filters/CMakeLists.txt), compiled once for the programs and
# the Python package alike, so this module is header-only and links it.
set(headers)
foreach(class vtkPlushAlgorithm vtkPlushPrepare vtkPlushCurvature vtkPlushConformalFactor
        vtkPlushSkeleton vtkPlushEdgeWeights vtkPlushSeamCandidates vtkPlushSeamRemoval
        vtkPlushFlatten vtkPlushLayout vtkPlushPatternData)
  list(APPEND headers "${PROJECT_SOURCE_DIR}/filters/${class}.h")
endforeach()

vtk_module_add_module(PlushLab::PlushFilters HEADER_ONLY HEADERS ${headers})
vtk_module_link(PlushLab::PlushFilters INTERFACE plushfilters)

# vtkWrapHierarchy and vtkWrapPython read the module target's own
# INCLUDE_DIRECTORIES (empty on a header-only target): give them the
# filters', the core's and VTK's headers, so that macros such as
# vtkSetEnumMacro expand.
set_property(TARGET PlushFilters PROPERTY INCLUDE_DIRECTORIES
  "$<TARGET_PROPERTY:plushfilters,INTERFACE_INCLUDE_DIRECTORIES>")
