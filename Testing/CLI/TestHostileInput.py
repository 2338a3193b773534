"""The command on every file of the hostile-input corpus (make_hostile_corpus.py): each is either
refused (exit 1, one line on stderr that names the file, printable, and nothing written) or
accepted (exit 0 and a valid output: re-read, point ids in range, 3 or more per polygon), as the
corpus expects, within 30 s; a refusal's message holds the entry's "reason" where it has one. A
crash (death by a signal, exit 134 or 139, or the command's crash status 3) or a hang fails the
test. A table of the outcomes by class ends the output."""
import collections
import os
import subprocess
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_hostile_corpus  # noqa: E402
from polysmooth_cli_testing import Checker, arguments, without_sanitizer_warnings  # noqa: E402

QUICK = ["--preset", "paper", "--iterations", "1", "--width", "2", "--no-report", "-q"]


def valid_output(path):
    """None if the VTP at path is a valid surface, else what is wrong with it."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    points = mesh.GetNumberOfPoints()
    if points == 0 or mesh.GetNumberOfPolys() == 0:
        return "%d points and %d polygons" % (points, mesh.GetNumberOfPolys())
    xyz = vtk_to_numpy(mesh.GetPoints().GetData())
    if not np.all(np.isfinite(xyz)):
        return "points that are not finite"
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    ids = vtk_to_numpy(polys.GetConnectivityArray())
    if len(ids) and (ids.min() < 0 or ids.max() >= points):
        return "point ids from %d to %d with %d points" % (ids.min(), ids.max(), points)
    if np.any(np.diff(offsets) < 3):
        return "a polygon of fewer than 3 points"
    return None


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::HostileInput")
    corpus = os.path.join(args.work, "corpus")
    outputs = os.path.join(args.work, "outputs")
    os.makedirs(outputs)
    entries = make_hostile_corpus.make(corpus)
    outcomes = collections.OrderedDict()
    for entry in entries:
        name = entry["file"]
        path = os.path.join(corpus, name)
        output = os.path.join(outputs, name + ".vtp")
        start = time.time()
        try:
            completed = subprocess.run([args.polysmooth, path, "-o", output] + QUICK, cwd=args.work,
                                       capture_output=True, timeout=120)
            code = completed.returncode
            err = without_sanitizer_warnings(completed.stderr.decode("latin-1"))
        except subprocess.TimeoutExpired:
            code, err = None, ""
        seconds = time.time() - start
        check.expect(seconds < 30, "%s: the command took %.0f s" % (name, seconds))
        row = outcomes.setdefault(entry["class"], collections.Counter())
        written = os.listdir(outputs)
        if code is None:
            check.expect(False, "%s: the command hung (no exit within 120 s)" % name)
            row["hung"] += 1
        elif code < 0 or code in (3, 134, 139):
            check.expect(False, "%s: the command crashed (exit %d): %s" % (name, code, err[-300:]))
            row["crashed"] += 1
        elif code == 1:
            row["refused"] += 1
            lines = err.strip().splitlines()
            check.expect(entry["expect"] == "refuse", "%s: refused, expected to be accepted: %s"
                         % (name, err.strip()))
            check.expect(len(lines) == 1 and lines[0].startswith("polysmooth: error: "),
                         "%s: expected one error line, got %r" % (name, err))
            check.expect(name in err, "%s: the message does not name the file: %r" % (name, err))
            if "reason" in entry:
                check.expect(entry["reason"] in err, "%s: the message does not say %r: %r"
                             % (name, entry["reason"], err))
            check.expect(all(32 <= ord(c) < 127 for c in err.strip()),
                         "%s: the message holds unprintable bytes: %r" % (name, err))
            check.expect(not written, "%s: refused, but wrote %s" % (name, written))
        elif code == 0:
            row["accepted"] += 1
            check.expect(entry["expect"] == "accept", "%s: accepted, expected to be refused" % name)
            if check.expect(os.path.isfile(output), "%s: accepted, but no output" % name):
                problem = valid_output(output)
                check.expect(problem is None, "%s: the output is not valid: %s" % (name, problem))
                os.remove(output)
            check.expect(not [f for f in os.listdir(outputs)],
                         "%s: stray files: %s" % (name, os.listdir(outputs)))
        else:
            check.expect(False, "%s: unexpected exit status %d: %s" % (name, code, err))
            row["exit %d" % code] += 1
        for stray in os.listdir(outputs):
            os.remove(os.path.join(outputs, stray))

    print("%-26s %5s  %s" % ("class", "files", "outcome"))
    for klass, row in outcomes.items():
        print("%-26s %5d  %s" % (klass, sum(row.values()),
                                 ", ".join("%s %d" % item for item in sorted(row.items()))))
    check.finish()


if __name__ == "__main__":
    main()
