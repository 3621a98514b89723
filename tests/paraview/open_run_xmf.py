"""Opens a run's run.xmf in ParaView as a user would (pvpython; ctest:
ParaView.OpensRunXmf) and checks what the default views need: every frame
a time step, one vertex cell per particle, the particle fields as point
arrays, the points at (x, 0, z) with z up, velocity with 3 components (for
Glyph), the ids as global ids. Renders the last frame coloured by pressure
to DIR/paraview.png.

Usage: pvpython open_run_xmf.py DIR   (DIR holds run.xmf and run.h5)
"""
import os
import sys

import h5py
import numpy
from paraview.simple import ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, Render, SaveScreenshot, Show, Xdmf3ReaderS, servermanager

out = os.path.abspath(sys.argv[1])
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    frames = sorted(f["frames"].keys())
    last = f["frames"][frames[-1]]
    count = last["position"].shape[0]
    position = last["position"][:]
    pressure = last["pressure"][:]
    fields = [k for k in last.keys() if k not in ("position", "index") and not k.endswith("_xyz")]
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
ids = grid.GetPointData().GetGlobalIds()
if ids is None or ids.GetName() != "id":
    failures.append("the particles' ids are not the global ids")
else:
    arrays.add("id")
missing = [k for k in fields if k not in arrays]
if missing:
    failures.append(f"point arrays missing: {missing} (have {sorted(arrays)})")
velocity = grid.GetPointData().GetArray("velocity")
if velocity is None or velocity.GetNumberOfComponents() != 3:
    failures.append("velocity is not a 3-component vector")
points = [grid.GetPoint(i) for i in range(0, count, max(1, count // 50))]
expected = [(position[i][0], 0.0, position[i][-1]) for i in range(0, count, max(1, count // 50))]
if any(max(abs(a - b) for a, b in zip(p, q)) > 1e-6 for p, q in zip(points, expected)):  # single precision
    failures.append(f"points are not (x, 0, z): {points[:2]} against {expected[:2]}")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 500]
view.ViewTime = times[-1]
shown = Show(reader, view)
ColorBy(shown, ("POINTS", "pressure"))
# The colour range from percentiles: one spike on a wall would set it otherwise.
low, high = numpy.percentile(pressure, [1, 99])
GetColorTransferFunction("pressure").RescaleTransferFunction(float(low), float(max(high, low + 1.0)))
# The particles lie in the x-z plane: look along +y with z up (ParaView's
# "-Y" camera button does the same in the GUI).
bounds = grid.GetBounds()
centre = [(bounds[0] + bounds[1]) / 2, 0.0, (bounds[4] + bounds[5]) / 2]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0], -10.0, centre[2]]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
Render(view)
SaveScreenshot(os.path.join(out, "paraview.png"), view)
print(f"{len(times)} time steps, {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells, arrays {sorted(arrays)}")
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
