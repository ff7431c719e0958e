#!/usr/bin/python3
"""Headless pictures of the view files (issue 17 items 2-4), with VTK's Python.

Library part (tests/views/test_views.py uses it):
  load_mode_grid(path)            a .modes.hdf (VTKHDF) as a vtkUnstructuredGrid
  xdmf_steps(path)                the steps of a run's .views.xdmf as
                                  [(time, {body: {"points": [NN,3], "cells": [...], fields...}})],
                                  read as an XDMF reader does (the XML, then the HDF5
                                  datasets it names): Debian 12's python3-vtk9 has no XDMF reader
  grid_from_arrays(points, cells) a vtkUnstructuredGrid of lines/triangles/quads
  render_png(panels, path, size)  renders side-by-side panels off screen to a PNG
  non_background_fraction(path)   the share of pixels that differ from the background

Command line (the README pictures, one command):
  xvfb-run -a tools/render_views.py --readme [--build build/release]
runs genmodes --views on the SRMS beam specs into out/views/modes, mbrun --views
on the augmented locked-joint scene (meshes/srms/scenes/augmented.yaml) into
out/views/run, and writes docs/srms_mode_augmented_vs_plain.png and
docs/srms_motion_frame.png.
"""
import argparse
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import vtkmodules.all as vtk

BACKGROUND = (1.0, 1.0, 1.0)
XDMF_POLYVERTEX, XDMF_POLYLINE, XDMF_TRIANGLE, XDMF_QUAD = 1, 2, 4, 5


def load_mode_grid(path):
    r = vtk.vtkHDFReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def mode_fields(path):
    """The displacement and rotation field names, in mode order, and the frequencies."""
    with h5py.File(path, "r") as f:
        a = f["fmbd"].attrs
        disp = str(a["displacement_fields"]).split("|")
        rot = str(a["rotation_fields"]).split("|")
        freq = f["VTKHDF/FieldData/frequency_hz"][()]
    return disp, rot, freq


def _xdmf_cells(topology):
    """Mixed XDMF topology -> list of (kind, [nodes])."""
    cells, k = [], 0
    while k < len(topology):
        t = int(topology[k])
        if t in (XDMF_POLYVERTEX, XDMF_POLYLINE):
            n = int(topology[k + 1])
            cells.append((t, [int(x) for x in topology[k + 2:k + 2 + n]]))
            k += 2 + n
        elif t == XDMF_TRIANGLE:
            cells.append((t, [int(x) for x in topology[k + 1:k + 4]]))
            k += 4
        elif t == XDMF_QUAD:
            cells.append((t, [int(x) for x in topology[k + 1:k + 5]]))
            k += 5
        else:
            raise ValueError(f"XDMF cell type {t} not handled")
    return cells


def _data_item(item, folder, files):
    name, path = item.text.strip().split(":", 1)
    if name not in files:
        files[name] = h5py.File(os.path.join(folder, name), "r")
    dims = [int(x) for x in item.get("Dimensions").split()]
    data = files[name][path][()]
    assert list(data.shape) == dims or data.size == int(np.prod(dims)), (path, data.shape, dims)
    return data.reshape(dims)


def xdmf_steps(path):
    folder = os.path.dirname(os.path.abspath(path))
    root = ET.parse(path).getroot()
    temporal = root.find("Domain/Grid")
    assert temporal.get("CollectionType") == "Temporal"
    files, steps = {}, []
    try:
        for step in temporal.findall("Grid"):
            t = float(step.find("Time").get("Value"))
            bodies = {}
            for g in step.findall("Grid"):
                topo = g.find("Topology")
                cells = _xdmf_cells(_data_item(topo.find("DataItem"), folder, files))
                assert len(cells) == int(topo.get("NumberOfElements"))
                b = {"points": _data_item(g.find("Geometry/DataItem"), folder, files), "cells": cells}
                for a in g.findall("Attribute"):
                    b[a.get("Name")] = _data_item(a.find("DataItem"), folder, files)
                bodies[g.get("Name")] = b
            steps.append((t, bodies))
    finally:
        for f in files.values():
            f.close()
    return steps


def grid_from_arrays(points, cells):
    pts = vtk.vtkPoints()
    for p in points:
        pts.InsertNextPoint(*p)
    g = vtk.vtkUnstructuredGrid()
    g.SetPoints(pts)
    types = {XDMF_POLYVERTEX: vtk.VTK_POLY_VERTEX, XDMF_POLYLINE: vtk.VTK_POLY_LINE,
             XDMF_TRIANGLE: vtk.VTK_TRIANGLE, XDMF_QUAD: vtk.VTK_QUAD}
    for kind, nodes in cells:
        ids = vtk.vtkIdList()
        for n in nodes:
            ids.InsertNextId(n)
        g.InsertNextCell(types[kind], ids)
    return g


def warped(grid, field, scale):
    """The grid moved by `scale` times the point field (ParaView's Warp By Vector)."""
    grid.GetPointData().SetActiveVectors(field)
    w = vtk.vtkWarpVector()
    w.SetInputData(grid)
    w.SetScaleFactor(scale)
    w.Update()
    return w.GetOutput()


def actor(data, radius, color):
    """Lines as tubes of `radius`, faces as surfaces."""
    geo = vtk.vtkGeometryFilter()
    geo.SetInputData(data)
    geo.Update()
    app = vtk.vtkAppendPolyData()
    poly = geo.GetOutput()
    if poly.GetNumberOfLines() > 0:
        tube = vtk.vtkTubeFilter()
        tube.SetInputData(poly)
        tube.SetRadius(radius)
        tube.SetNumberOfSides(12)
        tube.Update()
        app.AddInputData(tube.GetOutput())
    if poly.GetNumberOfPolys() > 0:
        app.AddInputData(poly)
    app.Update()
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(app.GetOutput())
    m.ScalarVisibilityOff()
    a = vtk.vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    return a


def render_png(panels, path, size=(900, 450), view_up=(0, 1, 0), direction=(0, 0, -1), columns=None):
    """panels: [(title, [actors])], drawn side by side in rows of `columns`, each camera fitted to its actors."""
    w = vtk.vtkRenderWindow()
    w.SetOffScreenRendering(1)
    w.SetSize(*size)
    n = len(panels)
    nc = columns or n
    nr = (n + nc - 1) // nc
    for k, (title, actors) in enumerate(panels):
        ren = vtk.vtkRenderer()
        r, c = divmod(k, nc)
        ren.SetViewport(c / nc, 1 - (r + 1) / nr, (c + 1) / nc, 1 - r / nr)
        ren.SetBackground(*BACKGROUND)
        for a in actors:
            ren.AddActor(a)
        text = vtk.vtkTextActor()
        text.SetInput(title)
        text.GetTextProperty().SetColor(0, 0, 0)
        text.GetTextProperty().SetFontSize(16)
        text.SetPosition(10, size[1] // nr - 30)
        ren.AddActor2D(text)
        cam = ren.GetActiveCamera()
        cam.SetFocalPoint(0, 0, 0)
        cam.SetPosition(*(-np.asarray(direction, float)))
        cam.SetViewUp(*view_up)
        ren.ResetCamera()
        cam.Zoom(1.1)
        w.AddRenderer(ren)
    w.Render()
    f = vtk.vtkWindowToImageFilter()
    f.SetInput(w)
    f.Update()
    p = vtk.vtkPNGWriter()
    p.SetFileName(path)
    p.SetInputConnection(f.GetOutputPort())
    p.Write()


def non_background_fraction(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    nx, ny, _ = img.GetDimensions()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(ny, nx, -1)[..., :3].astype(float) / 255
    return float((np.abs(a - np.asarray(BACKGROUND)).max(axis=2) > 0.05).mean())


def grid_size(grid):
    b = grid.GetBounds()
    return max(b[1] - b[0], b[3] - b[2], b[5] - b[4])


def mode_actor(path, modes, color, magnify=0.1, view_axis=2):
    """Mode modes[0] (0-based) of a .modes.hdf, or for a degenerate pair (i, j) the combination of the two
    that does not move along `view_axis` (also a mode: the pair shares its frequency), drawn with its largest
    displacement `magnify` of the size, over the undeformed mesh."""
    g = load_mode_grid(path)
    disp, _, freq = mode_fields(path)
    size = grid_size(g)
    field = lambda i: np.array([g.GetPointData().GetArray(disp[i]).GetTuple3(n) for n in range(g.GetNumberOfPoints())])
    u = field(modes[0])
    if len(modes) == 2:
        v = field(modes[1])
        ab = np.linalg.svd(np.column_stack([u[:, view_axis], v[:, view_axis]]))[2][-1]
        u = ab[0] * u + ab[1] * v
    from vtkmodules.util.numpy_support import numpy_to_vtk
    arr = numpy_to_vtk(np.ascontiguousarray(u), deep=1)
    arr.SetName("shown")
    g.GetPointData().AddArray(arr)
    scale = magnify * size / max(np.linalg.norm(u, axis=1).max(), 1e-300)
    return [actor(g, 0.004 * size, (0.7, 0.7, 0.7)), actor(warped(g, "shown", scale), 0.008 * size, color)], freq[modes[0]]


def bending_pairs(path, tol=1e-6):
    """Degenerate pairs (i, i+1) of modes that move across the axis (not torsion or axial modes)."""
    g = load_mode_grid(path)
    disp, _, freq = mode_fields(path)
    pairs, i = [], 0
    while i + 1 < len(freq):
        u = np.abs([g.GetPointData().GetArray(disp[i]).GetTuple3(n) for n in range(g.GetNumberOfPoints())]).max(axis=0)
        if abs(freq[i + 1] - freq[i]) <= tol * freq[i] and u[1:].max() > 0.5 * u.max():
            pairs.append((i, i + 1))
            i += 2
        else:
            i += 1
    return pairs


def in_plane_modes(path, axis):
    """Modes (0-based) whose largest displacement is along `axis`: those seen from the other axis."""
    g = load_mode_grid(path)
    disp, _, _ = mode_fields(path)
    out = []
    for i, name in enumerate(disp):
        u = np.abs([g.GetPointData().GetArray(name).GetTuple3(n) for n in range(g.GetNumberOfPoints())]).max(axis=0)
        if u[axis] >= u.max():
            out.append(i)
    return out


def readme_pictures(root, build):
    bin_ = os.path.join(root, build, "tools")
    modes = os.path.join(root, "out/views/modes")
    run = os.path.join(root, "out/views/run")
    for spec in ("lower_arm", "upper_arm"):
        subprocess.run([os.path.join(bin_, "genmodes"), os.path.join(root, f"meshes/srms/{spec}_beam.yaml"), "-o", modes,
                        "--views", "-q"], check=True, stdout=subprocess.DEVNULL)
    # The lower arm's first two bending modes (the tube's come in degenerate pairs: the combination seen
    # in the x-y plane is drawn), fixed at the elbow, without and with the payload's augmentation at the
    # wrist: with the payload the wrist end barely moves in the second bending mode.
    panels = []
    for k in range(2):
        for name, color in (("fixed", (0.1, 0.3, 0.8)), ("fixed-augmented", (0.8, 0.2, 0.1))):
            path = os.path.join(modes, f"lower_arm.{name}.modes.hdf")
            pair = bending_pairs(path)[k]
            actors, f = mode_actor(path, pair, color)
            panels.append((f"lower arm, {name}: modes {pair[0] + 1}-{pair[1] + 1}, {f:.3g} Hz", actors))
    docs = os.path.join(root, "docs")
    render_png(panels, os.path.join(docs, "srms_mode_augmented_vs_plain.png"), size=(1000, 500), view_up=(0, 1, 0),
               direction=(0, 0, -1), columns=2)
    subprocess.run([os.path.join(bin_, "mbrun"), os.path.join(root, "meshes/srms/scenes/augmented.yaml"), "-m", modes,
                    "-o", run, "--views", "-q"], check=True, stdout=subprocess.DEVNULL)  # run/augmented.h5, .views.xdmf
    steps = xdmf_steps(os.path.join(run, "augmented.views.xdmf"))
    t, bodies = steps[-1]
    colors = {"upper_arm": (0.1, 0.3, 0.8), "lower_arm": (0.8, 0.2, 0.1), "payload": (0.2, 0.6, 0.2)}
    undeformed, deformed = [], []
    size = max(np.ptp(np.vstack([b["points"] for b in bodies.values()]), axis=0))
    u_max = max(np.abs(b["elastic_displacement_W"]).max() for b in bodies.values() if "elastic_displacement_W" in b)
    magnify = 0.05 * size / u_max
    for name, b in bodies.items():
        pts = b["points"]
        if "elastic_displacement_W" in b:
            base = pts - b["elastic_displacement_W"]
            undeformed.append(actor(grid_from_arrays(base, b["cells"]), 0.004 * size, (0.7, 0.7, 0.7)))
            pts = base + magnify * b["elastic_displacement_W"]
        deformed.append(actor(grid_from_arrays(pts, b["cells"]), 0.008 * size, colors.get(name, (0, 0, 0))))
    t0, bodies0 = steps[0]
    initial = [actor(grid_from_arrays(b["points"], b["cells"]), 0.003 * size, (0.85, 0.85, 0.85)) for b in bodies0.values()]
    render_png([(f"SRMS, augmented modes: t = {t:.2f} s (grey: t = 0), deformation x{magnify:.3g}",
                 initial + undeformed + deformed)], os.path.join(docs, "srms_motion_frame.png"), size=(1000, 500),
               view_up=(0, 1, 0), direction=(0, 0, -1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--readme", action="store_true", help="make the README pictures")
    ap.add_argument("--build", default="build/release", help="build folder with tools/genmodes and tools/mbrun")
    args = ap.parse_args()
    if not args.readme:
        ap.print_usage()
        return 2
    readme_pictures(os.path.abspath(os.path.join(os.path.dirname(__file__), "..")), args.build)
    return 0


if __name__ == "__main__":
    sys.exit(main())
