"""What the command says: the first line names the input and the output in full (the default
output in polysmooth-output/ of the current folder), each warning comes once although the Auto
preset runs a second filter on the same input (its sharp branch checks the mesh again), and the
Auto preset's choices are printed in one line, the filter's own (GetAutoChoices()): the noise,
the branch kept, the kernel, the strength, the border, and the widths of the convergence table."""
import os
import re

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from polysmooth_cli_testing import Checker, arguments, run

UNUSED = 540  # points used by no polygon


def noisy_plate(path):
    """A noisy 60 x 40 plate with a crease, and UNUSED points that no polygon uses."""
    plane = vtkPlaneSource()
    plane.SetOrigin(0, 0, 0)
    plane.SetPoint1(60, 0, 0)
    plane.SetPoint2(0, 40, 0)
    plane.SetResolution(60, 40)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(plane.GetOutputPort())
    triangles.Update()
    mesh = triangles.GetOutput()
    mesh.GetPointData().Initialize()  # the plane's normals and texture coordinates
    xyz = np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())])
    random = np.random.default_rng(7)
    xyz[:, 2] = 0.3 * np.abs(xyz[:, 0] - 30.0) + 0.05 * random.standard_normal(len(xyz))
    extra = np.column_stack([np.linspace(0, 60, UNUSED), np.full(UNUSED, -5.0),
                             np.zeros(UNUSED)])
    mesh.GetPoints().SetData(numpy_to_vtk(np.vstack([xyz, extra]), deep=True))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    check = writer.Write()
    return check == 1


def table_widths(stdout):
    """The Width column of the convergence table printed on stdout."""
    lines = stdout.splitlines()
    for i, line in enumerate(lines):
        names = line.split()
        if names[:2] == ["Iteration", "Width"]:
            widths = []
            for row in lines[i + 1:]:
                values = row.split()
                if len(values) != len(names) or not values[0].isdigit():
                    break
                widths.append(int(values[1]))
            return widths
    return []


def main():
    args = arguments()
    check = Checker("TestMessages")
    plate = os.path.join(args.work, "inputs", "plate.vtp")
    os.makedirs(os.path.dirname(plate))
    check.expect(noisy_plate(plate), "could not write " + plate)

    # Auto, the default preset, without -o.
    code, out, err = run(args.polysmooth, [plate, "--no-report"], args.work)
    check.expect(code == 0, "the Auto run failed (%d): %s" % (code, err))
    output = os.path.join(args.work, "polysmooth-output", "plate_smoothed.vtp")
    check.expect(os.path.isfile(output), "no default output " + output)
    lines = out.splitlines()
    first = lines[0] if lines else ""
    check.expect(first.startswith("polysmooth: ") and plate in first and
                 (output in first or os.path.realpath(output) in first),
                 "the first line does not name the input and the output in full: %r" % first)

    unused = "%d points are used by no polygon" % UNUSED
    check.expect(err.count(unused) == 1, "the warning %r came %d times, not once: %s"
                 % (unused, err.count(unused), err))
    warnings = [line for line in err.splitlines() if line.startswith("polysmooth: warning:")]
    check.expect(len(warnings) == len(set(warnings)), "a warning came twice: %s" % warnings)

    choice = [line for line in lines if line.startswith("auto: noise ")]
    if check.expect(len(choice) == 1, "no line 'auto: noise ...' with the choice: %s" % out):
        widths = table_widths(out)
        check.expect(widths, "no convergence table with a Width column: %s" % out)
        for part in ("branch kept", "kernel", "strength 1;", "border smoothed"):
            check.expect(part in choice[0], "the choice does not say %r: %r" % (part, choice[0]))
        match = re.search(r"; (\d+) iterations at widths ([0-9x, ]+)", choice[0])
        if check.expect(match, "the choice names no iterations and widths: %r" % choice[0]):
            check.expect(int(match.group(1)) == len(widths),
                         "the choice says %s iterations, the table has %d rows"
                         % (match.group(1), len(widths)))
            expanded = []
            for part in match.group(2).strip(" ,").split(", "):
                width, _, count = part.partition(" x")
                expanded += [int(width)] * (int(count) if count else 1)
            check.expect(expanded == widths, "the choice's widths %s are not the table's %s"
                         % (expanded, widths))

    # Another preset has no Auto choice to print; the paper preset runs one filter, so its
    # warning comes once too.
    code, out, err = run(args.polysmooth, [plate, "-o", "paper.vtp", "--preset", "paper",
                                           "--iterations", "2", "--no-report"], args.work)
    check.expect(code == 0, "the paper run failed (%d): %s" % (code, err))
    check.expect(not any(line.startswith("auto: ") for line in out.splitlines()),
                 "the paper preset printed an Auto choice: %s" % out)
    check.expect(err.count(unused) == 1, "paper: the warning came %d times" % err.count(unused))
    check.finish()


if __name__ == "__main__":
    main()
