"""Every preset of vtkPolynomialSmoothingFilter on N ranks gives the serial answer on irregular
meshes, whatever the split.

Run: mpirun -np N pvbatch --symmetric TestDistributedPresets.py [mesh.ply ...]
Meshes: a generated irregular blob (a Delaunay hull of random points on a sphere, bumped, with
noise: valences from 3 to 10), the bundled panel, and the PLY files given on the command line
(the bunny and a development-set mesh from the shared data folder, when CMake found it). Each
mesh is split by RedistributeDataSet and by D3 with one ghost level upstream (what the filter
asks for); where three or more pieces meet, VTK 9.2's ghost cells generator leaves ghost points
without some of their faces, and the filter fetches the faces it reads from the ranks that own
them. Every owned point must equal the serial result to 1e-9 of the mean edge length, for the
Paper, Robust and Auto presets, and the filter must not warn about short ghost layers. The
Displacement array (asked for) must be each owned point's output less its input, as in the
serial run, whatever the order the split gave the piece's points, and so must the convergence
table's last row (the mean and largest displacement, global figures; the mean where every
point is used by a polygon).
"""
import sys

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOPLY import vtkPLYReader

import polysmooth
from polysmooth_mpi_testing import (RANK, SIZE, check, distribute, finish, gather, new_smoother,
                                    owned_arrays, run_parallel, run_serial, with_global_ids)

TOLERANCE = 1e-9
PRESETS = ("Paper", "Robust", "Auto")
SPLITS = ("redistribute", "d3")


def blob(count=8000, seed=3):
    """An irregular closed surface: the convex hull of random points on the unit sphere, moved
    radially by smooth bumps and by noise of 0.1 mean edge lengths."""
    rng = np.random.RandomState(seed)
    xyz = rng.standard_normal((count, 3))
    xyz /= np.linalg.norm(xyz, axis=1)[:, None]
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    hull = vtkDelaunay3D()
    hull.SetInputData(cloud)
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(hull.GetOutputPort())
    surface.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(surface.GetOutput())
    mesh.GetPointData().Initialize()
    mesh.GetCellData().Initialize()
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    tri = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edge = np.mean(np.linalg.norm(xyz[tri[:, 0]] - xyz[tri[:, 1]], axis=1))
    x, y, z = xyz.T
    radius = 1.0 + 0.15 * np.sin(3 * x) * np.cos(2 * y) + 0.1 * z * z
    radius += 0.1 * edge * rng.standard_normal(len(xyz))
    mesh.GetPoints().SetData(numpy_to_vtk(xyz * radius[:, None], deep=True))
    valence = np.bincount(tri.ravel(), minlength=len(xyz))
    check(valence.min() < 5 and valence.max() > 7,
          "blob: valences %d to %d, not irregular" % (valence.min(), valence.max()))
    return with_global_ids(mesh)


def small_panel():
    """The synthetic panel with its character line, 130 x 98 points (the bundled sample's shape
    at a quarter of its points), noise 0.3 edges."""
    source = polysmooth.vtkSyntheticPanelSource()
    source.SetResolution(130, 98)
    source.SetNoiseLevel(0.3)
    source.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(source.GetOutput())
    mesh.GetPointData().Initialize()
    return with_global_ids(mesh)


def ply(path):
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(reader.GetOutput())
    mesh.GetPointData().Initialize()
    return with_global_ids(mesh)


def smoother(preset, warnings):
    def make():
        f = new_smoother()
        getattr(f, "SetPresetTo" + preset)()
        f.SetGenerateDisplacement(True)

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, message):
            warnings.append(message)

        f.AddObserver("WarningEvent", on_warning)
        return f
    return make


def run(name, mesh):
    for preset in PRESETS:
        serial = None
        for how in SPLITS:
            case = "%s-%s-%s" % (name, preset, how)
            warnings = []
            par = run_parallel(smoother(preset, warnings), distribute(mesh, how))
            mine = owned_arrays(par.GetOutput(), ["Displacement"])
            mine["short"] = np.array([any("faces are on no rank" in w for w in warnings)])
            pieces = gather(case, mine)
            if RANK != 0:
                continue
            if serial is None:
                ser = run_serial(smoother(preset, []), mesh)
                out = ser.GetOutput()
                serial = owned_arrays(out, ["Displacement"])
                serial_table = ser.GetConvergenceTable()
                edge = out.GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
                moved = np.max(np.linalg.norm(
                    serial["xyz"] - vtk_to_numpy(mesh.GetPoints().GetData()), axis=1)) / edge
                check(moved > 0.01, "%s: the serial run hardly moved (%.3g edges)" % (case, moved))
            # Points used by no polygon do not reach the pieces (Extract Surface drops them).
            used = np.unique(vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()))
            reference = {"xyz": np.full_like(serial["xyz"], np.nan)}
            reference["xyz"][used] = serial["xyz"][used]
            gid = np.concatenate([p["gid"] for p in pieces])
            check(np.array_equal(np.sort(gid), used),
                  "%s: the ranks own %d points (%d distinct), the mesh uses %d"
                  % (case, len(gid), len(np.unique(gid)), len(used)))
            xyz = np.concatenate([p["xyz"] for p in pieces])
            worst = float(np.max(np.abs(xyz - reference["xyz"][gid]))) / edge
            check(worst <= TOLERANCE, "%s: differs from serial by %.3g edges" % (case, worst))
            moved = np.concatenate([p["Displacement"].reshape(-1, 3) for p in pieces])
            off = float(np.max(np.abs(moved - serial["Displacement"].reshape(-1, 3)[gid]))) / edge
            check(off <= TOLERANCE, "%s: Displacement differs from serial by %.3g edges"
                  % (case, off))
            # The serial mean counts the points used by no polygon (they stay, 0 moved), which
            # the pieces do not have: the tables agree where every point is used.
            table = par.GetConvergenceTable()
            columns = (("MeanDisplacement", "MaxDisplacement")
                       if len(used) == mesh.GetNumberOfPoints() else ("MaxDisplacement",))
            for column in columns:
                last = [t.GetValueByName(t.GetNumberOfRows() - 1, column).ToDouble()
                        for t in (table, serial_table)]
                check(abs(last[0] - last[1]) <= TOLERANCE * edge,
                      "%s: the table's last %s is %.9g, serial %.9g" % (case, column, *last))
            short = [bool(p["short"][0]) for p in pieces]
            check(not any(short), "%s: warned about short ghost layers on ranks %s"
                  % (case, [r for r, s in enumerate(short) if s]))
            print("%s on %d ranks: max difference %.3g edges; points per rank %s"
                  % (case, SIZE, worst, [len(p["gid"]) for p in pieces]), flush=True)


run("blob", blob())
run("panel", small_panel())
for path in sys.argv[1:]:
    run(path.rsplit("/", 1)[-1].rsplit(".", 1)[0], ply(path))
finish()
