"""Image regression from paraview.simple: the sample smoothed by the plugin's Polynomial Smoothing,
through Reflection Lines, shown as ParaView shows it by default (coloured by the active
ReflectionStripe array, no colour choice made here), seen from above; SaveScreenshot, then a
comparison with Baseline/TestPluginScreenshot.png through vtkTesting. A failing run leaves its
screenshot and the difference image in --temp (the build tree's Testing/Temporary) as
TestPluginScreenshot-<interpreter>/TestPluginScreenshot.png and .../TestPluginScreenshot.diff.png.
"""
import os

from vtkmodules.vtkTestingRendering import vtkTesting

from plugin_testing import Checker, load_plugin, parse_arguments

args = parse_arguments()
load_plugin(args.plugin)
from paraview.simple import (CreateView, PolynomialSmoothing, ReflectionLines,  # noqa: E402
                             Render, SaveScreenshot, Show, XMLPolyDataReader,
                             _DisableFirstRenderCameraReset)

check = Checker("TestPluginScreenshot")
SIZE = [500, 380]
THRESHOLD = 0.5  # a visible dot scores about 0.14; 9 iterations instead of 10 score 2.6

noisy = XMLPolyDataReader(FileName=[args.data + "/panel_noisy.vtp"])
smooth = PolynomialSmoothing(Input=noisy, Preset="Paper")  # the baseline's smoothing
stripes = ReflectionLines(Input=smooth, StripeCount=36)

_DisableFirstRenderCameraReset()  # the camera below is the one compared
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
display = Show(stripes, view)
check.expect(list(display.ColorArrayName) == ["POINTS", "ReflectionStripe"],
             "shown coloured by ReflectionStripe: %s" % display.ColorArrayName)
display.SetScalarBarVisibility(view, False)
# After Show, which resets the camera of an empty view.
view.CameraParallelProjection = 1
view.CameraFocalPoint = [200.0, 150.0, 0.0]
view.CameraPosition = [200.0, 150.0, 1000.0]  # along (0, 0, -1), the filter's ViewDirection
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = 160.0
Render(view)

# One folder per interpreter, as pvpython and pvbatch may run at the same time; on a mismatch
# vtkTesting leaves TestPluginScreenshot.png and TestPluginScreenshot.diff.png there.
output = os.path.join(args.temp, "TestPluginScreenshot-" + (args.label or "python"))
os.makedirs(output, exist_ok=True)
screenshot = os.path.join(output, "TestPluginScreenshot.png")
check.expect(SaveScreenshot(screenshot, view, ImageResolution=SIZE), "screenshot saved")

testing = vtkTesting()
for option in ("-V", os.path.join(args.baseline, "TestPluginScreenshot.png"), "-T", output):
    testing.AddArgument(option)
result = testing.RegressionTest(screenshot, THRESHOLD)
check.expect(result == vtkTesting.PASSED,
             "screenshot %s must match the baseline (threshold %g)" % (screenshot, THRESHOLD))
check.exit()
