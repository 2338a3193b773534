"""Shared helpers of the tests of the `polysmooth` command (Testing/CLI/Test*.py).

Each test is run by CTest as
    python3 TestXxx.py --polysmooth <exe> --sample-dir <repo>/Data --work <folder> [...]
with a Python that has VTK (Debian's /usr/bin/python3 or pvpython) and, where the filter is
called directly, PYTHONPATH=<build>/lib/python3/dist-packages for `import polysmooth`.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

READERS = {
    ".ply": vtkPLYReader,
    ".stl": vtkSTLReader,
    ".obj": vtkOBJReader,
    ".vtp": vtkXMLPolyDataReader,
    ".vtk": vtkPolyDataReader,
}


def arguments(extra=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("--polysmooth", required=True, help="the command under test")
    parser.add_argument("--sample-dir", required=True, help="the repository's Data/ folder")
    parser.add_argument("--work", required=True, help="an empty folder is made here")
    for name, help_text in (extra or {}).items():
        parser.add_argument(name, help=help_text)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    return args


class Checker:
    """Collects failed expectations; Finish() prints a summary line and exits."""

    def __init__(self, name):
        self.name = name
        self.failures = 0
        self.checks = 0

    def expect(self, condition, message):
        self.checks += 1
        if not condition:
            self.failures += 1
            print("FAIL: " + message, flush=True)
        return bool(condition)

    def finish(self):
        print("%s: %d checks, %d failed" % (self.name, self.checks, self.failures))
        sys.exit(1 if self.failures else 0)


# In a POLYSMOOTH_SANITIZE build, ASan lets a malloc too large fail as it does without it
# (allocator_may_return_null=1, .ci/sanitizer-env.sh), and says so on stderr: not the command's.
SANITIZER_ALLOCATION_WARNING = re.compile(
    r"^==\d+==WARNING: AddressSanitizer failed to allocate 0x[0-9a-f]+ bytes\n", re.MULTILINE)


def without_sanitizer_warnings(stderr):
    """The command's stderr without the allocation warnings of a sanitizer build."""
    return SANITIZER_ALLOCATION_WARNING.sub("", stderr)


# LeakSanitizer failing to run at all (its tracer thread crashed: no leak is reported, the
# process exits with the sanitizer code) happens now and then on a loaded machine; such a run is
# run again, up to LSAN_TRACER_ATTEMPTS times in all.
LSAN_TRACER_FAILURE = "LeakSanitizer has encountered a fatal error"
LSAN_TRACER_ATTEMPTS = 4


def run(command, args, cwd, env=None):
    """Runs the command with a list of arguments; returns (exit code, stdout, stderr). In a
    sanitizer build, a run whose only sanitizer message is LeakSanitizer's own failure to run
    is run again (a leak report, or any other sanitizer report, is never retried)."""
    environment = dict(os.environ)
    environment.update(env or {})
    for attempt in range(LSAN_TRACER_ATTEMPTS):
        completed = subprocess.run([command] + list(args), cwd=cwd, env=environment,
                                   capture_output=True, text=True, timeout=300)
        tool_failure = (LSAN_TRACER_FAILURE in completed.stderr and
                        "ERROR: " not in completed.stderr and
                        "runtime error" not in completed.stderr)
        if not tool_failure or attempt == LSAN_TRACER_ATTEMPTS - 1:
            break
        print("NOTE: LeakSanitizer failed to run (its tracer crashed), again: %s %s"
              % (command, " ".join(args)), flush=True)
    return completed.returncode, completed.stdout, completed.stderr


def read_mesh(path):
    reader = READERS[os.path.splitext(path)[1].lower()]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def points(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)


def polygons(mesh):
    """The polygons as a list of point-id tuples."""
    cells = mesh.GetPolys()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    return [tuple(connectivity[offsets[i]:offsets[i + 1]]) for i in range(len(offsets) - 1)]


def corner_points(mesh):
    """The coordinates of the polygon corners, polygon by polygon: the geometry independent of
    how the points are numbered (an STL file has no shared points)."""
    xyz = points(mesh)
    cells = mesh.GetPolys()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    sizes = np.diff(offsets)
    if len(sizes) and np.all(sizes == sizes[0]):
        return xyz[connectivity.reshape(-1, sizes[0])]
    return [xyz[list(cell)] for cell in polygons(mesh)]
