"""vtkMeshCurvatures, vtkReflectionLinesFilter and vtkVertexDisplacementFilter on N ranks give
the serial answer.

Run: mpirun -np N pvbatch --symmetric TestDistributedMeasures.py
Per-point values at owned points (matched by global id) must equal the serial ones to 1e-9 (in
units of 1/edge for curvatures, edges for displacements, stripes for reflection phases); the
global figures (counts, displacement statistics, enclosed volumes) must be the same on every rank
and equal the serial ones to 1e-12 relative (counts exactly).
"""
import math

import numpy as np

import polysmooth
from polysmooth_mpi_testing import (CONTROLLER, RANK, SIZE, check, compare_points, distribute,
                                    finish, gather, mean_edge, new_smoother, noisy_sphere,
                                    owned_arrays, panel, run_parallel, run_serial)

TOLERANCE = 1e-9
CURVATURES = ["Mean_Curvature", "Gauss_Curvature", "Maximum_Curvature", "Minimum_Curvature"]


def curvatures(method, width):
    def make():
        f = polysmooth.vtkMeshCurvatures()
        f.SetMethod(method)
        f.SetFitWidth(width)
        return f
    return make


def reflection(erosion=None):
    def make():
        f = polysmooth.vtkReflectionLinesFilter()
        f.SetNormalSourceToFittedNormals()
        f.SetFitWidth(3)
        f.SetStripeCount(40)
        if erosion is not None:
            f.SetFitErosionAngle(erosion)  # a narrow angle leaves points unfitted
        return f
    return make


def smoothing():
    f = new_smoother()
    f.SetStartWidth(4)
    f.SetEndWidth(2)
    f.SetNumberOfIterations(3)
    return f


def compare_figures(case, pieces, serial, exact, relative, loose=None):
    """Figures of every rank: the same on all ranks, equal to serial (indices in `exact`
    exactly, others to `relative`, or to loose[index])."""
    for r, piece in enumerate(pieces):
        got = piece["figures"]
        check(np.array_equal(got, pieces[0]["figures"], equal_nan=True),
              "%s: the figures of rank %d %s and rank 0 %s differ"
              % (case, r, got.tolist(), pieces[0]["figures"].tolist()))
        for k in range(len(serial)):
            a, b = got[k], serial[k]
            if k in exact:
                ok = a == b or (math.isnan(a) and math.isnan(b))
            else:
                tolerance = (loose or {}).get(k, relative)
                ok = (math.isnan(a) and math.isnan(b)) or abs(a - b) <= tolerance * abs(b)
            check(ok, "%s: rank %d figure %d is %r, serial %r" % (case, r, k, a, b))


def curvature_case(case, mesh, how, method, width):
    make = curvatures(method, width)
    par = run_parallel(make, distribute(mesh, how))
    mine = owned_arrays(par.GetOutput(), CURVATURES)
    mine["figures"] = np.array([par.GetNumberOfBoundaryVertices(),
                                par.GetNumberOfUndefinedVertices()], float)
    pieces = gather(case, mine)
    if RANK != 0:
        return
    ser = run_serial(make, mesh)
    serial = owned_arrays(ser.GetOutput(), CURVATURES)
    edge = mean_edge(mesh)
    worst = compare_points(case, pieces, serial, CURVATURES, 1.0 / edge, TOLERANCE)
    figures = [ser.GetNumberOfBoundaryVertices(), ser.GetNumberOfUndefinedVertices()]
    compare_figures(case, pieces, figures, exact=[0, 1], relative=0)
    print("%s on %d ranks: max difference %s (x 1/edge); boundary/undefined %s"
          % (case, SIZE, {k: "%.2g" % v for k, v in worst.items()}, figures), flush=True)


def reflection_case(case, mesh, how, erosion=None, unfitted=False):
    """Phases equal serial ones; the undefined and unfitted counts are global figures, the serial
    counts on every rank (with `unfitted`, the serial run must leave some points unfitted)."""
    make = reflection(erosion)
    par = run_parallel(make, distribute(mesh, how))
    mine = owned_arrays(par.GetOutput(), ["ReflectionPhase"])
    mine["figures"] = np.array([par.GetNumberOfUndefinedPoints(),
                                par.GetNumberOfUnfittedPoints()], float)
    pieces = gather(case, mine)
    if RANK != 0:
        return
    ser = run_serial(make, mesh)
    worst = compare_points(case, pieces, owned_arrays(ser.GetOutput(), ["ReflectionPhase"]),
                           ["ReflectionPhase"], 1.0, TOLERANCE)
    serial = [ser.GetNumberOfUndefinedPoints(), ser.GetNumberOfUnfittedPoints()]
    for r, piece in enumerate(pieces):
        check(piece["figures"].tolist() == serial,
              "%s: rank %d undefined/unfitted %s, serial %s" % (case, r, piece["figures"], serial))
    if unfitted:
        check(serial[1] > 0, "%s: no point was left unfitted" % case)
    print("%s on %d ranks: max difference %s (stripes); undefined/unfitted %s"
          % (case, SIZE, {k: "%.2g" % v for k, v in worst.items()}, serial), flush=True)


def displacement_case(case, mesh, how, mode):
    arrays = ["DisplacementMagnitude", "NormalDisplacement" if mode == 0 else "SignedDistance"]

    def pipeline(source):
        smooth = smoothing()
        measure = polysmooth.vtkVertexDisplacementFilter()
        measure.SetMode(mode)
        if source is None:
            smooth.SetInputData(mesh)
            measure.SetReferenceData(mesh)
        else:
            smooth.SetInputConnection(source.GetOutputPort())
            measure.SetReferenceConnection(source.GetOutputPort())
        measure.SetDeformedConnection(smooth.GetOutputPort())
        return measure

    par = pipeline(distribute(mesh, how))
    par.UpdatePiece(RANK, SIZE, 0)

    def figures(f):
        return np.array([f.GetNumberOfMeasuredPoints(), f.GetMeanDisplacement(),
                         f.GetRMSDisplacement(), f.GetMaxDisplacement(), f.GetP95Displacement(),
                         f.GetReferenceVolume(), f.GetDeformedVolume(),
                         f.GetVolumeChangePercent()], float)

    mine = owned_arrays(par.GetOutput(), arrays)
    mine["figures"] = figures(par)
    pieces = gather(case, mine)
    if RANK != 0:
        return
    from vtkmodules.vtkParallelCore import vtkDummyController, vtkMultiProcessController
    vtkMultiProcessController.SetGlobalController(vtkDummyController())
    try:
        ser = pipeline(None)
        ser.Update()
    finally:
        vtkMultiProcessController.SetGlobalController(CONTROLLER)
    edge = ser.GetOutput().GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
    worst = compare_points(case, pieces, owned_arrays(ser.GetOutput(), arrays), arrays, edge,
                           TOLERANCE)
    serial = figures(ser)
    # The volume change is a difference of nearly equal volumes: 1e-12 of the volumes.
    compare_figures(case, pieces, serial, exact=[0], relative=1e-12,
                    loose={7: 1e-12 * 100.0 / max(abs(serial[7]), 1e-300)})
    owned = sum(len(p["gid"]) for p in pieces)
    check(serial[0] == owned, "%s: %d measured points, %d owned" % (case, serial[0], owned))
    print("%s on %d ranks: max difference %s edges; serial count/mean/rms/max/p95/V/V'/%% %s; "
          "largest relative figure difference %.2g"
          % (case, SIZE, {k: "%.2g" % v for k, v in worst.items()}, serial.tolist(),
             max(float(np.nanmax(np.abs(p["figures"] - serial) / np.maximum(np.abs(serial),
                                                                            1e-300)))
                 for p in pieces)), flush=True)


sample = panel()
sphere = noisy_sphere()
curvature_case("curvature-fitted-panel", sample, "redistribute", 1, 2)
curvature_case("curvature-fitted-sphere-empty-rank", sphere, "empty-last", 1, 3)
curvature_case("curvature-one-ring-panel", sample, "d3", 0, 2)
reflection_case("reflection-fitted-panel", sample, "redistribute")
reflection_case("reflection-unfitted-sphere-empty-rank", sphere, "empty-last", 1.0, True)
displacement_case("displacement-same-topology-sphere", sphere, "redistribute", 0)
displacement_case("displacement-same-topology-panel-empty-rank", sample, "empty-last", 0)
displacement_case("displacement-closest-point-sphere-empty-rank", sphere, "empty-last", 1)
finish()
