"""All four filters of the plugin in one paraview.simple pipeline on the bundled sample.

Data/panel_noisy.vtp is Data/panel_clean.vtp plus Gaussian noise along the clean normals with a
standard deviation sigma = 0.05 mean edge lengths, so measured against the clean twin its
displacements have RMS sigma and mean sigma sqrt(2 / pi). The smoothed panel must come closer to
the clean one, in position (Vertex Displacement), in mean curvature (Mesh Curvatures) and in the
regularity of its reflection lines (Reflection Lines); the convergence table, the information
properties and the field data must agree with each other; curvature and reflection outputs must
colour by their arrays when shown.
"""
import math

import numpy
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

from plugin_testing import Checker, is_nan, load_plugin, parse_arguments

args = parse_arguments()
load_plugin(args.plugin)
from paraview.simple import (GetActiveViewOrCreate, MeshCurvatures,  # noqa: E402 (the plugin's)
                             PolynomialSmoothing, ReflectionLines, Show, VertexDisplacement,
                             XMLPolyDataReader)

check = Checker("TestPluginPipeline")

noisy = XMLPolyDataReader(FileName=[args.data + "/panel_noisy.vtp"])
clean = XMLPolyDataReader(FileName=[args.data + "/panel_clean.vtp"])
smooth = PolynomialSmoothing(Input=noisy)
check.expect(smooth.Preset == "Auto", "the proxy's default preset is Auto")
smooth.Preset = "Paper"  # the checks below count the paper's ten iterations
smooth.UpdatePipeline()


def info(proxy, name):
    proxy.UpdatePropertyInformation()
    return proxy.GetPropertyValue(name)


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    return None if array is None else vtk_to_numpy(array)


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    return None if array is None else array.GetTuple1(0)


# Smoothing: ten iterations, one table row each, widths stepping from 6 to 2.
check.expect(info(smooth, "NumberOfIterationsRun") == 10, "ten iterations run")
table = servermanager.Fetch(smooth, idx=1)
check.expect(table.IsA("vtkTable") and table.GetNumberOfRows() == 10,
             "the Convergence port gives a table of ten rows")
widths = [int(table.GetColumnByName("Width").GetTuple1(k)) for k in range(10)]
check.expect(widths == [6, 6, 5, 5, 4, 4, 3, 3, 2, 2], "widths 6 -> 2: %s" % widths)
smoothed = servermanager.Fetch(smooth)
sigma = 0.05 * field_value(servermanager.Fetch(clean), "MeanEdgeLength")
unmoved = info(smooth, "NumberOfUnmovedVertices")
check.expect(unmoved == field_value(smoothed, "NumberOfUnmovedVertices"),
             "NumberOfUnmovedVertices: information property %s and field data" % unmoved)

# Vertex Displacement of the smoothing itself: agrees with the table's last row.
moved = VertexDisplacement(Reference=noisy, Deformed=smooth)
moved.UpdatePipeline()
last = table.GetNumberOfRows() - 1
for name in ("MeanDisplacement", "MaxDisplacement"):
    value = info(moved, name)
    check.near(value, table.GetColumnByName(name).GetTuple1(last), 1e-4,
               name + " of Vertex Displacement against the convergence table")
check.expect(info(moved, "NumberOfMeasuredPoints") == 50052, "every point measured")
check.expect(is_nan(info(moved, "VolumeChangePercent")), "no volume change for an open panel")
check.info("smoothing moved the vertices by %.4g on average, %.4g at most (sigma %.4g)"
           % (info(moved, "MeanDisplacement"), info(moved, "MaxDisplacement"), sigma))

# Against the truth: the noise itself, then what the smoothing left.
noise = VertexDisplacement(Reference=clean, Deformed=noisy)
left = VertexDisplacement(Reference=clean, Deformed=smooth)
noise.UpdatePipeline()
left.UpdatePipeline()
check.near(info(noise, "RMSDisplacement"), sigma, 0.01 * sigma, "RMS of the noise is sigma")
check.near(info(noise, "MeanDisplacement"), sigma * math.sqrt(2.0 / math.pi), 0.01 * sigma,
           "mean of the noise is sigma sqrt(2/pi)")
normal = point_array(servermanager.Fetch(noise), "NormalDisplacement")
check.near(math.sqrt(numpy.mean(normal ** 2)), sigma, 0.01 * sigma,
           "the noise is along the clean normals")
before, after = info(noise, "RMSDisplacement"), info(left, "RMSDisplacement")
check.info("RMS distance to the clean panel: %.4g -> %.4g" % (before, after))
check.expect(after < 0.75 * before, "smoothing brings the panel closer to its clean twin")

# Mesh Curvatures: away from the character line the clean panel is gently curved; the noise
# scatters the mean curvature, and the smoothing must remove most of the scatter.
curvatures = {}
for label, source in (("clean", clean), ("noisy", noisy), ("smoothed", smooth)):
    proxy = MeshCurvatures(Input=source)
    proxy.UpdatePipeline()
    check.expect(info(proxy, "NumberOfUndefinedVertices") == 0, label + ": no undefined curvature")
    curvatures[label] = servermanager.Fetch(proxy)
    if label == "smoothed":
        shown = Show(proxy, GetActiveViewOrCreate("RenderView"))
        check.expect(list(shown.ColorArrayName) == ["POINTS", "Mean_Curvature"],
                     "Mesh Curvatures shows coloured by Mean_Curvature: %s" % shown.ColorArrayName)
distance = point_array(curvatures["clean"], "DistanceToCharacterLine")
inside = (numpy.abs(distance) > 10.0) & (point_array(curvatures["clean"], "BoundaryVertex") == 0)
truth = point_array(curvatures["clean"], "Mean_Curvature")[inside]
check.expect(truth.min() > -0.0005 and truth.max() < 0.001,
             "clean panel: mean curvature within (-0.0005, 0.001) /mm away from the line, got "
             "[%.3g, %.3g]" % (truth.min(), truth.max()))
error = {label: numpy.median(numpy.abs(point_array(curvatures[label], "Mean_Curvature")[inside] -
                                       truth)) for label in ("noisy", "smoothed")}
check.info("median mean-curvature error: noisy %.4g, smoothed %.4g /mm"
           % (error["noisy"], error["smoothed"]))
check.expect(error["smoothed"] < 0.4 * error["noisy"],
             "smoothing removes most of the curvature noise")

# Reflection Lines: on a smooth surface the stripes are long bands, so few triangles straddle a
# stripe edge; noise breaks the bands up.
triangles = vtk_to_numpy(curvatures["clean"].GetPolys().GetConnectivityArray()).reshape(-1, 3)
straddling = {}
for label, source in (("clean", clean), ("noisy", noisy), ("smoothed", smooth)):
    proxy = ReflectionLines(Input=source)
    proxy.UpdatePipeline()
    check.expect(info(proxy, "NumberOfUndefinedPoints") == 0, label + ": every point has a stripe")
    data = servermanager.Fetch(proxy)
    stripe = point_array(data, "ReflectionStripe")
    phase = point_array(data, "ReflectionPhase")
    check.expect(set(numpy.unique(stripe)) == {0.0, 1.0}, label + ": stripes are 0 or 1")
    check.expect(phase.min() > -18.0 and phase.max() <= 18.0,
                 label + ": phase within (-StripeCount/2, StripeCount/2]")
    straddling[label] = numpy.mean(stripe[triangles].min(axis=1) != stripe[triangles].max(axis=1))
    if label == "smoothed":
        shown = Show(proxy, GetActiveViewOrCreate("RenderView"))
        check.expect(list(shown.ColorArrayName) == ["POINTS", "ReflectionStripe"],
                     "Reflection Lines shows coloured by ReflectionStripe: %s"
                     % shown.ColorArrayName)
check.info("triangles straddling a stripe edge: clean %.3f, noisy %.3f, smoothed %.3f"
           % (straddling["clean"], straddling["noisy"], straddling["smoothed"]))
check.expect(straddling["clean"] < straddling["smoothed"] < 0.5 * straddling["noisy"],
             "smoothed stripes lie between the clean and the noisy ones, closer to the clean")
check.exit()
