"""The companion filters from Python, with answers known in closed form: fitted mean curvature
of a sphere, a rigid translation's displacement statistics, reflection lines on a plane."""
import math
import sys

import polysmooth
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


# Fitted mean curvature of a sphere of radius 2 with outward normals: H = 1/2, K = 1/4.
sphere = vtkSphereSource()
sphere.SetRadius(2.0)
sphere.SetThetaResolution(90)
sphere.SetPhiResolution(90)
curv = polysmooth.vtkMeshCurvatures()
curv.SetInputConnection(sphere.GetOutputPort())
curv.Update()
H = curv.GetOutput().GetPointData().GetArray("Mean_Curvature")
K = curv.GetOutput().GetPointData().GetArray("Gauss_Curvature")
expect(curv.GetOutput().GetPointData().GetScalars().GetName() == "Mean_Curvature",
       "Mean_Curvature is the active scalars")
# Away from the poles, where vtkSphereSource's fans are irregular.
pts = curv.GetOutput().GetPoints()
worstH = worstK = 0.0
for i in range(H.GetNumberOfTuples()):
    if abs(pts.GetPoint(i)[2]) < 1.6:
        worstH = max(worstH, abs(H.GetValue(i) - 0.5))
        worstK = max(worstK, abs(K.GetValue(i) - 0.25))
print("sphere R=2: max |H - 1/2| = %.3g, max |K - 1/4| = %.3g" % (worstH, worstK))
expect(worstH < 0.01 and worstK < 0.01, "fitted curvature of a sphere")

# A rigid translation: every displacement equals it.
move = vtkTransform()
move.Translate(0.3, -0.4, 1.2)
moved = vtkTransformPolyDataFilter()
moved.SetTransform(move)
moved.SetInputConnection(sphere.GetOutputPort())
disp = polysmooth.vtkVertexDisplacementFilter()
disp.SetReferenceConnection(sphere.GetOutputPort())
disp.SetDeformedConnection(moved.GetOutputPort())
disp.Update()
length = math.sqrt(0.3 ** 2 + 0.4 ** 2 + 1.2 ** 2)
for name, value in (("mean", disp.GetMeanDisplacement()), ("RMS", disp.GetRMSDisplacement()),
                    ("max", disp.GetMaxDisplacement()), ("P95", disp.GetP95Displacement())):
    expect(abs(value - length) < 1e-5, "%s displacement %.9g == %.9g" % (name, value, length))
# Float points: the translated copy is rounded to about 1e-7 of its coordinates.
expect(abs(disp.GetVolumeChangePercent()) < 1e-4,
       "a translation keeps the volume (%.3g %%)" % disp.GetVolumeChangePercent())

# Reflection lines on a plane seen along a constant direction: one constant phase.
plane = vtkPlaneSource()
plane.SetResolution(20, 20)
refl = polysmooth.vtkReflectionLinesFilter()
refl.SetInputConnection(plane.GetOutputPort())
refl.SetViewDirection(0.2, 0.1, -1.0)
refl.Update()
phase = refl.GetOutput().GetPointData().GetArray("ReflectionPhase")
lo, hi = phase.GetRange()
print("plane: phase range %.3g .. %.3g" % (lo, hi))
expect(hi - lo < 1e-9, "a plane has a constant reflection phase")
expect(refl.GetOutput().GetPointData().GetScalars().GetName() == "ReflectionStripe",
       "ReflectionStripe is the active scalars")

print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
