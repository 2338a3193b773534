"""Round trips of every format on the bundled sample: the command writes PLY, STL, OBJ, VTP and
legacy VTK (binary and text) with the points and cells preserved and the moved points written,
and reads each format as input with the same result, VTP also with appended data (VTK's and
ParaView's default, which VTK 9.2 cannot read through Debian 12's expat without
PolySmoothExpatFix)."""
import os

import numpy as np
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from polysmooth_cli_testing import (Checker, arguments, corner_points, points, polygons,
                                    read_mesh, run)

FORMATS = (".ply", ".stl", ".obj", ".vtp", ".vtk")
# One short iteration keeps the test fast; the points still move by a fair part of the noise.
QUICK = ["--preset", "paper", "--iterations", "1", "--width", "2", "--no-report", "-q"]


def same_connectivity(a, b):
    return a.GetNumberOfPolys() == b.GetNumberOfPolys() and polygons(a) == polygons(b)


def compare(check, label, mesh, reference, exact):
    """The written mesh against the reference result: counts, cells, points."""
    n, m = reference.GetNumberOfPoints(), reference.GetNumberOfPolys()
    if not check.expect(mesh.GetNumberOfPoints() == n and mesh.GetNumberOfPolys() == m,
                        "%s: %d points and %d polygons, expected %d and %d" % (
                            label, mesh.GetNumberOfPoints(), mesh.GetNumberOfPolys(), n, m)):
        return
    if label.endswith(".stl"):
        # STL stores triangles corner by corner: the points are renumbered, so compare the
        # geometry triangle by triangle.
        got, want = corner_points(mesh), corner_points(reference)
    else:
        check.expect(same_connectivity(mesh, reference), label + ": the polygons differ")
        got, want = points(mesh), points(reference)
    error = np.abs(got - want).max()
    if exact:
        check.expect(np.array_equal(got.astype(np.float32), want.astype(np.float32)),
                     "%s: points differ from the smoothed points by up to %g" % (label, error))
    else:
        # Text files hold about 6 significant digits.
        check.expect(error <= 1e-5 * np.abs(want).max(),
                     "%s: points differ from the smoothed points by up to %g" % (label, error))


def write_input(mesh, path):
    writers = {".ply": vtkPLYWriter, ".stl": vtkSTLWriter, ".obj": vtkOBJWriter,
               ".vtk": vtkPolyDataWriter}
    writer = writers[os.path.splitext(path)[1]]()
    if hasattr(writer, "SetFileTypeToBinary"):
        writer.SetFileTypeToBinary()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.Write()


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::RoundTrip")
    sample = os.path.join(args.sample_dir, "panel_noisy.vtp")
    noisy = read_mesh(sample)
    edge = noisy.GetFieldData().GetArray("MeanEdgeLength").GetValue(0)

    # The reference result, written as VTP.
    reference_path = os.path.join(args.work, "reference.vtp")
    code, out, err = run(args.polysmooth, [sample, "-o", reference_path] + QUICK, args.work)
    check.expect(code == 0, "reference run failed (%d): %s" % (code, err))
    reference = read_mesh(reference_path)
    moved = np.linalg.norm(points(reference) - points(noisy), axis=1)
    check.expect(moved.mean() > 0.2 * 0.05 * edge,
                 "the smoothed points barely moved (mean %g)" % moved.mean())
    check.expect(same_connectivity(reference, noisy), "smoothing changed the polygons")
    arrays = [reference.GetPointData().GetArrayName(i)
              for i in range(reference.GetPointData().GetNumberOfArrays())]
    check.expect("Displacement" in arrays and "DistanceToCharacterLine" in arrays,
                 "VTP output lacks the filter's and the input's point arrays: %s" % arrays)
    displacement = reference.GetPointData().GetArray("Displacement")
    check.expect(abs(np.linalg.norm(displacement.GetTuple3(0)) - moved[0]) < 1e-6 * edge,
                 "the Displacement array does not match the moved points")

    # Every output format, binary and text.
    for extension in FORMATS:
        for text in (False, True):
            if text and extension == ".obj":
                continue  # OBJ is text already
            name = "smoothed%s%s" % ("_ascii" if text else "", extension)
            path = os.path.join(args.work, name)
            code, out, err = run(args.polysmooth, [sample, "-o", path] + QUICK +
                                 (["--ascii"] if text else []), args.work)
            if check.expect(code == 0 and os.path.isfile(path),
                            "writing %s failed (%d): %s" % (name, code, err)):
                compare(check, name, read_mesh(path), reference, exact=not text)
            check.expect(not [f for f in os.listdir(args.work) if ".polysmooth-" in f],
                         "a temporary file was left behind after writing " + name)

    # Every input format: the sample converted, smoothed into VTP.
    for extension in (".ply", ".stl", ".obj", ".vtk"):
        path = os.path.join(args.work, "input" + extension)
        write_input(noisy, path)
        result_path = os.path.join(args.work, "from_input%s.vtp" % extension.replace(".", "_"))
        code, out, err = run(args.polysmooth, [path, "-o", result_path] + QUICK, args.work)
        if check.expect(code == 0, "reading %s failed (%d): %s" % (path, code, err)):
            compare(check, "input" + extension, read_mesh(result_path), reference,
                    exact=extension != ".stl")

    # VTP input with appended data, base64 (VTK's default) and raw (ParaView's Save Data), both
    # compressed; and inline binary.
    for mode in ("appended", "appended_raw", "binary"):
        path = os.path.join(args.work, "input_%s.vtp" % mode)
        writer = vtkXMLPolyDataWriter()
        if mode == "binary":
            writer.SetDataModeToBinary()
        else:
            writer.SetDataModeToAppended()
            writer.SetEncodeAppendedData(mode == "appended")
        writer.SetFileName(path)
        writer.SetInputData(noisy)
        check.expect(writer.Write() == 1, "could not write " + path)
        result_path = os.path.join(args.work, "from_input_%s.vtp" % mode)
        code, out, err = run(args.polysmooth, [path, "-o", result_path] + QUICK, args.work)
        if check.expect(code == 0, "reading %s failed (%d): %s" % (path, code, err)):
            compare(check, "input_%s.vtp" % mode, read_mesh(result_path), reference, exact=True)

    # The default output: polysmooth-output/NAME_smoothed.EXT in the current folder, not beside
    # the input (which may lie in a source tree or a read-only folder); the first line says
    # where, in full.
    inputs = os.path.join(args.work, "inputs")
    os.makedirs(inputs)
    copy = os.path.join(inputs, "copy.ply")
    write_input(noisy, copy)
    loud = [option for option in QUICK if option != "-q"]
    code, out, err = run(args.polysmooth, [copy] + loud, args.work)
    default_output = os.path.join(args.work, "polysmooth-output", "copy_smoothed.ply")
    check.expect(code == 0 and os.path.isfile(default_output),
                 "INPUT without -o did not write polysmooth-output/copy_smoothed.ply in the "
                 "current folder (%d): %s" % (code, err))
    check.expect(os.listdir(inputs) == ["copy.ply"],
                 "INPUT without -o wrote beside the input: %s" % os.listdir(inputs))
    first = out.splitlines()[0] if out else ""
    check.expect(os.path.realpath(default_output) in first or default_output in first,
                 "the first line does not name the output %s in full: %r"
                 % (default_output, first))
    # With -o, the first line names it in full too.
    code, out, err = run(args.polysmooth, [copy, "-o", "named.vtp"] + loud, args.work)
    first = out.splitlines()[0] if out else ""
    named = os.path.join(args.work, "named.vtp")
    check.expect(code == 0 and (named in first or os.path.realpath(named) in first),
                 "the first line does not name -o named.vtp as %s: %r" % (named, first))
    check.finish()


if __name__ == "__main__":
    main()
