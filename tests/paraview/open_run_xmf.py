"""Opens a run's run.xmf in ParaView as a user would (pvpython; ctest:
ParaView.OpensRunXmf) and checks what the default views need: every frame
a time step, one vertex cell per particle, the particle fields as point
arrays, the points at (x, 0, z) with z up, velocity with 3 components (for
Glyph; a 3D run's points at (x, y, z)), the ids as global ids; the blocks as one quadrilateral each where
their series puts them, with the fluid force on them; the mean-flow grid
with its velocity. Renders the last frame coloured by pressure, blocks
outlined, to DIR/paraview.png (a 3D run seen from above, at an angle).

Usage: pvpython open_run_xmf.py DIR   (DIR holds run.xmf and run.h5)
"""
import os
import sys

import h5py
import numpy
from paraview import simple as pv

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from paraview_figures import face_xz, fetched, oblique, open_run, outline_blocks  # noqa: E402

out = os.path.abspath(sys.argv[1])
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    frames = sorted(f["frames"].keys())
    last = f["frames"][frames[-1]]
    count = last["position"].shape[0]
    position = last["position"][:]
    pressure = last["pressure"][:]
    fields = [k for k in last.keys() if k not in ("position", "index") and not k.endswith("_xyz")]
    series = [f["blocks"][b]["series"][:] for b in sorted(f["blocks"].keys(), key=int)] if "blocks" in f else []
    mean = {k: f["mean_flow"][k][:] for k in ("u", "w", "origin_cell")} if "mean_flow" in f else None
reader, t_last, grids = open_run(out)
times = list(reader.TimestepValues)
failures = []
if len(times) != len(frames):
    failures.append(f"{len(times)} time steps for {len(frames)} frames")
grid = fetched(grids["particles"]) if "particles" in grids else None
if grid is None:
    sys.exit("FAILED: no particle grid in run.xmf")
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
every = max(1, count // 50)
points = [grid.GetPoint(i) for i in range(0, count, every)]
three = position.shape[1] == 3  # a 3D run's points are its positions; a 2D run's are (x, 0, z)
expected = [tuple(position[i]) if three else (position[i][0], 0.0, position[i][-1]) for i in range(0, count, every)]
if any(max(abs(a - b) for a, b in zip(p, q)) > 1e-6 for p, q in zip(points, expected)):  # single precision
    failures.append(f"points are not {'(x, y, z)' if three else '(x, 0, z)'}: {points[:2]} against {expected[:2]}")
summary = [f"{len(times)} time steps, {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells"]

# The blocks at the last time: a quadrilateral each (3D: a hexahedron),
# centred on the series' centre, with the series' fluid force (single precision).
if series:
    blocks = fetched(grids["blocks"]) if "blocks" in grids else None
    if blocks is None or blocks.GetNumberOfCells() != len(series):
        failures.append(f"{0 if blocks is None else blocks.GetNumberOfCells()} block cells for {len(series)} blocks")
    else:
        force = blocks.GetCellData().GetArray("fluid_force")
        for b, s in enumerate(series):
            cell = blocks.GetCell(b)
            corners = numpy.array([blocks.GetPoint(cell.GetPointId(k)) for k in range(cell.GetNumberOfPoints())])
            row = s[-1]
            # 2D: t, x, z, angle, u, w, omega, fx, fz, ...; 3D: t, x, y, z, quaternion, u, v, w, omega (3), fx, fy, fz, ...
            centre = row[1:4] if three else [row[1], 0.0, row[2]]
            load = row[14:17] if three else [row[7], 0.0, row[8]]
            if cell.GetNumberOfPoints() != (8 if three else 4) or numpy.abs(corners.mean(axis=0) - centre).max() > 1e-5:
                failures.append(f"block {b}: outline centred at {corners.mean(axis=0)}, series says {centre}")
            if numpy.abs(numpy.array(force.GetTuple3(b)) - load).max() > 1e-4 * (1 + numpy.abs(load).sum()):
                failures.append(f"block {b}: fluid_force {force.GetTuple3(b)}, series says {load}")
        summary.append(f"{blocks.GetNumberOfCells()} block outlines")
# The mean-flow grid: every cell's centre a point, (u, 0, w) where wet.
if mean is not None:
    field = fetched(grids["mean_flow"]) if "mean_flow" in grids else None
    nz, nx = mean["u"].shape
    if field is None or field.GetNumberOfPoints() != nx * nz:
        failures.append(f"mean-flow grid: {0 if field is None else field.GetNumberOfPoints()} points for {nx} x {nz} cells")
    else:
        v = numpy.array([field.GetPointData().GetArray("mean_velocity").GetTuple3(k) for k in range(nx * nz)])
        wet = ~numpy.isnan(mean["u"].ravel())
        x0, z0, cell = mean["origin_cell"]
        first = numpy.array(field.GetPoint(0))
        if numpy.abs(first - [x0 + 0.5 * cell, 0.0, z0 + 0.5 * cell]).max() > 1e-6:
            failures.append(f"mean-flow grid starts at {first}, not at the first cell's centre")
        if not wet.any() or numpy.abs(v[wet, 0] - mean["u"].ravel()[wet]).max() > 1e-6 or \
                numpy.abs(v[wet, 2] - mean["w"].ravel()[wet]).max() > 1e-6:
            failures.append("mean_velocity is not (u, 0, w) of run.h5's mean flow")
        summary.append(f"mean-flow grid {nx} x {nz}")

view = pv.GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 500]
view.ViewTime = t_last
shown = pv.Show(grids["particles"], view)
pv.ColorBy(shown, ("POINTS", "pressure"))
# The colour range from percentiles: one spike on a wall would set it otherwise.
low, high = numpy.percentile(pressure, [1, 99])
pv.GetColorTransferFunction("pressure").RescaleTransferFunction(float(low), float(max(high, low + 1.0)))
outline_blocks(grids, view)
if three:
    oblique(view, grid.GetBounds())
else:
    face_xz(view, grid.GetBounds())
pv.Render(view)
pv.SaveScreenshot(os.path.join(out, "paraview.png"), view)
print(", ".join(summary) + f"; arrays {sorted(arrays)}")
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
