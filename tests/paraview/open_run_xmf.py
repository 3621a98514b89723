"""Opens a run's run.xmf in ParaView as a user would (pvpython; ctest:
ParaView.OpensRunXmf) and checks what the default views need: every frame
a time step, one vertex cell per particle, the particle fields as point
arrays. Renders the last frame coloured by pressure to DIR/paraview.png.

Usage: pvpython open_run_xmf.py DIR   (DIR holds run.xmf and run.h5)
"""
import os
import sys

import h5py
from paraview.simple import ColorBy, GetActiveViewOrCreate, Render, SaveScreenshot, Show, Xdmf3ReaderS, servermanager

out = os.path.abspath(sys.argv[1])
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    frames = sorted(f["frames"].keys())
    last = f["frames"][frames[-1]]
    count = last["position"].shape[0]
    fields = [k for k in last.keys() if k not in ("position", "index")]
reader = Xdmf3ReaderS(FileName=[os.path.join(out, "run.xmf")])
times = list(reader.TimestepValues)
failures = []
if len(times) != len(frames):
    failures.append(f"{len(times)} time steps for {len(frames)} frames")
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)
grid = data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data
if grid.GetNumberOfPoints() != count:
    failures.append(f"{grid.GetNumberOfPoints()} points for {count} particles")
if grid.GetNumberOfCells() != count:
    failures.append(f"{grid.GetNumberOfCells()} cells for {count} particles: the views would draw nothing")
arrays = {grid.GetPointData().GetArrayName(i) for i in range(grid.GetPointData().GetNumberOfArrays())}
missing = [k for k in fields if k not in arrays]
if missing:
    failures.append(f"point arrays missing: {missing} (have {sorted(arrays)})")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 500]
view.ViewTime = times[-1]
shown = Show(reader, view)
ColorBy(shown, ("POINTS", "pressure"))
shown.RescaleTransferFunctionToDataRange(True, False)
view.ResetCamera()
Render(view)
SaveScreenshot(os.path.join(out, "paraview.png"), view)
print(f"{len(times)} time steps, {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells, arrays {sorted(arrays)}")
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
