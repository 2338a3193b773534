"""Shared pieces of the distributed (MPI) tests, run as `mpirun -np N pvbatch --symmetric <test>.py`.

Every rank builds the same full surface with global point ids 0..n-1. The distributed run splits
it over the ranks (RedistributeDataSet's vtkRedistributeDataSetFilter, D3's
vtkPDistributedDataFilter, or a split by cell centre that can leave ranks empty), generates ghost
cells on request (vtkGhostCellsGenerator, BuildIfRequired) and runs the filter on every rank. The
serial reference runs on rank 0 with a vtkDummyController as the global controller. Every rank
writes what it owns to a .npz file; rank 0 matches the points by global id and compares.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_ID_TYPE, vtkIdList, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkExtractCells
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersParallelDIY2 import vtkGhostCellsGenerator, vtkRedistributeDataSetFilter
from vtkmodules.vtkFiltersParallelGeometry import vtkPDistributedDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkDummyController, vtkMultiProcessController

import polysmooth  # noqa: F401

CONTROLLER = vtkMultiProcessController.GetGlobalController()
RANK = CONTROLLER.GetLocalProcessId()
SIZE = CONTROLLER.GetNumberOfProcesses()
OUTDIR = os.environ.get("POLYSMOOTH_MPI_OUTPUT", "/tmp")
FAILURES = []


def check(condition, message):
    """Record a failed expectation (rank 0 prints them all at the end)."""
    if not condition:
        FAILURES.append(message)
        print("FAIL [rank %d]: %s" % (RANK, message), flush=True)


def with_global_ids(mesh):
    """Global point and cell ids numbered as the serial mesh."""
    points = numpy_to_vtk(np.arange(mesh.GetNumberOfPoints(), dtype=np.int64), deep=True,
                          array_type=VTK_ID_TYPE)
    points.SetName("GlobalPointIds")
    mesh.GetPointData().SetGlobalIds(points)
    cells = numpy_to_vtk(np.arange(mesh.GetNumberOfCells(), dtype=np.int64), deep=True,
                         array_type=VTK_ID_TYPE)
    cells.SetName("GlobalCellIds")
    mesh.GetCellData().SetGlobalIds(cells)
    return mesh


def panel():
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(os.environ["POLYSMOOTH_SAMPLE_DIR"], "panel_noisy.vtp"))
    reader.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(reader.GetOutput())
    return with_global_ids(mesh)


def noisy_sphere(level=4, noise=0.15):
    """Icosphere (10 * 4^level + 2 points) of radius 1, radial Gaussian noise in edge lengths."""
    t = (1.0 + 5.0 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
             (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [np.array(v, float) / np.linalg.norm(v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        cache = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                cache[key] = len(verts) - 1
            return cache[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    xyz = np.array(verts)
    edge = np.mean([np.linalg.norm(xyz[a] - xyz[b]) for a, b, _ in faces])
    rng = np.random.RandomState(7)
    xyz = xyz * (1.0 + noise * edge * rng.standard_normal(len(xyz)))[:, None]
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    polys = vtkCellArray()
    for f in faces:
        polys.InsertNextCell(3, f)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return with_global_ids(mesh)


def new_smoother():
    """A vtkPolynomialSmoothingFilter with double output points. RedistributeDataSet hands float
    points on as double, so "same as input" would give double positions on N ranks and float
    ones in the serial run: double on both sides compares the computed positions."""
    f = polysmooth.vtkPolynomialSmoothingFilter()
    f.SetOutputPointsPrecision(polysmooth.vtkPolynomialSmoothingFilter.DOUBLE_PRECISION)
    return f


def mean_edge(mesh):
    """Mean length of the distinct edges of a triangle mesh."""
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    tri = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    edges = np.unique(edges, axis=0)
    return float(np.mean(np.linalg.norm(xyz[edges[:, 0]] - xyz[edges[:, 1]], axis=1)))


def distribute(mesh, how):
    """This rank's piece, before ghost cells: 'redistribute' (RedistributeDataSet from rank 0;
    its pieces travel between ranks as XML with appended data, which needs PolySmoothExpatFix on
    Debian 12), 'd3' (D3 from rank 0) or 'empty-last' (a split by cell centre x over ranks
    0..SIZE-2, the last rank holding no cell at all)."""
    if how in ("redistribute", "d3"):
        split = {"redistribute": vtkRedistributeDataSetFilter, "d3": vtkPDistributedDataFilter}
        source = split[how]()
        source.SetController(CONTROLLER)
        source.SetInputData(mesh if RANK == 0 else vtkPolyData())
    else:
        xyz = vtk_to_numpy(mesh.GetPoints().GetData())
        conn = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        centre = xyz[conn].mean(axis=1)[:, 0]
        parts = max(SIZE - 1, 1)
        order = np.argsort(centre, kind="stable")
        mine = np.array_split(order, parts)[RANK] if RANK < parts else np.array([], int)
        ids = vtkIdList()
        for c in np.sort(mine):
            ids.InsertNextId(int(c))
        source = vtkExtractCells()
        source.SetInputData(mesh)
        source.SetCellList(ids)
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(source.GetOutputPort())
    ghosts = vtkGhostCellsGenerator()
    ghosts.SetController(CONTROLLER)
    ghosts.BuildIfRequiredOn()
    ghosts.SetInputConnection(surface.GetOutputPort())
    return ghosts


def run_serial(make_filter, mesh):
    """The filter on the whole mesh as a single process would run it."""
    dummy = vtkDummyController()
    vtkMultiProcessController.SetGlobalController(dummy)
    try:
        f = make_filter()
        f.SetInputData(mesh)
        f.Update()
        return f
    finally:
        vtkMultiProcessController.SetGlobalController(CONTROLLER)


def run_parallel(make_filter, source):
    f = make_filter()
    f.SetInputConnection(source.GetOutputPort())
    f.UpdatePiece(RANK, SIZE, 0)
    return f


def owned_arrays(data, names):
    """Global ids, points and the named point arrays of the points this rank owns."""
    n = data.GetNumberOfPoints()
    if n == 0:
        empty = {"gid": np.zeros(0, np.int64), "xyz": np.zeros((0, 3))}
        for name in names:
            empty[name] = np.zeros(0)
        return empty
    ghost = data.GetPointData().GetArray("vtkGhostType")
    owned = np.ones(n, bool) if ghost is None else (vtk_to_numpy(ghost) & 1) == 0
    out = {"gid": vtk_to_numpy(data.GetPointData().GetGlobalIds())[owned].astype(np.int64),
           "xyz": vtk_to_numpy(data.GetPoints().GetData())[owned].astype(float)}
    for name in names:
        # A missing array gives NaNs (the check fails on rank 0) rather than an exception that
        # would leave the other ranks waiting at the next barrier.
        array = data.GetPointData().GetArray(name)
        out[name] = (np.full(int(np.count_nonzero(owned)), np.nan) if array is None
                     else vtk_to_numpy(array)[owned].astype(float))
    return out


def table_array(table):
    cols = [vtk_to_numpy(table.GetColumn(c)) for c in range(table.GetNumberOfColumns())]
    return np.array(cols, float).T if cols else np.zeros((0, 0))


def gather(case, arrays):
    """Every rank's dictionary of arrays, on rank 0 (None elsewhere)."""
    np.savez(os.path.join(OUTDIR, "%s_%d_of_%d.npz" % (case, RANK, SIZE)), **arrays)
    CONTROLLER.Barrier()
    if RANK != 0:
        return None
    return [dict(np.load(os.path.join(OUTDIR, "%s_%d_of_%d.npz" % (case, r, SIZE))))
            for r in range(SIZE)]


def compare_points(case, pieces, serial, names, scale, tolerance):
    """Owned points of all ranks against the serial arrays, matched by global id; returns the
    largest difference of each array over `scale`."""
    gid = np.concatenate([p["gid"] for p in pieces])
    n = len(serial["xyz"])
    check(len(gid) == n and len(np.unique(gid)) == n,
          "%s: the ranks own %d points (%d distinct), the serial mesh has %d"
          % (case, len(gid), len(np.unique(gid)), n))
    worst = {}
    for name in ["xyz"] + list(names):
        par = np.concatenate([p[name] for p in pieces])
        ref = serial[name][gid]
        both_nan = np.isnan(par) & np.isnan(ref)
        diff = np.where(both_nan, 0.0, np.abs(par - ref))
        worst[name] = float(np.nanmax(diff) / scale) if diff.size else 0.0
        check(np.all(np.isfinite(diff)) and worst[name] <= tolerance,
              "%s: %s differs from serial by %.3g (x %g), tolerance %g"
              % (case, name, worst[name], scale, tolerance))
    return worst


def finish():
    """Every rank fails when any rank found a failure. (pvbatch exits with 1 on an uncaught
    exception; sys.exit() would skip MPI_Finalize, which mpirun reports as a failure too.)"""
    flag, total = vtkIntArray(), vtkIntArray()
    flag.InsertNextValue(len(FAILURES))
    CONTROLLER.AllReduce(flag, total, vtkCommunicator.SUM_OP)
    failures = total.GetValue(0)
    if RANK == 0:
        print("%s: %d ranks, %d failures" % (os.path.basename(sys.argv[0]), SIZE, failures),
              flush=True)
    if failures:
        raise RuntimeError("%d expectations failed" % failures)
