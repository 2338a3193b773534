"""vtkPolynomialSmoothingFilter on N ranks gives the serial answer.

Run: mpirun -np N pvbatch --symmetric TestDistributedSmoothing.py
For each case the positions of the owned points (matched by global id), the FitResidual and
NeighborhoodSize arrays must equal the serial ones to 1e-9 of the mean edge length (the
differences can only come from summation order), and the convergence table and the global
figures of every rank must equal the serial ones to the same tolerance and each other bitwise.
"""
import numpy as np

from polysmooth_mpi_testing import (CONTROLLER, RANK, SIZE, check, compare_points, distribute,
                                    finish, gather, new_smoother, noisy_sphere, owned_arrays, panel,
                                    run_parallel, run_serial, table_array)

TOLERANCE = 1e-9
ARRAYS = ["FitResidual", "NeighborhoodSize"]


def smoother(start, end, iterations, boundary, scheme=0):
    def make():
        f = new_smoother()
        f.SetStartWidth(start)
        f.SetEndWidth(end)
        f.SetNumberOfIterations(iterations)
        f.SetBoundarySmoothing(boundary)
        f.SetUpdateScheme(scheme)
        return f
    return make


def robust(iterations, passes, automatic=False, tolerance=0.0):
    """The robust preset, fewer iterations; the ghost layers must cover the filtering passes.
    With `automatic`, the noise estimate (a median over all ranks) must be the serial one; with
    a `tolerance`, every rank must stop after the serial number of iterations."""
    def make():
        f = new_smoother()
        f.SetPresetToRobust()
        f.SetNumberOfIterations(iterations)
        f.SetNormalFilteringFirstPasses(passes)
        f.SetAutomaticParameters(automatic)
        f.SetResidualTolerance(tolerance)
        return f
    return make


def figures(f, data):
    fd = data.GetFieldData()
    return np.array([fd.GetArray("NumberOfUnmovedVertices").GetValue(0),
                     fd.GetArray("MeanEdgeLength").GetValue(0), f.GetNumberOfIterationsRun(),
                     f.GetNumberOfUnmovedVertices(), f.GetEstimatedNoiseLevel()], float)


def run_case(case, mesh, how, make, serial_make=None, stops_before=None):
    """`stops_before`: the serial run must stop before that many iterations (a stopping rule)."""
    source = distribute(mesh, how)
    par = run_parallel(make, source)
    out = par.GetOutput()
    mine = owned_arrays(out, ARRAYS)
    mine["table"] = table_array(par.GetConvergenceTable())
    mine["figures"] = figures(par, out)
    pieces = gather(case, mine)
    if RANK != 0:
        return
    ser = run_serial(serial_make or make, mesh)
    sout = ser.GetOutput()
    serial = owned_arrays(sout, ARRAYS)
    edge = sout.GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
    worst = compare_points(case, pieces, serial, ARRAYS, edge, TOLERANCE)
    stable = table_array(ser.GetConvergenceTable())
    sfig = figures(ser, sout)
    if stops_before is not None:
        check(sfig[2] < stops_before, "%s: the serial run did not stop early (%d iterations)"
              % (case, sfig[2]))
    table_diff = 0.0
    for r, piece in enumerate(pieces):
        check(piece["table"].shape == stable.shape,
              "%s: rank %d table shape %s, serial %s" % (case, r, piece["table"].shape,
                                                          stable.shape))
        check(np.array_equal(piece["table"], pieces[0]["table"]),
              "%s: the tables of rank %d and rank 0 differ" % (case, r))
        check(np.array_equal(piece["figures"], pieces[0]["figures"]),
              "%s: the figures of rank %d and rank 0 differ" % (case, r))
        if piece["table"].shape == stable.shape:
            # Iteration, Width, UnmovedVertices exact; lengths to the tolerance in edges.
            exact = [0, 1, 6]
            check(np.array_equal(piece["table"][:, exact], stable[:, exact]),
                  "%s: rank %d table counts %s, serial %s"
                  % (case, r, piece["table"][:, exact].tolist(), stable[:, exact].tolist()))
            table_diff = max(table_diff, float(np.max(np.abs(piece["table"] - stable))) / edge)
        check(piece["figures"][[0, 2, 3]].tolist() == sfig[[0, 2, 3]].tolist(),
              "%s: rank %d unmoved/iterations %s, serial %s" % (case, r, piece["figures"], sfig))
        check(abs(piece["figures"][1] - sfig[1]) <= TOLERANCE * edge,
              "%s: rank %d MeanEdgeLength %r, serial %r" % (case, r, piece["figures"][1], sfig[1]))
        check(abs(piece["figures"][4] - sfig[4]) <= TOLERANCE,
              "%s: rank %d EstimatedNoiseLevel %r, serial %r" % (case, r, piece["figures"][4],
                                                                sfig[4]))
    check(table_diff <= TOLERANCE, "%s: tables differ from serial by %.3g edges" % (case, table_diff))
    moved = np.max(np.linalg.norm(serial["xyz"] - vtk_points(mesh), axis=1)) / edge
    check(moved > 0.01, "%s: the serial run hardly moved anything (%.3g edges)" % (case, moved))
    print("%s on %d ranks: max difference %s edges, table %.3g edges; points per rank %s; "
          "unmoved %d; largest serial move %.3g edges"
          % (case, SIZE, {k: "%.2g" % v for k, v in worst.items()}, table_diff,
             [len(p["gid"]) for p in pieces], sfig[0], moved), flush=True)


def vtk_points(mesh):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)


def one_ghost_level_case(case, mesh):
    """A piece given directly with 1 ghost level (no pipeline to ask for more), width 3: the
    filter fetches the faces it reads beyond that level from their owners, gives the serial
    result and does not warn about short ghost layers."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    generator = distribute(mesh, "d3")
    generator.BuildIfRequiredOff()
    generator.SetNumberOfGhostLayers(1)
    generator.UpdatePiece(RANK, SIZE, 1)
    piece = vtkPolyData()
    piece.ShallowCopy(generator.GetOutput())
    make = smoother(3, 3, 2, False)
    f = make()
    messages = []

    @calldata_type(VTK_STRING)
    def on_warning(obj, event, message):
        messages.append(message)

    f.AddObserver("WarningEvent", on_warning)
    f.SetInputData(piece)
    f.UpdatePiece(RANK, SIZE, 0)
    out = f.GetOutput()
    mine = owned_arrays(out, [])
    mine["warned"] = np.array([any("faces are on no rank" in m for m in messages)])
    # The output is the input piece: its points and cells, none of the fetched ones.
    ids = [np.unique(vtk_to_numpy(d.GetPointData().GetGlobalIds())) if d.GetNumberOfPoints()
           else np.zeros(0) for d in (piece, out)]
    mine["same"] = np.array([np.array_equal(ids[0], ids[1]) and
                             out.GetNumberOfPoints() == len(ids[1])])
    pieces = gather(case, mine)
    if RANK != 0:
        return
    ser = run_serial(make, mesh)
    serial = owned_arrays(ser.GetOutput(), [])
    edge = ser.GetOutput().GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
    gid = np.concatenate([p["gid"] for p in pieces])
    xyz = np.concatenate([p["xyz"] for p in pieces])
    worst = float(np.max(np.linalg.norm(xyz - serial["xyz"][gid], axis=1))) / edge
    check(len(np.unique(gid)) == len(serial["xyz"]) == len(gid),
          "%s: %d owned points, serial %d" % (case, len(gid), len(serial["xyz"])))
    check(worst <= TOLERANCE, "%s: 1 ghost level, width 3: max difference %.3g edges"
          % (case, worst))
    check(not any(bool(p["warned"][0]) for p in pieces),
          "%s: warned about short ghost layers" % case)
    check(all(bool(p["same"][0]) for p in pieces),
          "%s: the output pieces are not the input pieces' distinct points: %s"
          % (case, [bool(p["same"][0]) for p in pieces]))
    print("%s on %d ranks: max difference %.3g edges" % (case, SIZE, worst), flush=True)


sample = panel()
sphere = noisy_sphere()
run_case("panel-width2", sample, "redistribute", smoother(2, 2, 3, False))
run_case("panel-width2-boundary", sample, "redistribute", smoother(2, 2, 3, True))
run_case("panel-paper-schedule", sample, "redistribute", smoother(6, 2, 4, False))
run_case("sphere-paper-schedule", sphere, "redistribute", smoother(6, 2, 10, False))
run_case("sphere-width3", sphere, "redistribute", smoother(3, 3, 4, False))
# D3 splits differently (kd-tree); the answer must not depend on the split.
run_case("sphere-width3-boundary", sphere, "d3", smoother(3, 3, 4, True))
run_case("sphere-robust", sphere, "d3", robust(3, 8))
run_case("panel-robust-automatic", sample, "redistribute", robust(2, 4, automatic=True))
run_case("sphere-robust-tolerance", sphere, "redistribute", robust(12, 8, tolerance=0.1),
         stops_before=12)
# The last rank holds no cell at all; Gauss-Seidel falls back to Jacobi on several ranks.
run_case("sphere-empty-rank", sphere, "empty-last", smoother(3, 2, 3, False))
run_case("panel-empty-rank", sample, "empty-last", smoother(2, 2, 2, True))
if SIZE > 1:
    run_case("sphere-gauss-seidel-fallback", sphere, "d3", smoother(3, 2, 3, False, 1),
             serial_make=smoother(3, 2, 3, False, 0))
    one_ghost_level_case("panel-one-ghost-level", sample)
finish()
