"""PlushLab's VTK filters (filters/vtkPlush*.h) for Python.

    import vtk
    from plushlab import vtkPlushPrepare, vtkPlushCurvature

The classes are wrapped by VTK's own wrapper (vtkWrapPython), so they take
part in any VTK pipeline: SetInputConnection, GetOutputPort, Update, and
the Set/Get methods of numbers, booleans and strings. Methods whose types
are PlushLab's own C++ structs (plush::...) are not wrapped.
"""
# Our classes derive from vtkPolyDataAlgorithm: VTK's execution model must be
# loaded first (the extension module also imports it itself).
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .vtkPlushFilters import *  # noqa: F401,F403
