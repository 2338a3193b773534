"""The command's output equals vtkPolynomialSmoothingFilter's output called directly with the
same parameters (points compared exactly), its printed convergence table equals the filter's,
and the options reach the filter: thread count, Gauss-Seidel, tolerance, precision."""
import os
import re

import numpy as np
import polysmooth
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from polysmooth_cli_testing import Checker, arguments, points, read_mesh, run


def make_panel(path):
    """A small noisy panel (61 x 46 grid) with a character line, double precision."""
    source = polysmooth.vtkSyntheticPanelSource()
    source.SetResolution(61, 46)
    source.SetNoiseLevel(0.05)
    source.SetSeed(7)
    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()
    writer.SetFileName(path)
    writer.SetInputConnection(source.GetOutputPort())
    writer.Write()
    return read_mesh(path)


def smooth_directly(mesh, order, start, end, angle, iterations, boundary, tolerance,
                    gauss_seidel, precision, preset=0):
    smoother = polysmooth.vtkPolynomialSmoothingFilter()
    smoother.SetInputData(mesh)
    smoother.SetPreset(preset)
    smoother.SetPolynomialOrder(order)
    smoother.SetStartWidth(start)
    smoother.SetEndWidth(end)
    smoother.SetErosionAngle(angle)
    smoother.SetNumberOfIterations(iterations)
    smoother.SetBoundarySmoothing(boundary)
    smoother.SetConvergenceTolerance(tolerance)
    smoother.SetUpdateScheme(1 if gauss_seidel else 0)
    smoother.SetOutputPointsPrecision(precision)
    smoother.Update()
    return smoother


def printed_table(stdout):
    """The rows of numbers the command printed under the 'Iteration ...' header."""
    lines = stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.split()[:1] == ["Iteration"])
    header = lines[start].split()
    rows = []
    for line in lines[start + 1:]:
        fields = line.split()
        if len(fields) != len(header) or not re.match(r"^[0-9]", fields[0]):
            break
        rows.append([float(v) for v in fields])
    return header, np.array(rows)


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::MatchesFilter")
    panel_path = os.path.join(args.work, "panel.vtp")
    panel = make_panel(panel_path)

    # (command-line options, the same for the filter: order, start, end, angle, iterations,
    #  boundary, tolerance, Gauss-Seidel, precision[, preset]); the robust preset's order 2,
    #  width 6:3 and 20 iterations apply unless given, wherever on the line; Auto is the
    #  default, and takes --strength and --boundary)
    configurations = [
        ([], (3, 6, 2, 5.0, 10, False, 0.0, False, 2, 2)),
        (["--preset", "paper"], (3, 6, 2, 5.0, 10, False, 0.0, False, 2, 0)),
        (["--preset", "paper", "--order", "2", "--width", "4:1", "--angle", "12", "--iterations", "5",
          "--boundary", "smooth", "--precision", "single"],
         (2, 4, 1, 12.0, 5, True, 0.0, False, 0)),
        (["--preset", "paper", "--order", "4", "--width", "3", "--angle", "180", "--iterations", "3",
          "--gauss-seidel", "--precision", "double"],
         (4, 3, 3, 180.0, 3, False, 0.0, True, 1)),
        (["--preset", "paper", "--iterations", "40", "--width", "3", "--tolerance", "0.1",
          "--threads", "1"],
         (3, 3, 3, 5.0, 40, False, 0.1, False, 2)),
        (["--preset", "robust", "--iterations", "3"], (2, 6, 3, 5.0, 3, False, 0.0, False, 2, 1)),
        (["--order", "3", "--width", "4", "--preset", "robust", "--iterations", "2"],
         (3, 4, 4, 5.0, 2, False, 0.0, False, 2, 1)),
    ]
    for number, (options, parameters) in enumerate(configurations):
        label = " ".join(options) or "(defaults)"
        output = os.path.join(args.work, "cli_%d.vtp" % number)
        code, out, err = run(args.polysmooth, [panel_path, "-o", output] + options, args.work)
        if not check.expect(code == 0, "`%s` failed (%d): %s" % (label, code, err)):
            continue
        smoother = smooth_directly(panel, *parameters)
        expected = smoother.GetOutput()
        got = read_mesh(output)
        same = got.GetNumberOfPoints() == expected.GetNumberOfPoints() and np.array_equal(
            points(got), points(expected))
        check.expect(same, "`%s`: points differ from the filter's by up to %g" % (
            label, np.abs(points(got) - points(expected)).max()))
        check.expect(got.GetPoints().GetDataType() == expected.GetPoints().GetDataType(),
                     "`%s`: point type %d, the filter gives %d" % (
                         label, got.GetPoints().GetDataType(), expected.GetPoints().GetDataType()))
        check.expect(not np.array_equal(points(got), points(panel)), "`%s`: nothing moved" % label)

        # The table printed is the filter's convergence table.
        table = smoother.GetConvergenceTable()
        header, rows = printed_table(out)
        names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
        check.expect(header == names, "`%s`: printed columns %s, table %s" % (label, header, names))
        want = np.array([[table.GetValue(r, c).ToDouble() for c in range(len(names))]
                         for r in range(table.GetNumberOfRows())])
        check.expect(rows.shape == want.shape and np.allclose(rows, want, rtol=1e-5, atol=0),
                     "`%s`: printed table\n%s\ndiffers from the filter's\n%s" % (label, rows, want))
        iterations_run = smoother.GetNumberOfIterationsRun()
        summary = [line for line in out.splitlines() if " iterations in " in line]
        check.expect(len(summary) == 1 and summary[0].startswith(
            "polysmooth: %d iterations in" % iterations_run) and
            ("%d of %d vertices unmoved" % (smoother.GetNumberOfUnmovedVertices(),
                                            panel.GetNumberOfPoints())) in summary[0],
            "`%s`: summary %r does not report %d iterations and the unmoved vertices" % (
                label, summary, iterations_run))
        if parameters[6] > 0:
            check.expect(0 < iterations_run < parameters[4],
                         "`%s`: the tolerance did not stop early (%d iterations)" % (
                             label, iterations_run))

    # Under auto, given or the default, a knob that Auto chooses itself is refused, naming it;
    # so is --strength under the paper and robust presets.
    for preset in (["--preset", "auto"], []):
        for knob in (["--order", "2"], ["--width", "3"], ["--angle", "10"], ["--iterations", "4"],
                     ["--tolerance", "0.1"], ["--gauss-seidel"]):
            output = os.path.join(args.work, "refused.vtp")
            code, out, err = run(args.polysmooth, [panel_path, "-o", output] + preset + knob,
                                 args.work)
            check.expect(code == 2 and knob[0] in err and "auto preset" in err and
                         "--preset paper" in err and not os.path.exists(output),
                         "`%s`: exit %d, %r" % (" ".join(preset + knob), code, err))
    for preset in ("paper", "robust"):
        output = os.path.join(args.work, "refused.vtp")
        code, out, err = run(args.polysmooth, [panel_path, "-o", output, "--preset", preset,
                                               "--strength", "0.5"], args.work)
        check.expect(code == 2 and "--strength" in err and not os.path.exists(output),
                     "`--preset %s --strength 0.5`: exit %d, %r" % (preset, code, err))

    # Auto's own options reach the filter: --strength and --boundary fixed.
    output = os.path.join(args.work, "auto_options.vtp")
    code, out, err = run(args.polysmooth, [panel_path, "-o", output, "--strength", "0.5",
                                           "--boundary", "fixed", "--no-report"], args.work)
    if check.expect(code == 0, "`--strength 0.5 --boundary fixed` failed (%d): %s" % (code, err)):
        reference = polysmooth.vtkPolynomialSmoothingFilter()
        reference.SetInputData(read_mesh(panel_path))
        reference.SetPresetToAuto()
        reference.SetAutoStrength(0.5)
        reference.AutoBoundarySmoothingOff()
        reference.Update()
        check.expect(np.array_equal(points(read_mesh(output)), points(reference.GetOutput())),
                     "`--strength 0.5 --boundary fixed`: not the filter's points")
        check.expect("strength 0.5" in out and "border fixed" in out,
                     "the command does not say Auto's strength and border: %s" % out)

    # Results do not depend on the thread count, and --quiet prints nothing.
    one = os.path.join(args.work, "one_thread.vtp")
    code, out, err = run(args.polysmooth, [panel_path, "-o", one, "--threads", "1", "-q"],
                         args.work)
    check.expect(code == 0 and out == "", "--threads 1 -q failed or printed: %r %r" % (out, err))
    check.expect(np.array_equal(points(read_mesh(one)),
                                points(read_mesh(os.path.join(args.work, "cli_0.vtp")))),
                 "one thread and all threads give different points")
    check.finish()


if __name__ == "__main__":
    main()
