# The filters for Python (issue 41): `import plushlab` gives the vtkPlush*
# classes, wrapped by VTK's own wrapper (vtkWrapPython) through VTK's module
# system, as Debian's python3-vtk9 wraps VTK itself. Optional: built when
# VTK has Python wrapping and Python 3's headers are there.
option(PLUSH_BUILD_PYTHON "Build the Python package of the filters (python/plushlab)" ON)
if(NOT PLUSH_BUILD_PYTHON)
  message(STATUS "PlushLab Python package: skipped (PLUSH_BUILD_PYTHON is OFF)")
  return()
endif()
if(NOT VTK_WRAP_PYTHON)
  message(STATUS "PlushLab Python package: skipped (this VTK has no Python wrapping; Debian: python3-vtk9)")
  return()
endif()
# VTK's Python component and Python 3 itself are found at the top
# (CMakeLists.txt), as OPTIONAL_COMPONENTS of VTK.
if(NOT VTK_Python_FOUND OR NOT VTK_WrappingPythonCore_FOUND OR NOT TARGET VTK::WrapPython
   OR NOT TARGET Python3::Module OR NOT Python3_Interpreter_FOUND)
  message(STATUS "PlushLab Python package: skipped (needs VTK's Python wrapping and Python 3's "
                 "interpreter and headers; Debian: python3-vtk9 python3-dev)")
  return()
endif()

include(GNUInstallDirs)
# Only this package's C++ uses the filters' code inside its extension module, so
# the "shared Python module over static modules" caveat does not apply.
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES   PlushLab::PlushFilters
  PROVIDES_MODULES  plush_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES         ${plush_modules}
  PACKAGE         PlushLabFilters
  INSTALL_HEADERS OFF
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/PlushLab")

# Installed where Debian's python3 looks (/usr/local/lib/python3.X/dist-packages
# under the default prefix); built into build/python/plushlab.
set(plush_python_destination "lib/python3.${Python3_VERSION_MINOR}/dist-packages")
vtk_module_wrap_python(
  MODULES             ${plush_modules}
  PYTHON_PACKAGE      plushlab
  MODULE_DESTINATION  "${plush_python_destination}"
  SOABI               "${Python3_SOABI}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF
  WRAPPED_MODULES     plush_wrapped_modules)
# vtk_module_wrap_python names its target after the library (vtkPlushFiltersPython).
set(plush_python_target vtkPlushFiltersPython)
set(PLUSH_PYTHON_DIR "${CMAKE_BINARY_DIR}/python" CACHE INTERNAL "PYTHONPATH of the built plushlab package")
set(PLUSH_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "The python3 the package is built for")
set_target_properties(${plush_python_target} PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${PLUSH_PYTHON_DIR}/plushlab")
configure_file(plushlab/__init__.py "${PLUSH_PYTHON_DIR}/plushlab/__init__.py" COPYONLY)
install(FILES plushlab/__init__.py DESTINATION "${plush_python_destination}/plushlab" COMPONENT python)
message(STATUS "PlushLab Python package: build/python/plushlab (PYTHONPATH=${PLUSH_PYTHON_DIR})")
