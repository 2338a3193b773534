"""The documentation's images of the sample, made from Data/ by the build:

- docs/images/sample.png, the README's before/after image: Data/panel_noisy.vtp beside the same
  panel smoothed with the Auto preset, mean curvature |H| (top, vtkMeshCurvatures ONE_RING,
  the paper's noise-sensitive estimate, one logarithmic scale) and reflection lines (bottom,
  vtkReflectionLinesFilter);
- docs/images/report-*.png, the images of the `polysmooth` command's report on the sample
  (docs/command.md).

From the repository root, after a build (pvpython or pvbatch work as well as /usr/bin/python3):

    PYTHONPATH=build/lib/python3/dist-packages \
        xvfb-run -a /usr/bin/python3 docs/make-images.py [BUILD]

BUILD defaults to build/. The PNGs get a palette of 64 colours when PIL is there (a third of
the size, no visible difference).
"""
import math
import os
import subprocess
import sys
import tempfile

import polysmooth
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's implementation)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLE = os.path.join(HERE, "..", "Data", "panel_noisy.vtp")
BUILD = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "build"))
IMAGES = os.path.join(HERE, "images")
VIEW = (0.25, 0.45, -1.0)  # into the scene: the panel lies in the xy plane, seen from above


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def absolute_mean_curvature(mesh):
    curvatures = polysmooth.vtkMeshCurvatures()
    curvatures.SetMethodToOneRing()
    curvatures.SetInputData(mesh)
    curvatures.Update()
    result = curvatures.GetOutput()
    mean = result.GetPointData().GetArray("Mean_Curvature")
    absolute = vtkDoubleArray()
    absolute.SetName("Absolute_Mean_Curvature")
    for p in range(mean.GetNumberOfTuples()):
        absolute.InsertNextValue(abs(mean.GetValue(p)))
    result.GetPointData().AddArray(absolute)
    return result


def reflection_lines(mesh, stripes):
    reflection = polysmooth.vtkReflectionLinesFilter()
    reflection.SetViewDirection(*VIEW)
    reflection.SetLightDirection(1.0, 0.0, 0.0)
    reflection.SetStripeCount(stripes)
    reflection.SetInputData(mesh)
    reflection.Update()
    return reflection.GetOutput()


def cool_to_warm(low, high):
    ctf = vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, 0.231, 0.299, 0.754)
    ctf.AddRGBPoint(1.0, 0.706, 0.016, 0.150)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    for i in range(256):
        lut.SetTableValue(i, *ctf.GetColor(i / 255.0), 1.0)
    lut.SetScaleToLog10()
    lut.SetTableRange(low, high)
    lut.SetNanColor(0.55, 0.55, 0.55, 1.0)
    return lut


def automatic_stripes(smoothed):
    """About a dozen stripes across the smoothed panel, as the command's report chooses them."""
    phase = reflection_lines(smoothed, 360).GetPointData().GetArray("ReflectionPhase")
    values = sorted(phase.GetValue(p) for p in range(phase.GetNumberOfTuples()))
    spread = values[int(0.98 * (len(values) - 1))] - values[int(0.02 * (len(values) - 1))]
    return max(2, min(1000, 2 * round(6.0 * 360.0 / spread))) if spread > 0 else 36


def stripe_table(stripes):
    """Black and white bands of ReflectionPhase, crisp within the triangles."""
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(2 * stripes)
    for i in range(2 * stripes):
        grey = 0.95 if i % 2 == 0 else 0.08
        lut.SetTableValue(i, grey, grey, grey, 1.0)
    lut.SetTableRange(-0.5 * stripes, 0.5 * stripes)
    return lut


def add_view(window, viewport, mesh, array, lut, title):
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(1.0, 1.0, 1.0)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(array)
    mapper.SetLookupTable(lut)
    mapper.SetUseLookupTableScalarRange(True)
    mapper.InterpolateScalarsBeforeMappingOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    text = vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0.0, 0.0, 0.0)
    text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    text.SetPosition(0.02, 0.92)
    renderer.AddViewProp(text)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    renderer.ResetCamera()
    focal = camera.GetFocalPoint()
    length = math.sqrt(sum(v * v for v in VIEW))
    camera.SetPosition(*(focal[k] - 1000.0 * VIEW[k] / length for k in range(3)))
    camera.SetViewUp(0.0, 1.0, 0.0)
    renderer.ResetCamera()
    camera.SetParallelScale(0.7 * camera.GetParallelScale())
    window.AddRenderer(renderer)
    return renderer


def sample_image():
    noisy = read(SAMPLE)
    smooth = polysmooth.vtkPolynomialSmoothingFilter()
    smooth.SetPresetToAuto()  # the command's default
    smooth.SetInputData(noisy)
    smooth.Update()
    smoothed = smooth.GetOutput()

    curvature = [absolute_mean_curvature(mesh) for mesh in (noisy, smoothed)]
    high = curvature[0].GetPointData().GetArray("Absolute_Mean_Curvature").GetRange()[1]
    curvature_lut = cool_to_warm(high / 1000.0, high)
    stripes = automatic_stripes(smoothed)
    stripe_lut = stripe_table(stripes)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(True)
    window.SetSize(960, 720)
    for column, (mesh, reflection, name) in enumerate(
            ((curvature[0], reflection_lines(noisy, stripes), "input (Data/panel_noisy.vtp)"),
             (curvature[1], reflection_lines(smoothed, stripes), "smoothed (Auto preset)"))):
        x0, x1 = 0.5 * column, 0.5 * (column + 1)
        add_view(window, (x0, 0.5, x1, 1.0), mesh, "Absolute_Mean_Curvature", curvature_lut,
                 "|H|, " + name)
        add_view(window, (x0, 0.0, x1, 0.5), reflection, "ReflectionPhase", stripe_lut,
                 "reflection lines, " + name)
    window.Render()

    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    capture.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(IMAGES, "sample.png"))
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
    shrink(writer.GetFileName())


def shrink(path):
    try:
        from PIL import Image
        Image.open(path).convert("RGB").quantize(64).save(path, optimize=True)
    except ImportError:
        pass
    print("wrote", path, "(%d bytes)" % os.path.getsize(path))


def report_images():
    """The command's report on the sample, at a size that suits a page."""
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([os.path.join(BUILD, "bin", "polysmooth"), "-o",
                        os.path.join(work, "panel_smoothed.vtp"), "--report", work,
                        "--image-size", "640x480", "--quiet"], check=True)
        for name in ("shaded", "curvature", "reflection", "displacement", "convergence"):
            target = os.path.join(IMAGES, "report-%s.png" % name)
            os.replace(os.path.join(work, name + ".png"), target)
            shrink(target)


if __name__ == "__main__":
    os.makedirs(IMAGES, exist_ok=True)
    sample_image()
    report_images()
