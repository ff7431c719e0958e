"""Opens view files with ParaView's own readers, as a user's File > Open does
(simple.OpenDataFile picks the reader by extension), and prints what they hold
as JSON. Run in its own process by test_views.py: ParaView brings its own VTK.

  paraview_open.py FILE [TIME]
"""
import json
import os
import sys

from paraview import servermanager as sm
from paraview import simple as pv

path = os.path.abspath(sys.argv[1])  # ParaView's XDMF 3 reader resolves the HDF5 file against an absolute path
reader = pv.OpenDataFile(path)
if reader is None:
    print(json.dumps({"reader": None}))
    sys.exit(0)
time = float(sys.argv[2]) if len(sys.argv) > 2 else None
reader.UpdatePipeline(time) if time is not None else reader.UpdatePipeline()
info = reader.GetDataInformation()
out = {"reader": reader.GetXMLName(), "points": info.GetNumberOfPoints(), "cells": info.GetNumberOfCells(),
       "point_arrays": list(reader.PointData.keys()), "cell_arrays": list(reader.CellData.keys()),
       "times": list(getattr(reader, "TimestepValues", []) or [])}
data = sm.Fetch(reader)
if data.IsA("vtkMultiBlockDataSet"):
    it = data.NewIterator()
    it.InitTraversal()
    blocks = []
    while not it.IsDoneWithTraversal():
        b = it.GetCurrentDataObject()
        blocks.append([list(b.GetPoint(i)) for i in range(b.GetNumberOfPoints())])
        it.GoToNextItem()
    out["block_points"] = blocks
else:
    out["block_points"] = [[list(data.GetPoint(i)) for i in range(data.GetNumberOfPoints())]]
print("PARAVIEW_JSON " + json.dumps(out))
