"""The paper's two pictures of the drop jet, drawn in ParaView from a run.

Fig. 1: the particles of the last frame coloured by their speed.
Fig. 2: the time-averaged velocity (the mean-flow grid) coloured by its
magnitude, with streamlines seeded on vertical lines in the plunge pool.
Both read run.xmf only, as a ParaView user does; blocks are outlined.

Usage: xvfb-run -a -s "-screen 0 1024x768x24" pvpython scripts/paraview_figures.py DIR
Writes DIR/paraview_fig1_speed.png and, for a run with a mean flow,
DIR/paraview_fig2_streamlines.png.
"""
import os
import sys

import numpy
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

SIZE = [1400, 520]


def face_xz(view, bounds):
    """Looks along +y at the x-z plane, z up (the frames' points are (x, 0, z)),
    the bounds filling the view."""
    centre = [(bounds[0] + bounds[1]) / 2, 0.0, (bounds[4] + bounds[5]) / 2]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], -10.0, centre[2]]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 1
    width, height = bounds[1] - bounds[0], bounds[5] - bounds[4]
    view.CameraParallelScale = 0.55 * max(height, width * SIZE[1] / (0.85 * SIZE[0]))


def oblique(view, bounds):
    """Looks down at a 3D scene from the front left, above it, z up, the
    bounds in view."""
    centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    size = max(bounds[2 * a + 1] - bounds[2 * a] for a in range(3))
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] - 1.5 * size, centre[1] - 2.5 * size, centre[2] + 1.5 * size]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0
    view.ResetCamera(False)


def colour(display, name, low, high, title):
    pv.ColorBy(display, ("POINTS", name))
    lut = pv.GetColorTransferFunction(name)
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(float(low), float(high))
    display.SetScalarBarVisibility(pv.GetActiveView(), True)
    bar = pv.GetScalarBar(lut, pv.GetActiveView())
    bar.Title = title
    bar.ComponentTitle = ""


def save(view, bounds, title, path):
    """Titles the view, faces the x-z plane over bounds and writes it to path."""
    pv.Show(pv.Text(Text=title), view).FontSize = 14
    face_xz(view, bounds)
    pv.SaveScreenshot(path, view, ImageResolution=SIZE)
    return path


def fetched(proxy):
    """The proxy's output as one VTK data set (a multiblock's first block)."""
    data = pv.servermanager.Fetch(proxy)
    return data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data


# What marks each grid of run.xmf: an array only it has (VTK's Xdmf3 reader
# leaves the grids' names out of the blocks it makes).
MARKS = {"particles": ("point", "pressure"), "blocks": ("cell", "fluid_force"), "mean_flow": ("point", "mean_velocity")}


def open_run(out):
    """run.xmf in ParaView's Xdmf3 reader (one block per grid), and a proxy
    for each grid present: {"particles": ..., "blocks": ..., "mean_flow": ...}."""
    reader = pv.Xdmf3ReaderT(FileName=[os.path.join(out, "run.xmf")])
    last = reader.TimestepValues[-1] if reader.TimestepValues else 0.0
    reader.UpdatePipeline(last)
    data = pv.servermanager.Fetch(reader)
    if not data.IsA("vtkCompositeDataSet"):  # the particles alone: a run with no blocks and no mean flow
        return reader, last, {"particles": reader}
    found = {}
    for index in range(data.GetNumberOfBlocks()):
        block = data.GetBlock(index)
        if block is None or block.IsA("vtkCompositeDataSet"):
            continue
        for grid, (centre, name) in MARKS.items():
            arrays = block.GetPointData() if centre == "point" else block.GetCellData()
            if arrays.GetArray(name) is not None:
                found[grid] = pv.ExtractBlock(Input=reader, Selectors=[f"/Root/Block{index}"])
    return reader, last, found


def outline_blocks(grids, view):
    """The blocks, if any, as black outlines over the particles."""
    if "blocks" in grids:
        shown = pv.Show(grids["blocks"], view)
        shown.SetRepresentationType("Wireframe")
        pv.ColorBy(shown, None)
        shown.AmbientColor = shown.DiffuseColor = [0.0, 0.0, 0.0]
        shown.LineWidth = 2.0


def figure_1(out):
    reader, last, grids = open_run(out)
    speed = pv.Calculator(Input=grids["particles"], ResultArrayName="speed", Function="mag(velocity)")
    speed.UpdatePipeline(last)
    view = pv.CreateRenderView()
    view.ViewSize = SIZE
    view.ViewTime = last
    view.OrientationAxesVisibility = 0
    shown = pv.Show(speed, view)
    shown.PointSize = 3
    grid = fetched(speed)
    colour(shown, "speed", 0.0, numpy.percentile(vtk_to_numpy(grid.GetPointData().GetArray("speed")), 99), "speed (m/s)")
    outline_blocks(grids, view)
    return save(view, grid.GetBounds(), f"particles at t = {last:.2f} s, coloured by speed",
                os.path.join(out, "paraview_fig1_speed.png"))


def figure_2(out):
    reader, last, grids = open_run(out)
    if "mean_flow" not in grids:
        return None
    source = grids["mean_flow"]
    source.UpdatePipeline(last)
    field_data = fetched(source)
    speed = vtk_to_numpy(field_data.GetPointData().GetArray("mean_speed"))
    x0, x1, _, _, z0, z1 = field_data.GetBounds()
    view = pv.CreateRenderView()
    view.ViewSize = SIZE
    view.ViewTime = last
    view.OrientationAxesVisibility = 0
    field = pv.Show(source, view)
    field.SetRepresentationType("Surface")
    colour(field, "mean_speed", 0.0, numpy.nanpercentile(speed, 99), "mean speed (m/s)")
    pv.GetColorTransferFunction("mean_speed").NanOpacity = 0.0  # no water there
    # Seeds on vertical lines, bed to surface: through the corner eddy below
    # the drop (x = 0.05 m) and the plunge pool (x = 0.15 and 0.4 m).
    for x in (0.05, 0.15, 0.4):
        lines = pv.StreamTracer(Input=source, SeedType="Line")
        lines.Vectors = ["POINTS", "mean_velocity"]
        lines.SeedType.Point1 = [x, 0.0, z0]
        lines.SeedType.Point2 = [x, 0.0, z1]
        lines.SeedType.Resolution = 20
        lines.IntegrationDirection = "BOTH"
        lines.MaximumStreamlineLength = 5.0
        traced = pv.Show(lines, view)
        pv.ColorBy(traced, None)
        traced.AmbientColor = traced.DiffuseColor = [1.0, 1.0, 1.0]
        traced.LineWidth = 1.5
    outline_blocks(grids, view)
    return save(view, field_data.GetBounds(), "time-averaged velocity and streamlines",
                os.path.join(out, "paraview_fig2_streamlines.png"))


def main(out):
    written = [figure_1(out), figure_2(out)]
    for path in written:
        if path:
            print(path)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(os.path.abspath(sys.argv[1]))
