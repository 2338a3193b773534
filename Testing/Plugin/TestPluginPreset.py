"""The Preset property of the Polynomial Smoothing proxy does what SetPreset does in C++.

ParaView pushes a proxy's modified properties on Apply, the knobs the preset governs with it; the
filter's SetPreset moves only the knobs that still hold the old preset's value, so the result
must not depend on what reaches the filter first. On a strongly noisy synthetic panel:
  - Preset Robust alone gives the points of vtkPolynomialSmoothingFilter::SetPresetToRobust() to
    the bit, and the filter holds the robust values of the ten knobs the presets set;
  - Preset Robust with Polynomial Order 4 set in the same Apply keeps the order 4 and takes the
    robust values of the others;
  - then Preset Paper alone returns those nine to the paper's values, the order 4 stays, and the
    points are the C++ filter's with the same settings.
"""
import polysmooth  # wraps the plugin's classes for GetClientSideObject()
from vtkmodules.util.numpy_support import vtk_to_numpy

from plugin_testing import Checker, load_plugin, parse_arguments

args = parse_arguments()
load_plugin(args.plugin)
from paraview.simple import PolynomialSmoothing, SyntheticPanel  # noqa: E402 (the plugin's)

check = Checker("TestPluginPreset")

source = SyntheticPanel()
source.Resolution = [60, 45]
source.NoiseLevel = 0.3
source.UpdatePipeline()
noisy = source.GetClientSideObject().GetOutput()

# The ten knobs the presets set, as (getter, paper value, robust value).
KNOBS = [
    ("GetPolynomialOrder", 3, 2),
    ("GetNumberOfIterations", 10, 20),
    ("GetEndWidth", 2, 3),
    ("GetAlignmentPasses", 0, 10),
    ("GetAlignAlongMedianNormal", 1, 0),
    ("GetNormalFiltering", 0, 1),
    ("GetFaceBasedErosion", 0, 1),
    ("GetConnectedErosion", 0, 1),
    ("GetMultiSurfaceUpdate", 0, 1),
    ("GetPreserveVolume", 0, 1),
]


def reference(configure):
    """Points of the C++ filter on the same input, configured by configure(filter)."""
    f = polysmooth.vtkPolynomialSmoothingFilter()
    f.SetInputData(noisy)
    configure(f)
    f.Update()
    return vtk_to_numpy(f.GetOutput().GetPoints().GetData()).copy()


def expect_knobs(obj, column, what, overrides=None):
    overrides = overrides or {}
    for getter, paper, robust in KNOBS:
        expected = overrides.get(getter, (paper, robust)[column])
        value = getattr(obj, getter)()
        check.expect(value == expected, f"{what}: {getter}() is {value}, expected {expected}")


def expect_points(proxy, expected, what):
    points = vtk_to_numpy(proxy.GetClientSideObject().GetOutput().GetPoints().GetData())
    check.expect(points.shape == expected.shape and (points == expected).all(),
                 f"{what}: points differ from the C++ filter's "
                 f"(largest difference {abs(points - expected).max() if points.shape == expected.shape else 'n/a'})")


# 1. Preset Robust alone.
smooth = PolynomialSmoothing(Input=source)
smooth.Preset = "Robust"
smooth.UpdatePipeline()
obj = smooth.GetClientSideObject()
check.expect(obj.GetPreset() == 1, "Preset Robust reaches the filter")
expect_knobs(obj, 1, "Preset Robust")
check.expect(obj.GetNumberOfIterationsRun() == 20, "20 iterations run")
robust = reference(lambda f: f.SetPresetToRobust())
expect_points(smooth, robust, "Preset Robust")
paper = reference(lambda f: None)
check.expect(abs(robust - paper).max() > 1e-3, "the presets give different results here")

# 2. Preset Robust and an explicit order in the same Apply.
explicit = PolynomialSmoothing(Input=source)
explicit.Preset = "Robust"
explicit.PolynomialOrder = 4
explicit.UpdatePipeline()
obj = explicit.GetClientSideObject()
expect_knobs(obj, 1, "Preset Robust with order 4", {"GetPolynomialOrder": 4})
expect_points(explicit, reference(lambda f: (f.SetPresetToRobust(), f.SetPolynomialOrder(4))),
              "Preset Robust with order 4")

# 3. Back to Paper: only the preset changes in this Apply.
explicit.Preset = "Paper"
explicit.UpdatePipeline()
expect_knobs(obj, 0, "back to Preset Paper", {"GetPolynomialOrder": 4})
expect_points(explicit, reference(lambda f: f.SetPolynomialOrder(4)), "back to Preset Paper")

check.exit()
