#!/usr/bin/env python3
"""The development-set quality benchmark: PolySmooth beside its peers.

Runs the presets of vtkPolynomialSmoothingFilter and VTK's two smoothing filters (live, each at
the best of a small sweep, as in the peers' table) on every noisy file of the development set
(../shared/data/devset/), on the real scan pair (the raw bunny scan bun000 against the zippered
reconstruction) and on the project's synthetic panel, and prints one table with the peers' rows
read from ../shared/peers/devset.md beside them.

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 QualityBenchmark/devset.py \
      --data ../shared/data [--peers ../shared/peers/devset.md] [--method auto]... [--only NAME]...
      [--strength S]

Measures (as in devset.md):
  theta  mean angle in degrees between each face's normal and the same face's clean normal;
  ev     mean distance from the vertices to the clean surface, in clean mean edge lengths.
Scan pair: for each face of the smoothed scan within 3 of its mean edge lengths of the zipper,
the angle between its normal and the normal of the nearest zipper face; mean and median.
Panel (vtkSyntheticPanelSource, NoiseLevel 0.1 to 0.5): theta, and the curvature noise, the
standard deviation of (one-ring mean curvature - the clean one's) x mean edge length.
Asserts nothing; prints tables.
"""
import argparse
import json
import math
import os
import re
import sys
import time

import numpy as np

import polysmooth
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticCellLocator
from vtkmodules.vtkFiltersCore import (vtkSmoothPolyDataFilter, vtkWindowedSincPolyDataFilter)
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals  # noqa: F401 (module load)
from vtkmodules.vtkFiltersGeneral import vtkDistancePolyDataFilter
from vtkmodules.vtkIOPLY import vtkPLYReader

ALL_METHODS = ["noisy", "paper", "robust", "auto", "sinc", "laplace"]


def read_ply(path):
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(reader.GetOutput())
    # Keep only what the filters need: points and polygons.
    mesh.GetPointData().Initialize()
    mesh.GetCellData().Initialize()
    return mesh


def points_of(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)


def triangles_of(mesh):
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    conn = vtk_to_numpy(polys.GetConnectivityArray())
    if not np.all(np.diff(offsets) == 3):
        raise ValueError("benchmark meshes must be triangle meshes")
    return conn.reshape(-1, 3)


def face_normals(xyz, tris):
    n = np.cross(xyz[tris[:, 1]] - xyz[tris[:, 0]], xyz[tris[:, 2]] - xyz[tris[:, 0]])
    length = np.linalg.norm(n, axis=1)
    return n / np.maximum(length, 1e-300)[:, None], length


def mean_edge(xyz, tris):
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    return float(np.mean(np.linalg.norm(xyz[e[:, 0]] - xyz[e[:, 1]], axis=1)))


def angle_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0)))


def with_points(mesh, xyz):
    out = vtkPolyData()
    out.ShallowCopy(mesh)
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    out.SetPoints(pts)
    return out


def distances_to(mesh, surface):
    f = vtkDistancePolyDataFilter()
    f.SetInputData(0, mesh)
    f.SetInputData(1, surface)
    f.SignedDistanceOff()
    f.ComputeSecondDistanceOff()
    f.Update()
    return np.abs(vtk_to_numpy(f.GetOutput().GetPointData().GetArray("Distance")))


# ---- methods: (name, list of (setting label, function mesh -> smoothed mesh)) ----------------
AUTO_STRENGTH = 1.0  # --strength


def polysmooth_run(preset, boundary=None):
    def run(mesh):
        f = polysmooth.vtkPolynomialSmoothingFilter()
        f.SetPreset(preset)
        if boundary is not None:
            f.SetBoundarySmoothing(boundary)
        if preset == polysmooth.vtkPolynomialSmoothingFilter.AUTO:
            f.SetAutoStrength(AUTO_STRENGTH)
        f.SetInputData(mesh)
        f.Update()
        return f.GetOutput()
    return run


def sinc_run(pass_band, iterations=20):
    def run(mesh):
        f = vtkWindowedSincPolyDataFilter()
        f.SetInputData(mesh)
        f.SetNumberOfIterations(iterations)
        f.SetPassBand(pass_band)
        f.BoundarySmoothingOn()
        f.FeatureEdgeSmoothingOff()
        f.NonManifoldSmoothingOff()
        f.NormalizeCoordinatesOn()
        f.Update()
        return f.GetOutput()
    return run


def laplace_run(relaxation, iterations=20):
    def run(mesh):
        f = vtkSmoothPolyDataFilter()
        f.SetInputData(mesh)
        f.SetNumberOfIterations(iterations)
        f.SetRelaxationFactor(relaxation)
        f.BoundarySmoothingOn()
        f.FeatureEdgeSmoothingOff()
        f.Update()
        return f.GetOutput()
    return run


def settings_of(method):
    if method == "noisy":
        return [("", lambda mesh: mesh)]
    if method == "paper":
        return [("", polysmooth_run(polysmooth.vtkPolynomialSmoothingFilter.PAPER))]
    if method == "robust":
        return [("", polysmooth_run(polysmooth.vtkPolynomialSmoothingFilter.ROBUST))]
    if method == "auto":
        return [("", polysmooth_run(polysmooth.vtkPolynomialSmoothingFilter.AUTO))]
    if method == "sinc":
        return [("pass band %g" % pb, sinc_run(pb)) for pb in (0.01, 0.1)]
    if method == "laplace":
        return [("relaxation %g" % r, laplace_run(r)) for r in (0.1, 0.3, 0.6)]
    raise ValueError(method)


# ---- the three kinds of case ----------------------------------------------------------------
class DevsetCase:
    def __init__(self, data, mesh, noise, entry):
        self.name = "%s_%s" % (mesh, noise)
        self.noisy = read_ply(os.path.join(data, "devset", entry["noisy"][noise]))
        self.clean = read_ply(os.path.join(data, "devset", entry["clean"]))
        self.tris = triangles_of(self.clean)
        self.clean_normals, _ = face_normals(points_of(self.clean), self.tris)
        self.edge = entry["mean_edge"]

    def measure(self, out):
        xyz = points_of(out)
        n, _ = face_normals(xyz, self.tris)
        theta = float(np.mean(angle_deg(n, self.clean_normals)))
        ev = float(np.mean(distances_to(out, self.clean))) / self.edge
        return {"theta": theta, "ev": ev}


class ScanCase:
    name = "bunny-scan (bun000 vs zipper)"

    def __init__(self, data):
        self.noisy = read_ply(os.path.join(data, "bunny-scan-bun000.ply"))
        self.zipper = read_ply(os.path.join(data, "bunny-zipper.ply"))
        self.tris = triangles_of(self.noisy)
        self.edge = mean_edge(points_of(self.noisy), self.tris)
        self.locator = vtkStaticCellLocator()
        self.locator.SetDataSet(self.zipper)
        self.locator.BuildLocator()
        zt = triangles_of(self.zipper)
        self.zipper_normals, _ = face_normals(points_of(self.zipper), zt)

    def measure(self, out):
        from vtkmodules.vtkCommonCore import mutable, reference  # noqa: F401
        xyz = points_of(out)
        n, _ = face_normals(xyz, self.tris)
        centroids = xyz[self.tris].mean(axis=1)
        closest = [0.0, 0.0, 0.0]
        cell = reference(0)
        sub = reference(0)
        d2 = reference(0.0)
        ids = np.empty(len(centroids), dtype=np.int64)
        dist = np.empty(len(centroids))
        for k, c in enumerate(centroids):
            self.locator.FindClosestPoint(c, closest, cell, sub, d2)
            ids[k] = cell.get()
            dist[k] = math.sqrt(d2.get())
        near = dist <= 3.0 * self.edge
        a = angle_deg(n[near], self.zipper_normals[ids[near]])
        return {"theta": float(np.mean(a)), "median": float(np.median(a)),
                "faces": int(np.count_nonzero(near))}


class PanelCase:
    def __init__(self, level):
        self.name = "panel %.1f" % level
        src = polysmooth.vtkSyntheticPanelSource()
        src.SetNoiseLevel(level)
        src.Update()
        self.noisy = vtkPolyData()
        self.noisy.DeepCopy(src.GetOutput())
        src.SetNoiseLevel(0.0)
        src.Update()
        self.clean = vtkPolyData()
        self.clean.DeepCopy(src.GetOutput())
        for m in (self.noisy, self.clean):
            m.GetPointData().Initialize()
        self.tris = triangles_of(self.clean)
        self.clean_normals, _ = face_normals(points_of(self.clean), self.tris)
        self.edge = mean_edge(points_of(self.clean), self.tris)
        self.clean_h = self.curvature(self.clean)

    @staticmethod
    def curvature(mesh):
        c = polysmooth.vtkMeshCurvatures()
        c.SetMethodToOneRing()
        c.SetInputData(mesh)
        c.Update()
        return vtk_to_numpy(c.GetOutput().GetPointData().GetArray("Mean_Curvature")).copy()

    def measure(self, out):
        xyz = points_of(out)
        n, _ = face_normals(xyz, self.tris)
        theta = float(np.mean(angle_deg(n, self.clean_normals)))
        d = (self.curvature(out) - self.clean_h) * self.edge
        d = d[np.isfinite(d)]
        return {"theta": theta, "curv": float(np.std(d, ddof=1))}


# ---- the peers' table -------------------------------------------------------------------------
def read_peers(path):
    """{file: {peer: (theta, ev)}} and the peer names, from devset.md's first table."""
    peers, names = {}, []
    with open(path) as f:
        lines = [l.strip() for l in f if l.strip().startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    names = header[2:-1]  # without "file", "input" and "best peer"
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) != len(header) or not re.match(r"^[a-z-]+_[a-z][0-9.]+$", cells[0]):
            break
        row = {}
        for name, cell in zip(header[1:-1], cells[1:-1]):
            t, e = (float(v) for v in cell.split("/"))
            row[name] = (t, e)
        peers[cells[0]] = row
    return peers, names


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
    parser.add_argument("--peers", default=None)
    parser.add_argument("--method", action="append", choices=ALL_METHODS)
    parser.add_argument("--only", action="append", help="case names containing this text")
    parser.add_argument("--no-scan", action="store_true")
    parser.add_argument("--no-panel", action="store_true")
    parser.add_argument("--json", help="also write the results to this file")
    parser.add_argument("--strength", type=float, default=1.0,
                        help="the Auto preset's AutoStrength (default 1)")
    args = parser.parse_args()
    global AUTO_STRENGTH
    AUTO_STRENGTH = args.strength
    methods = args.method or ALL_METHODS
    peers_path = args.peers or os.path.join(args.data, "..", "peers", "devset.md")
    peers, peer_names = read_peers(peers_path) if os.path.exists(peers_path) else ({}, [])

    with open(os.path.join(args.data, "devset", "index.json")) as f:
        index = json.load(f)
    cases = []
    for mesh in sorted(index):
        for noise in sorted(index[mesh]["noisy"]):
            name = "%s_%s" % (mesh, noise)
            if args.only and not any(o in name for o in args.only):
                continue
            cases.append(("devset", lambda m=mesh, n=noise: DevsetCase(args.data, m, n,
                                                                       index[m])))
    if not args.no_scan and (not args.only or any(o in "bunny-scan" for o in args.only)):
        cases.append(("scan", lambda: ScanCase(args.data)))
    if not args.no_panel and (not args.only or any(o in "panel" for o in args.only)):
        for level in (0.1, 0.2, 0.3, 0.4, 0.5):
            cases.append(("panel", lambda l=level: PanelCase(l)))

    results = {}
    for kind, make in cases:
        case = make()
        results[case.name] = {"kind": kind}
        for method in methods:
            best = None
            for label, run in settings_of(method):
                start = time.perf_counter()
                out = run(case.noisy)
                seconds = time.perf_counter() - start
                m = case.measure(out)
                m["setting"], m["seconds"] = label, seconds
                if best is None or m["theta"] < best["theta"]:
                    best = m
            results[case.name][method] = best
            sys.stderr.write("%-32s %-8s theta %6.2f  %s  (%.1f s)\n" % (
                case.name, method, best["theta"], best["setting"], best["seconds"]))
    print_tables(results, methods, peers, peer_names)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


def print_tables(results, methods, peers, peer_names):
    devset = [n for n, r in results.items() if r["kind"] == "devset"]
    if devset:
        live = [m for m in methods if m != "noisy"]
        print("Development set: theta / ev (degrees / clean mean edge lengths). Live: "
              + ", ".join(live) + "; read from devset.md: the best of its 8 other peers "
              "(VTK's rows there are for VTK 9.7; the live ones here are VTK 9.2's).")
        ours = [m for m in ("auto", "robust", "paper") if m in methods]
        head = ["file"] + (["input"] if "noisy" in methods else []) + live + \
            ["best peer in devset.md (read)", "best of all peers"] + \
            ["margin %s" % m for m in ours]
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        sums = {m: 0.0 for m in live}
        best_sum = 0.0
        for name in devset:
            r = results[name]
            row = [name]
            if "noisy" in methods:
                row.append("%.2f / %.3f" % (r["noisy"]["theta"], r["noisy"]["ev"]))
            for m in live:
                row.append("%.2f / %.3f" % (r[m]["theta"], r[m]["ev"]))
                sums[m] += r[m]["theta"]
            # Peers: those read from devset.md other than VTK's, and VTK's live rows.
            read = {p: v for p, v in peers.get(name, {}).items()
                    if p != "input" and not p.startswith("VTK")}
            candidates = [(v[0], p + " (read)") for p, v in read.items()]
            for m in ("sinc", "laplace"):
                if m in methods:
                    candidates.append((r[m]["theta"], "VTK %s (live)" % m))
            if read:
                t, p = min((v[0], p) for p, v in read.items())
                row.append("%.2f (%s)" % (t, p))
            else:
                row.append("-")
            if candidates:
                bt, bp = min(candidates)
                row.append("%.2f (%s)" % (bt, bp))
                best_sum += bt
                for m in ours:
                    row.append("%+.2f" % (r[m]["theta"] - bt))
            else:
                row.append("-")
                row += ["-"] * len(ours)
            print("| " + " | ".join(row) + " |")
        n = len(devset)
        mean_row = ["mean theta"] + ([""] if "noisy" in methods else []) + \
            ["%.2f" % (sums[m] / n) for m in live] + ["", "%.2f" % (best_sum / n)] + \
            ["%+.2f" % ((sums[m] - best_sum) / n) for m in ours]
        print("| " + " | ".join(mean_row) + " |")
        print()
    scans = [n for n, r in results.items() if r["kind"] == "scan"]
    for name in scans:
        r = results[name]
        print("Real scan %s: angle to the nearest zipper face, degrees" % name)
        print("| method | mean | median | faces |")
        print("|---|---|---|---|")
        for m in methods:
            print("| %s%s | %.2f | %.2f | %d |" % (
                m, " (%s)" % r[m]["setting"] if r[m]["setting"] else "", r[m]["theta"],
                r[m]["median"], r[m]["faces"]))
        print()
    panels = [n for n, r in results.items() if r["kind"] == "panel"]
    if panels:
        print("Synthetic panel: theta / curvature noise (x 1000)")
        print("| level | " + " | ".join(methods) + " |")
        print("|---|" + "---|" * len(methods))
        for name in panels:
            r = results[name]
            print("| %s | " % name + " | ".join(
                "%.2f / %.1f" % (r[m]["theta"], 1000 * r[m]["curv"]) for m in methods) + " |")
        print()


if __name__ == "__main__":
    main()
