#!/usr/bin/env python3
"""PlushLab's filters in a VTK pipeline from Python.

    PYTHONPATH=build/python python3 examples/curvature.py [mesh.obj|.ply|.stl|.vtp]

Reads the mesh (a unit sphere when none is given), prepares it (checked,
oriented, scaled to unit bounding-box diagonal), computes its curvature
and conformal factor, and prints the ranges, in the input's units, with
numpy. A refused mesh prints why and exits with status 1.
"""
import sys

import vtk
from vtk.util import numpy_support

from plushlab import vtkPlushConformalFactor, vtkPlushCurvature, vtkPlushPrepare

READERS = {".obj": vtk.vtkOBJReader, ".ply": vtk.vtkPLYReader,
           ".stl": vtk.vtkSTLReader, ".vtp": vtk.vtkXMLPolyDataReader}


def source(path):
    if path is None:
        s = vtk.vtkSphereSource()
        s.SetRadius(1.0)
        s.SetThetaResolution(48)
        s.SetPhiResolution(48)
        return s, "sphere"
    ext = path[path.rfind("."):].lower()
    if ext not in READERS:
        sys.exit(f"{path}: not one of {', '.join(READERS)}")
    r = READERS[ext]()
    r.SetFileName(path)
    return r, path


def main():
    reader, name = source(sys.argv[1] if len(sys.argv) > 1 else None)
    prepare = vtkPlushPrepare()
    prepare.SetInputConnection(reader.GetOutputPort())
    prepare.SetSourceName(name)
    curvature = vtkPlushCurvature()
    curvature.SetInputConnection(prepare.GetOutputPort())
    conformal = vtkPlushConformalFactor()
    conformal.SetInputConnection(curvature.GetOutputPort())
    conformal.Update()
    if prepare.GetErrorKind() != prepare.NoError:
        print(prepare.GetErrorMessage(), file=sys.stderr)
        return 1

    mesh = conformal.GetOutput()
    # Curvatures are in the prepared mesh's units (unit diagonal);
    # NormalizeScale takes them back to the input's.
    scale = mesh.GetFieldData().GetArray("NormalizeScale").GetValue(0)
    h = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray("MeanCurvature")) * scale
    k = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray("GaussianCurvature")) * scale**2
    cf = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray("ConformalFactor"))
    extremes = conformal.GetOutput(1).GetNumberOfPoints()
    print(f"{name}: {mesh.GetNumberOfPoints()} vertices, {mesh.GetNumberOfCells()} triangles")
    print(f"mean curvature     {h.min():.4g} .. {h.max():.4g}, mean {h.mean():.4f} (1/input length)")
    print(f"Gaussian curvature {k.min():.4g} .. {k.max():.4g}, mean {k.mean():.4f}")
    print(f"conformal factor   {cf.min():.4g} .. {cf.max():.4g}, {extremes} extreme points")
    return 0


if __name__ == "__main__":
    sys.exit(main())
