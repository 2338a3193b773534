"""The smoothing filter from Python: `import polysmooth`, run on the bundled sample, check the
output arrays, the convergence table and the defaults. Run by pvpython, pvbatch and
/usr/bin/python3 (see CMakeLists.txt)."""
import math
import os
import sys

import polysmooth
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sample = os.path.join(sys.argv[1], "panel_noisy.vtp")
failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


reader = vtkXMLPolyDataReader()
reader.SetFileName(sample)
reader.Update()
noisy = reader.GetOutput()
expect(noisy.GetNumberOfPoints() > 40000, "sample read")

f = polysmooth.vtkPolynomialSmoothingFilter()
# The paper's settings are the defaults.
expect(f.GetPolynomialOrder() == 3, "default order 3")
expect(f.GetErosionAngle() == 5.0, "default angle 5")
expect(f.GetNumberOfIterations() == 10, "default 10 iterations")
expect((f.GetStartWidth(), f.GetEndWidth()) == (6, 2), "default widths 6 -> 2")
expect(not f.GetBoundarySmoothing(), "boundary fixed by default")
expect(f.GetConvergenceTolerance() == 0.0, "no early stop by default")
f.SetPolynomialOrder(42)
expect(f.GetPolynomialOrder() == 6, "order is clamped to 6")
f.SetPolynomialOrder(3)

f.SetInputConnection(reader.GetOutputPort())
f.SetNumberOfIterations(4)
f.SetWidth(3)
f.Update()
out = f.GetOutput()
expect(out.GetNumberOfPoints() == noisy.GetNumberOfPoints(), "same point count")
expect(out.GetNumberOfCells() == noisy.GetNumberOfCells(), "same cells")
pd = out.GetPointData()
for name, comps in (("Displacement", 3), ("FitResidual", 1), ("NeighborhoodSize", 1),
                    ("DistanceToCharacterLine", 1)):
    a = pd.GetArray(name)
    expect(a is not None and a.GetNumberOfComponents() == comps, "array " + name)
expect(out.GetFieldData().GetArray("NumberOfUnmovedVertices") is not None, "unmoved count")

table = f.GetOutputDataObject(1)
expect(table.IsA("vtkTable"), "port 1 is a vtkTable")
columns = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
expect(columns == ["Iteration", "Width", "MeanDisplacement", "MaxDisplacement", "MeanMove",
                   "MaxMove", "UnmovedVertices"], "table columns: %s" % columns)
expect(table.GetNumberOfRows() == 4, "one row per iteration")
expect(f.GetNumberOfIterationsRun() == 4, "iterations run")

# The last row's mean displacement is the mean length of the Displacement array.
disp = pd.GetArray("Displacement")
total = sum(math.sqrt(sum(c * c for c in disp.GetTuple3(i))) for i in range(disp.GetNumberOfTuples()))
mean = table.GetColumnByName("MeanDisplacement").GetValue(3)
expect(abs(total / disp.GetNumberOfTuples() - mean) < 1e-9, "MeanDisplacement matches the array")
expect(0.0 < mean < 0.1, "mean displacement of the order of the noise (%g)" % mean)

# Early stop: a tolerance of one mean edge length stops after the first iteration.
f.SetConvergenceTolerance(1.0)
f.Update()
expect(f.GetNumberOfIterationsRun() == 1, "tolerance stops early")

print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
