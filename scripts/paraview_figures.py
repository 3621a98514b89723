"""The paper's two pictures of the drop jet, drawn in ParaView from a run.

Fig. 1: the particles of the last frame coloured by their speed (run.xmf).
Fig. 2: the time-averaged velocity (run.h5 /mean_flow) coloured by its
magnitude, with streamlines seeded on a vertical line in the plunge pool.

Usage: xvfb-run -a -s "-screen 0 1024x768x24" pvpython scripts/paraview_figures.py DIR
Writes DIR/paraview_fig1_speed.png and, for a run with a mean flow,
DIR/paraview_fig2_streamlines.png.
"""
import os
import sys

import h5py
import numpy
from paraview import simple as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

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
    """The proxy's output as one VTK data set (the Xdmf3 reader may wrap it in a multiblock)."""
    data = pv.servermanager.Fetch(proxy)
    return data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data


def figure_1(out):
    reader = pv.Xdmf3ReaderS(FileName=[os.path.join(out, "run.xmf")])
    last = reader.TimestepValues[-1] if reader.TimestepValues else 0.0
    speed = pv.Calculator(Input=reader, ResultArrayName="speed", Function="mag(velocity)")
    speed.UpdatePipeline(last)
    view = pv.CreateRenderView()
    view.ViewSize = SIZE
    view.ViewTime = last
    view.OrientationAxesVisibility = 0
    shown = pv.Show(speed, view)
    shown.PointSize = 3
    grid = fetched(speed)
    colour(shown, "speed", 0.0, numpy.percentile(vtk_to_numpy(grid.GetPointData().GetArray("speed")), 99), "speed (m/s)")
    return save(view, grid.GetBounds(), f"particles at t = {last:.2f} s, coloured by speed",
                os.path.join(out, "paraview_fig1_speed.png"))


def mean_flow_image(out):
    """The mean-flow grid as image data in the x-z plane (y = 0), cell centres as points."""
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        if "mean_flow" not in f:
            return None
        x0, z0, cell = f["mean_flow/origin_cell"][:]
        u, w = f["mean_flow/u"][:], f["mean_flow/w"][:]
    nz, nx = u.shape
    image = vtkImageData()
    image.SetDimensions(nx, 1, nz)
    image.SetOrigin(x0 + 0.5 * cell, 0.0, z0 + 0.5 * cell)
    image.SetSpacing(cell, 1.0, cell)
    wet = ~numpy.isnan(u)
    vectors = numpy.zeros((nx * nz, 3))
    vectors[:, 0] = numpy.where(wet, u, 0.0).ravel()  # x fastest, as VTK orders the points
    vectors[:, 2] = numpy.where(wet, w, 0.0).ravel()
    array = numpy_to_vtk(vectors, deep=1)
    array.SetName("mean_velocity")
    image.GetPointData().AddArray(array)
    speed = numpy_to_vtk(numpy.where(wet, numpy.hypot(u, w), numpy.nan).ravel(), deep=1)
    speed.SetName("mean_speed")
    image.GetPointData().AddArray(speed)
    image.GetPointData().SetActiveVectors("mean_velocity")
    return image, (x0, z0, cell, nx, nz), numpy.nanpercentile(numpy.hypot(u, w), 99)


def figure_2(out):
    made = mean_flow_image(out)
    if made is None:
        return None
    image, (x0, z0, cell, nx, nz), top = made
    source = pv.TrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    view = pv.CreateRenderView()
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    field = pv.Show(source, view)
    field.SetRepresentationType("Surface")
    colour(field, "mean_speed", 0.0, top, "mean speed (m/s)")
    pv.GetColorTransferFunction("mean_speed").NanOpacity = 0.0  # no water there
    # Seeds on vertical lines, bed to surface: through the corner eddy below
    # the drop (x = 0.05 m) and the plunge pool (x = 0.15 and 0.4 m).
    for x in (0.05, 0.15, 0.4):
        lines = pv.StreamTracer(Input=source, SeedType="Line")
        lines.Vectors = ["POINTS", "mean_velocity"]
        lines.SeedType.Point1 = [x, 0.0, z0 + cell]
        lines.SeedType.Point2 = [x, 0.0, z0 + (nz - 1) * cell]
        lines.SeedType.Resolution = 20
        lines.IntegrationDirection = "BOTH"
        lines.MaximumStreamlineLength = 5.0
        traced = pv.Show(lines, view)
        pv.ColorBy(traced, None)
        traced.AmbientColor = traced.DiffuseColor = [1.0, 1.0, 1.0]
        traced.LineWidth = 1.5
    return save(view, image.GetBounds(), "time-averaged velocity and streamlines",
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
