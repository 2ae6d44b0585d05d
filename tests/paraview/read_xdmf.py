"""ParaView reads the XDMF moorfarm writes beside a result file: run with pvpython.

    pvpython --force-offscreen-rendering tests/paraview/read_xdmf.py OUT.xdmf OUT.h5 PICTURE.png

With ParaView's own "XDMF Reader": the time steps are the records'; at three of them every
block's points and cell/point fields are what the result file holds there (h5py, to the bit:
the reader copies the values it is pointed at); then one picture of the last record, the lines
coloured by tension, is rendered offscreen.
"""
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import ColorBy, GetActiveViewOrCreate, GetDisplayProperties, Render, ResetCamera, SaveScreenshot, Show, XDMFReader
from vtk.util.numpy_support import vtk_to_numpy

xdmf, h5, png = sys.argv[1:4]
reader = XDMFReader(FileNames=[xdmf])
reader.UpdatePipelineInformation()
with h5py.File(h5, "r") as f:
    times = f["/time"][()]
    assert list(reader.TimestepValues) == list(times), (len(reader.TimestepValues), len(times))
    expected = {}  # block name -> (points dataset, slice of its columns, cell field, point field)
    if "/lines/node_position" in f:
        expected["lines"] = ("/lines/node_position", slice(0, 3), "/lines/segment_tension" if "/lines/segment_tension" in f else None, None)
    if "/points/position" in f:
        expected["points"] = ("/points/position", slice(0, 3), None, "/points/force")
    if "/bodies/pose" in f:
        expected["bodies"] = ("/bodies/pose", slice(0, 3), None, None)
    if "/rods/ends" in f:
        expected["rods"] = ("/rods/ends", slice(0, 6), None, None)
    checked = 0
    for k in (0, len(times) // 2, len(times) - 1):
        reader.UpdatePipeline(times[k])
        data = servermanager.Fetch(reader)
        it = data.NewIterator()
        it.InitTraversal()
        blocks = {}
        while not it.IsDoneWithTraversal():
            name = it.GetCurrentMetaData().Get(data.NAME()).split("[")[0]  # "lines[60]" at a later step
            blocks[name] = it.GetCurrentDataObject()
            it.GoToNextItem()
        assert set(blocks) == set(expected), (sorted(blocks), sorted(expected))
        for name, (pos, cols, cell, point) in expected.items():
            b = blocks[name]
            got = vtk_to_numpy(b.GetPoints().GetData())
            want = f[pos][k][:, cols].reshape(-1, 3)
            assert np.array_equal(got, want, equal_nan=True), (name, k)  # NaN: a point that does not exist yet (a failure's new end)
            if cell:
                assert np.array_equal(vtk_to_numpy(b.GetCellData().GetArray("tension")), f[cell][k], equal_nan=True), (name, k)
            if point:
                assert np.array_equal(vtk_to_numpy(b.GetPointData().GetArray("force")), f[point][k], equal_nan=True), (name, k)
            checked += 1
    if "lines" in expected:
        segs = f["/lines/segment_nodes"].shape[0]
        assert blocks["lines"].GetNumberOfCells() == segs, (blocks["lines"].GetNumberOfCells(), segs)

print(f"paraview: {len(times)} time steps, {checked} blocks x records equal to the result file", flush=True)

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 500]
view.ViewTime = times[-1]
Show(reader, view)
display = GetDisplayProperties(reader, view)
if "lines" in expected and expected["lines"][2]:
    ColorBy(display, ("CELLS", "tension"))
    display.LookupTable.RescaleTransferFunction(0.0, float(np.nanmax(h5py.File(h5, "r")["/lines/segment_tension"][-1])))
    display.SetScalarBarVisibility(view, True)
display.LineWidth = 3.0
display.PointSize = 8.0
view.CameraPosition = [0.3, -1.0, 0.35]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)
view.GetActiveCamera().Dolly(1.7)  # the farm fills the picture: its extent is long and flat
Render(view)
SaveScreenshot(png, view, ImageResolution=[1200, 500])
print(f"paraview: rendered the last record, wrote {png}")
