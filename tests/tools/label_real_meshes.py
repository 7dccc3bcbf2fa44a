#!/usr/bin/python3
"""Hand labels of the parts of three sample meshes (bear, cow, triceratops),
written to tests/data/labels/NAME.parts: a face label per face of the sample
as libcgal-demo ships it (the samples themselves are never committed).

The parts are a plush maker's: head, body, ears, arms, legs, tail. Each is cut
off by a plane placed by hand across its root, looking at renders of the
model coloured by coordinate bands and then by the labels (--render writes
them to /tmp/labels_NAME.png; it needs python3-vtk9). The planes are the
judgement; this script only applies them.

    /usr/bin/python3 tests/tools/label_real_meshes.py [--render] SAMPLES_DIR
"""
import os
import sys

import numpy as np


def read_off(path):
    tokens = []
    for line in open(path):
        tokens += line.split('#')[0].split()
    i = 1 if tokens[0] == 'OFF' else 0
    nv, nf = int(tokens[i]), int(tokens[i + 1])
    i += 3
    v = np.array(tokens[i:i + 3 * nv], float).reshape(-1, 3)
    i += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tokens[i])
        faces.append([int(x) for x in tokens[i + 1:i + 1 + n]])
        i += 1 + n
    return v, faces


def beyond(c, base, centre, tip, side):
    """Faces past the plane through `base` across the direction centre -> tip, on the side x * side > 0."""
    u = np.array(tip, float) - np.array(centre, float)
    u /= np.linalg.norm(u)
    return ((c - np.array(base, float)) @ u > 0) & (np.sign(c[:, 0]) == side)


def label_bear(c):
    # Up +y, face +z. The neck at y = 0.42; ears, arms and legs past planes across their roots.
    names = ['body', 'head', 'ear_left', 'ear_right', 'arm_left', 'arm_right', 'leg_left', 'leg_right']
    lab = np.zeros(len(c), int)
    lab[c[:, 1] > 0.42] = 1
    for side, ear, arm, leg in ((1, 2, 4, 6), (-1, 3, 5, 7)):
        lab[(lab == 1) & beyond(c, (side * 0.30, 0.74, 0), (0, 0.6, 0.03), (side * 0.45, 0.86, 0), side)] = ear
        lab[(lab == 0) & (c[:, 1] > -0.1) & beyond(c, (side * 0.36, 0.2, 0), (0, 0.1, 0), (side * 0.67, 0.3, 0.05), side)] = arm
        lab[(lab == 0) & beyond(c, (side * 0.30, -0.50, 0.05), (0, -0.25, -0.05), (side * 0.62, -0.66, 0.2), side)] = leg
    how = 'the neck cut level, each ear, arm and leg cut off by a plane across its root'
    return names, lab, how


def label_quadruped(c, head_x, tail_x, leg_y, leg_z, leg_split, gap):
    # Up +y, head towards +x: the head past a plane across the neck, the tail
    # behind the rump, the legs below the belly, away from the udder.
    names = ['body', 'head', 'tail', 'leg_front_left', 'leg_front_right', 'leg_back_left', 'leg_back_right']
    x, y, z = c[:, 0], c[:, 1], c[:, 2]
    lab = np.zeros(len(c), int)
    lab[x > head_x] = 1
    lab[x < tail_x] = 2
    leg = (lab == 0) & (y < leg_y) & (np.abs(z) > leg_z) & ((x > leg_split + gap) | (x < leg_split - gap))
    lab[leg & (x > leg_split) & (z > 0)] = 3
    lab[leg & (x > leg_split) & (z < 0)] = 4
    lab[leg & (x <= leg_split) & (z > 0)] = 5
    lab[leg & (x <= leg_split) & (z < 0)] = 6
    return names, lab


CATEGORY = {'body': 'body', 'head': 'head', 'tail': 'tail'}


def category(name):
    return CATEGORY.get(name, name.split('_')[0])


def write_labels(path, mesh, lab, names, how):
    runs = []
    for l in lab:
        if runs and runs[-1][0] == l:
            runs[-1][1] += 1
        else:
            runs.append([int(l), 1])
    with open(path, 'w') as o:
        o.write(f"# Part labels of the sample mesh {mesh}, drawn by hand: {how}\n")
        o.write("# (tests/tools/label_real_meshes.py). One line per part: id, name, category;\n")
        o.write("# then the faces in file order as runs of 'part count'.\n")
        o.write(f"plushlab-part-labels 1\nmesh {mesh}\nfaces {len(lab)}\n")
        for k, n in enumerate(names):
            o.write(f"part {k} {n} {category(n)}\n")
        o.write("runs\n")
        for l, n in runs:
            o.write(f"{l} {n}\n")


def render(v, faces, lab, out):
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk
    pts = vtk.vtkPoints()
    for p in v:
        pts.InsertNextPoint(*p)
    cells = vtk.vtkCellArray()
    for face in faces:
        cells.InsertNextCell(len(face))
        for x in face:
            cells.InsertCellPoint(x)
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    arr = numpy_to_vtk(np.array(lab, dtype=float))
    pd.GetCellData().SetScalars(arr)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(pd)
    mapper.SetScalarRange(0, max(lab))
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1600, 400)
    axes = {'x': (1, 0, 0), 'y': (0, 1, 0), 'z': (0, 0, 1), '-y': (0, -1, 0), '-z': (0, 0, -1)}
    views = (('z', 'y'), ('x', 'y'), ('-y', 'z'), ('-z', 'y'))
    centre, size = v.mean(0), np.linalg.norm(v.max(0) - v.min(0))
    for k, (look, up) in enumerate(views):
        r = vtk.vtkRenderer()
        r.SetViewport(k / 4, 0, (k + 1) / 4, 1)
        r.SetBackground(1, 1, 1)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        r.AddActor(actor)
        cam = r.GetActiveCamera()
        cam.SetFocalPoint(*centre)
        cam.SetPosition(*(centre + np.array(axes[look]) * 2 * size))
        cam.SetViewUp(*axes[up])
        r.ResetCamera()
        window.AddRenderer(r)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main():
    args = sys.argv[1:]
    show = '--render' in args
    args = [a for a in args if a != '--render']
    samples = args[0] if args else os.path.join(os.path.dirname(__file__), '..', '..', 'data', 'samples')
    out_dir = os.path.join(os.path.dirname(__file__), '..', 'data', 'labels')
    quadrupeds = {
        'cow': ((0.30, -0.47, -0.13, 0.04, -0.07, 0.1),
                'the head cut off by a plane across the neck, the tail behind the rump, each leg below the belly '
                '(the udder left to the body)'),
        'triceratops': ((3.2, -4.5, -1.3, 0.3, 0.0, 0.0),
                        'the head with its frill cut off by a plane behind the frill, the tail by a plane behind the '
                        'hips, each leg below the belly'),
    }
    for name in ('bear', 'cow', 'triceratops'):
        v, faces = read_off(os.path.join(samples, name + '.off'))
        c = np.array([v[f].mean(0) for f in faces])
        if name == 'bear':
            names, lab, how = label_bear(c)
        else:
            planes, how = quadrupeds[name]
            names, lab = label_quadruped(c, *planes)
        write_labels(os.path.join(out_dir, name + '.parts'), name + '.off', lab, names, how)
        if show:
            render(v, faces, list(lab), f'/tmp/labels_{name}.png')


if __name__ == '__main__':
    main()
