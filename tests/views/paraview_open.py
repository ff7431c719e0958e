"""Opens a view file with ParaView's own readers, as a user's File > Open does
(simple.OpenDataFile picks the reader by extension) or with a named reader, and
prints what it holds as JSON: reader, counts, array names, time steps, and per
block (ParaView's order) the points and every point array at TIME; with --png,
renders that frame off screen (white background, red lines and faces) to PNG, or, with --blank, the same view with nothing shown
(so that a test's blank-picture check is seen to fail on it).
Run in its own process by test_views.py: ParaView brings its own VTK.

  paraview_open.py FILE [--reader XDMFReader|Xdmf3ReaderS|...] [--time T] [--png OUT [--blank]]
"""
import argparse
import json
import os

from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--reader")
ap.add_argument("--time", type=float)
ap.add_argument("--png")
ap.add_argument("--blank", action="store_true")
args = ap.parse_args()

path = os.path.abspath(args.file)  # ParaView's XDMF 3 reader resolves the HDF5 file against an absolute path
if args.reader:  # the legacy XDMF (2) reader takes a list of files
    make = getattr(pv, args.reader)
    reader = make(FileNames=[path]) if args.reader == "XDMFReader" else make(FileName=path)
else:
    reader = pv.OpenDataFile(path)
if reader is None:
    print("PARAVIEW_JSON " + json.dumps({"reader": None}))
    raise SystemExit(0)
reader.UpdatePipeline(args.time) if args.time is not None else reader.UpdatePipeline()
info = reader.GetDataInformation()
out = {"reader": reader.GetXMLName(), "points": info.GetNumberOfPoints(), "cells": info.GetNumberOfCells(),
       "point_arrays": list(reader.PointData.keys()), "cell_arrays": list(reader.CellData.keys()),
       "times": list(getattr(reader, "TimestepValues", []) or [])}
data = sm.Fetch(reader)
leaves = []
if data.IsA("vtkCompositeDataSet"):
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        leaves.append(it.GetCurrentDataObject())
        it.GoToNextItem()
else:
    leaves.append(data)
out["blocks"] = []
for b in leaves:
    pd = b.GetPointData()
    out["blocks"].append({"points": vtk_to_numpy(b.GetPoints().GetData()).tolist(),
                          "point_data": {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)).tolist()
                                         for i in range(pd.GetNumberOfArrays())}})
out["block_points"] = [b["points"] for b in out["blocks"]]
if args.png:
    view = pv.CreateView("RenderView")
    view.ViewSize = [300, 200]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    shown = pv.Show(reader, view)
    shown.SetRepresentationType("Surface")
    shown.LineWidth = 4
    shown.DiffuseColor = shown.AmbientColor = [0.8, 0.2, 0.1]  # solid: ParaView's default is white
    view.ResetCamera()
    if args.blank:
        pv.Hide(reader, view)
    if args.time is not None:
        view.ViewTime = args.time
    pv.Render(view)
    pv.SaveScreenshot(os.path.abspath(args.png), view, ImageResolution=[300, 200])
print("PARAVIEW_JSON " + json.dumps(out))
