"""The PlushLab filters from Python (issue 41), with Debian's python3-vtk9.

Run by ctest with PYTHONPATH set to the built package (build/python):
a pipeline on a sphere made here, checked against known answers, and a
refused mesh whose error reaches Python.
"""
import math
import unittest

import vtk
from vtk.util import numpy_support

import plushlab
from plushlab import (vtkPlushAlgorithm, vtkPlushConformalFactor, vtkPlushCurvature,
                      vtkPlushEdgeWeights, vtkPlushPrepare, vtkPlushSkeleton)


def sphere(radius=1.0, resolution=48):
    s = vtk.vtkSphereSource()
    s.SetRadius(radius)
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    s.Update()
    return s


def open_sphere():
    """A sphere with one triangle taken out: a hole, which Prepare refuses."""
    mesh = sphere(resolution=16).GetOutput()
    polys = vtk.vtkCellArray()
    ids = vtk.vtkIdList()
    for c in range(1, mesh.GetNumberOfPolys()):
        mesh.GetCellPoints(c, ids)
        polys.InsertNextCell(ids)
    out = vtk.vtkPolyData()
    out.SetPoints(mesh.GetPoints())
    out.SetPolys(polys)
    return out


def array(data, name, cells=False):
    attributes = data.GetCellData() if cells else data.GetPointData()
    a = attributes.GetArray(name)
    if a is None:
        raise AssertionError(f"no array {name}")
    return numpy_support.vtk_to_numpy(a)


class Classes(unittest.TestCase):
    def test_every_filter_is_a_vtk_algorithm(self):
        for name in ("vtkPlushPrepare", "vtkPlushCurvature", "vtkPlushConformalFactor",
                     "vtkPlushSkeleton", "vtkPlushEdgeWeights", "vtkPlushSeamCandidates",
                     "vtkPlushSeamRemoval", "vtkPlushFlatten", "vtkPlushLayout"):
            f = getattr(plushlab, name)()
            self.assertIsInstance(f, vtkPlushAlgorithm, name)
            self.assertIsInstance(f, vtk.vtkPolyDataAlgorithm, name)
            self.assertEqual(f.GetClassName(), name)

    def test_parameters_set_and_get(self):
        p = vtkPlushPrepare()
        self.assertFalse(p.GetFillHoles())
        p.FillHolesOn()
        self.assertTrue(p.GetFillHoles())
        p.SetWrapAlpha(0.02)
        self.assertAlmostEqual(p.GetWrapAlpha(), 0.02)
        p.SetSourceName("bär.obj")
        self.assertEqual(p.GetSourceName(), "bär.obj")
        w = vtkPlushEdgeWeights()
        w.SetAlpha(100.0)  # clamped to [0, 10] as in C++
        self.assertEqual(w.GetAlpha(), 10.0)
        m = p.GetMTime()
        p.SetFillHoles(True)  # unchanged: not modified
        self.assertEqual(p.GetMTime(), m)


class SpherePipeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.source = sphere()  # kept: a connection does not keep its producer alive
        cls.prepare = vtkPlushPrepare()
        cls.prepare.SetInputConnection(cls.source.GetOutputPort())
        cls.curvature = vtkPlushCurvature()
        cls.curvature.SetInputConnection(cls.prepare.GetOutputPort())
        cls.conformal = vtkPlushConformalFactor()
        cls.conformal.SetInputConnection(cls.curvature.GetOutputPort())
        cls.skeleton = vtkPlushSkeleton()
        cls.skeleton.SetInputConnection(cls.prepare.GetOutputPort())
        cls.weights = vtkPlushEdgeWeights()
        cls.weights.SetInputConnection(0, cls.conformal.GetOutputPort(0))
        cls.weights.SetInputConnection(1, cls.skeleton.GetOutputPort(0))
        cls.weights.Update()

    def test_no_stage_failed(self):
        for f in (self.prepare, self.curvature, self.conformal, self.skeleton, self.weights):
            self.assertEqual(f.GetErrorKind(), vtkPlushAlgorithm.NoError, f.GetErrorMessage())
            self.assertGreaterEqual(f.GetExecutionCount(), 1)

    def test_prepare_normalises_to_unit_diagonal(self):
        out = self.prepare.GetOutput()
        b = out.GetBounds()
        diagonal = math.dist(b[0::2], b[1::2])
        self.assertAlmostEqual(diagonal, 1.0, places=6)
        scale = out.GetFieldData().GetArray("NormalizeScale").GetValue(0)
        self.assertAlmostEqual(scale, 1.0 / (2.0 * math.sqrt(3.0)), delta=1e-3)  # unit sphere

    def test_unit_sphere_has_mean_curvature_one_and_gaussian_one(self):
        out = self.curvature.GetOutput()
        scale = out.GetFieldData().GetArray("NormalizeScale").GetValue(0)
        # In the prepared mesh's units (unit diagonal); times the scale: input units.
        h = array(out, "MeanCurvature") * scale
        k = array(out, "GaussianCurvature") * scale * scale
        self.assertEqual(len(h), out.GetNumberOfPoints())
        self.assertAlmostEqual(float(h.mean()), 1.0, delta=0.02)
        self.assertAlmostEqual(float(k.mean()), 1.0, delta=0.05)
        self.assertGreater(float(h.min()), 0.0)  # convex everywhere

    def test_downstream_arrays_reach_numpy(self):
        cf = array(self.conformal.GetOutput(), "ConformalFactor")
        self.assertEqual(len(cf), self.prepare.GetOutput().GetNumberOfPoints())
        edges = self.weights.GetOutput(1)
        w = array(edges, "W", cells=True)
        self.assertEqual(len(w), edges.GetNumberOfCells())
        # Euler: E = V + F - 2 on a sphere.
        mesh = self.prepare.GetOutput()
        self.assertEqual(edges.GetNumberOfCells(), mesh.GetNumberOfPoints() + mesh.GetNumberOfCells() - 2)

    def test_a_parameter_change_reruns_only_downstream(self):
        stages = (self.prepare, self.curvature, self.conformal, self.skeleton, self.weights)
        before = [f.GetExecutionCount() for f in stages]
        self.weights.SetAlpha(self.weights.GetAlpha() + 1.0)
        self.weights.Update()
        after = [f.GetExecutionCount() for f in stages]
        self.assertEqual(after, before[:-1] + [before[-1] + 1])


class RefusedMesh(unittest.TestCase):
    def test_prepare_reports_why_and_downstream_stays_empty(self):
        prepare = vtkPlushPrepare()
        prepare.SetInputData(open_sphere())
        prepare.SetSourceName("open-sphere")
        curvature = vtkPlushCurvature()
        curvature.SetInputConnection(prepare.GetOutputPort())
        curvature.Update()
        self.assertEqual(prepare.GetErrorKind(), vtkPlushAlgorithm.InvalidInputError)
        self.assertIn("open-sphere", prepare.GetErrorMessage())
        self.assertEqual(prepare.GetOutput().GetNumberOfPoints(), 0)
        self.assertEqual(curvature.GetErrorKind(), vtkPlushAlgorithm.NoError)
        self.assertEqual(curvature.GetOutput().GetNumberOfPoints(), 0)
        # Filling the hole, the same mesh goes through.
        prepare.FillHolesOn()
        curvature.Update()
        self.assertEqual(prepare.GetErrorKind(), vtkPlushAlgorithm.NoError, prepare.GetErrorMessage())
        self.assertEqual(prepare.GetErrorMessage(), "")
        self.assertGreater(curvature.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
