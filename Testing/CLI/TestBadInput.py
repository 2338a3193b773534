"""Every bad input and bad option of the command: a non-zero exit, a message that names the
problem, and nothing written (no output mesh, no report, no temporary file, the input
untouched)."""
import hashlib
import os

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_TETRA, VTK_TRIANGLE, vtkCellArray, vtkPolyData,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from polysmooth_cli_testing import Checker, arguments, read_mesh, run


def make_inputs(folder, sample):
    """The bad files, and a good copy of the sample."""
    def write(name, content):
        with open(os.path.join(folder, name), "w") as stream:
            stream.write(content)

    write("empty.ply", "")
    write("empty.vtp", "")
    write("garbage.ply", "this is not a mesh\n")
    write("garbage.vtp", "this is not a mesh\n")
    write("garbage.stl", "this is not a mesh\n")
    write("garbage.vtk", "this is not a mesh\n")
    write("mesh.xyz", "0 0 0\n")
    os.makedirs(os.path.join(folder, "folder.ply"))
    os.mkfifo(os.path.join(folder, "fifo.ply"))  # never opened: it would block

    corners = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)):
        corners.InsertNextPoint(p)
    tetrahedra = vtkUnstructuredGrid()
    tetrahedra.SetPoints(corners)
    tetrahedra.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    tetrahedra.InsertNextCell(VTK_TETRA, 4, [1, 2, 3, 4])
    writer = vtkUnstructuredGridWriter()
    writer.SetFileName(os.path.join(folder, "tetrahedra.vtk"))
    writer.SetInputData(tetrahedra)
    writer.Write()

    lines = vtkPolyData()
    lines.SetPoints(corners)
    cells = vtkCellArray()
    cells.InsertNextCell(2, [0, 1])
    cells.InsertNextCell(2, [1, 2])
    lines.SetLines(cells)
    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToAscii()
    writer.SetFileName(os.path.join(folder, "lines.vtp"))
    writer.SetInputData(lines)
    writer.Write()

    cloud = vtkPolyData()
    cloud.SetPoints(corners)
    writer = vtkPLYWriter()
    writer.SetFileName(os.path.join(folder, "cloud.ply"))
    writer.SetInputData(cloud)
    writer.Write()

    with open(sample, "rb") as source, open(os.path.join(folder, "panel.vtp"), "wb") as copy:
        copy.write(source.read())


def snapshot(folder):
    """Every file below folder with its digest."""
    files = {}
    for root, dirs, names in os.walk(folder):
        for name in dirs + names:
            path = os.path.join(root, name)
            if os.path.isfile(path):
                with open(path, "rb") as stream:
                    files[path] = hashlib.sha1(stream.read()).hexdigest()
            else:
                files[path] = "folder"
    return files


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::BadInput")
    inputs = os.path.join(args.work, "inputs")
    cwd = os.path.join(args.work, "cwd")  # the commands run here: it must stay empty
    os.makedirs(inputs)
    os.makedirs(cwd)
    make_inputs(inputs, os.path.join(args.sample_dir, "panel_noisy.vtp"))
    f = lambda name: os.path.join(inputs, name)  # noqa: E731
    panel = f("panel.vtp")

    # (arguments, expected exit code, text the message must contain[, environment])
    cases = [
        # Files.
        ([f("mesh.xyz")], 1, "unknown extension"),
        ([panel, "-o", "out.xyz"], 1, "unknown extension"),
        ([f("missing.ply")], 1, "does not exist"),
        ([f("folder.ply")], 1, "is a directory"),
        ([f("empty.ply")], 1, "is empty"),
        ([f("empty.vtp")], 1, "is empty"),
        ([f("garbage.ply")], 1, "cannot read"),
        ([f("garbage.vtp")], 1, "cannot read"),
        ([f("garbage.stl")], 1, "cannot read"),
        ([f("garbage.vtk")], 1, "cannot read"),
        ([f("tetrahedra.vtk")], 1, "not a surface"),
        ([f("lines.vtp")], 1, "not a surface"),
        ([f("cloud.ply")], 1, "not a surface"),
        ([panel, "-o", panel], 1, "is the input"),
        ([panel, "-o", os.path.join(inputs, "..", "inputs", "panel.vtp")], 1, "is the input"),
        ([panel, "-o", "no/such/folder/out.vtp"], 1, "does not exist"),
        ([panel, "-o", inputs], 1, "folder"),
        ([f("fifo.ply")], 1, "not a regular file"),
        ([panel, "-o", f("fifo.ply")], 1, "not a regular file"),
        ([panel, "--reference", f("lines.vtp"), "--report", "report"], 1, "not a surface"),
        ([panel, f("cloud.ply")], 2, "more than one INPUT"),
        ([panel, "--report", "report"], 1, "needs an X display", {"DISPLAY": ""}),
        ([], 1, "needs an X display", {"DISPLAY": ""}),
        # Options.
        ([panel, "--preset", "fast"], 2, "--preset"),
        ([panel, "--preset", "paper", "--order", "7"], 2, "--order"),
        ([panel, "--preset", "paper", "--order", "three"], 2, "--order"),
        ([panel, "--preset", "paper", "--order"], 2, "needs a value"),
        ([panel, "--preset", "paper", "--width", "0"], 2, "--width"),
        ([panel, "--preset", "paper", "--width", "6:"], 2, "--width"),
        ([panel, "--preset", "paper", "--width", "2:33"], 2, "--width"),
        ([panel, "--preset", "paper", "--width", "6:2:1"], 2, "--width"),
        ([panel, "--preset", "paper", "--angle", "-1"], 2, "--angle"),
        ([panel, "--preset", "paper", "--angle", "181"], 2, "--angle"),
        ([panel, "--preset", "paper", "--angle", "nan"], 2, "--angle"),
        ([panel, "--preset", "paper", "--iterations", "-1"], 2, "--iterations"),
        ([panel, "--preset", "paper", "--iterations", "2.5"], 2, "--iterations"),
        ([panel, "--boundary", "free"], 2, "--boundary"),
        ([panel, "--preset", "paper", "--tolerance", "1.5"], 2, "bad value"),
        ([panel, "--strength", "3"], 2, "bad value"),
        ([panel, "--strength", "0.1"], 2, "bad value"),
        ([panel, "--precision", "half"], 2, "--precision"),
        ([panel, "--threads", "0"], 2, "--threads"),
        ([panel, "--image-size", "800"], 2, "--image-size"),
        ([panel, "--image-size", "10x10"], 2, "--image-size"),
        ([panel, "--view", "0,0,0"], 2, "--view"),
        ([panel, "--view", "1,2"], 2, "--view"),
        ([panel, "--curvature", "gaussian"], 2, "--curvature"),
        ([panel, "--stripes", "7"], 2, "--stripes"),
        ([panel, "--quiet=yes"], 2, "takes no value"),
        ([panel, "--report", "r", "--no-report"], 2, "contradict"),
        ([panel, "--smoothness", "3"], 2, "unknown option"),
    ]
    before = snapshot(args.work)
    for case in cases:
        arguments_, expected_code, expected_text = case[:3]
        label = " ".join(os.path.relpath(a, args.work) if a.startswith(args.work) else a
                         for a in arguments_)
        code, out, err = run(args.polysmooth, arguments_, cwd, case[3] if len(case) > 3 else None)
        check.expect(code == expected_code,
                     "`%s` exited with %d, expected %d" % (label, code, expected_code))
        check.expect(expected_text in err and "polysmooth: error:" in err,
                     "`%s`: the message does not say '%s': %r" % (label, expected_text, err))
        check.expect(len(err.strip().splitlines()) == 1,
                     "`%s`: expected a one-line message, got %r" % (label, err))
        check.expect(out == "", "`%s` printed on stdout: %r" % (label, out))
        after = snapshot(args.work)
        check.expect(after == before, "`%s` changed files: %s" % (
            label, sorted(set(after.items()) ^ set(before.items()))))
        before = after

    # The input is replaced only when asked.
    code, out, err = run(args.polysmooth, [panel, "-o", panel, "--overwrite-input", "-q",
                                           "--preset", "paper", "--iterations", "1", "--width", "2"], cwd)
    check.expect(code == 0, "--overwrite-input failed (%d): %s" % (code, err))
    check.expect(snapshot(inputs)[panel] != before[panel], "--overwrite-input left the input as it was")
    check.expect(read_mesh(panel).GetNumberOfPoints() == 50052, "the overwritten input is unreadable")
    check.finish()


if __name__ == "__main__":
    main()
