"""Every clamped setter of the project's classes, found through the wrapping (a Set<X> with
Get<X>MinValue and Get<X>MaxValue), is still wrapped and refuses NaN when its value is a float:
the value stays and one warning names the setter. Values out of range are still clamped. Run by
pvpython, pvbatch and /usr/bin/python3 (see CMakeLists.txt)."""
import math
import sys

import polysmooth
from vtkmodules.vtkCommonCore import vtkCommand

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


CLASSES = ["vtkPolynomialSmoothingFilter", "vtkMeshCurvatures", "vtkReflectionLinesFilter",
           "vtkVertexDisplacementFilter", "vtkSyntheticPanelSource"]
# The clamped double setters of the headers: each must be found below.
EXPECTED = {
    "vtkPolynomialSmoothingFilter": {
        "ErosionAngle", "ConvergenceTolerance", "NormalFilteringSpatialSigma",
        "NormalFilteringRangeSigma", "ClusterAngle", "MaximumSurfaceMove", "MaximumErosionAngle",
        "AlignmentRangeSigma", "ResidualTolerance", "AutoStrength"},
    "vtkMeshCurvatures": {"ErosionAngle"},
    "vtkReflectionLinesFilter": {"FitErosionAngle"},
    "vtkVertexDisplacementFilter": set(),
    "vtkSyntheticPanelSource": {"CharacterLineAngle", "NoiseLevel"},
}

checked = 0
for class_name in CLASSES:
    cls = getattr(polysmooth, class_name)
    names = dir(cls)
    clamped = sorted(n[3:-8] for n in names
                     if n.startswith("Get") and n.endswith("MinValue")
                     and "Get%sMaxValue" % n[3:-8] in names and "Set%s" % n[3:-8] in names)
    floats = set()
    for name in clamped:
        obj = cls()
        messages = []
        obj.AddObserver(vtkCommand.WarningEvent,
                        lambda caller, event, messages=messages: messages.append(event))
        value = getattr(obj, "Get" + name)()
        if not isinstance(value, float):
            continue
        floats.add(name)
        low = getattr(obj, "Get%sMinValue" % name)()
        high = getattr(obj, "Get%sMaxValue" % name)()
        mtime = obj.GetMTime()
        getattr(obj, "Set" + name)(float("nan"))
        after = getattr(obj, "Get" + name)()
        expect(after == value, "%s.Set%s(nan): the value must stay %r, got %r"
               % (class_name, name, value, after))
        expect(len(messages) == 1, "%s.Set%s(nan): one warning expected, got %d"
               % (class_name, name, len(messages)))
        expect(obj.GetMTime() == mtime, "%s.Set%s(nan): must not be Modified()"
               % (class_name, name))
        # Clamping still works, infinities included.
        getattr(obj, "Set" + name)(high + 1.0)
        expect(getattr(obj, "Get" + name)() == high, "%s.Set%s: clamped to the maximum"
               % (class_name, name))
        getattr(obj, "Set" + name)(-math.inf)
        expect(getattr(obj, "Get" + name)() == low, "%s.Set%s(-inf): clamped to the minimum"
               % (class_name, name))
        getattr(obj, "Set" + name)(math.inf)
        expect(getattr(obj, "Get" + name)() == high, "%s.Set%s(inf): clamped to the maximum"
               % (class_name, name))
        expect(len(messages) == 1, "%s.Set%s: no warning for values that are numbers"
               % (class_name, name))
        checked += 1
    missing = EXPECTED[class_name] - floats
    expect(not missing, "%s: clamped double setters missing from the wrapping: %s"
           % (class_name, sorted(missing)))

# The warning names the setter.
from vtkmodules.vtkCommonCore import vtkStringOutputWindow, vtkOutputWindow  # noqa: E402

window = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(window)
f = polysmooth.vtkPolynomialSmoothingFilter()
f.SetClusterAngle(float("nan"))
vtkOutputWindow.SetInstance(previous)
text = window.GetOutput()
expect("SetClusterAngle" in text and "NaN" in text, "the warning names the setter: %r" % text)

print("%d clamped float setters checked" % checked)
expect(checked == sum(len(v) for v in EXPECTED.values()), "every expected setter checked")
sys.exit(1 if failures else 0)
