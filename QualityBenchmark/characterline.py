#!/usr/bin/env python3
"""The character line of the synthetic panel, and the creases of the development set's CAD parts.

Panel (vtkSyntheticPanelSource at its defaults, the sample's panel; NoiseLevel 0.05 is
Data/panel_noisy.vtp): for each noise level and method, in bands of the distance to the
character line (the source's DistanceToCharacterLine, in mean edge lengths: 0 to 1, 1 to 2,
2 to 4, and everything), the mean distance of the vertices to the clean panel (mean edge
lengths) and theta, the mean angle between each face's normal and the clean face's (faces by the
mean of their vertices' distances).

CAD parts (block, casting, fandisk, twirl): theta on the faces within two clean mean edge lengths
of a sharp edge of the clean mesh (an edge whose two faces' normals differ by more than 30
degrees), and on the others.

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 QualityBenchmark/characterline.py \
      --data ../shared/data [--method auto]... [--level 0.05]... [--no-devset]

Asserts nothing; prints tables.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import devset  # noqa: E402 (the measures and the methods of the quality benchmark)
import polysmooth  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402

METHODS = ["noisy", "paper", "robust", "auto", "sinc"]
BANDS = [(0.0, 1.0), (1.0, 2.0), (2.0, 4.0), (0.0, float("inf"))]
LEVELS = [0.05, 0.1, 0.2, 0.3, 0.4, 0.5]
CAD = ["block", "casting", "fandisk", "twirl"]


def panel(level):
    source = polysmooth.vtkSyntheticPanelSource()
    source.SetNoiseLevel(level)
    source.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(source.GetOutput())
    line = vtk_to_numpy(mesh.GetPointData().GetArray("DistanceToCharacterLine")).astype(float)
    edge = mesh.GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
    mesh.GetPointData().Initialize()
    return mesh, np.abs(line) / edge, edge


def run(method, mesh):
    """One setting a method, not the best of a sweep: windowed sinc at pass band 0.1 (its
    better one on the panel), the others as devset.py has them."""
    settings = devset.settings_of(method)
    if method == "sinc":
        settings = [s for s in settings if s[0] == "pass band 0.1"]
    return settings[0][1](mesh)


def panel_table(methods, levels):
    clean, line, edge = panel(0.0)
    tris = devset.triangles_of(clean)
    clean_normals, _ = devset.face_normals(devset.points_of(clean), tris)
    face_line = line[tris].mean(axis=1)
    print("Panel: vertex distance to the clean panel (mean edge lengths) / theta (degrees), by "
          "distance to the character line (mean edge lengths)")
    print("| level | method | " + " | ".join(
        ("%g to %g" % b) if np.isfinite(b[1]) else "all" for b in BANDS) + " |")
    print("|---|---|" + "---|" * len(BANDS))
    for level in levels:
        noisy, _, _ = panel(level)
        for method in methods:
            out = run(method, noisy)
            xyz = devset.points_of(out)
            distance = devset.distances_to(out, clean) / edge
            normals, _ = devset.face_normals(xyz, tris)
            theta = devset.angle_deg(normals, clean_normals)
            cells = []
            for low, high in BANDS:
                v = (line >= low) & (line < high)
                f = (face_line >= low) & (face_line < high)
                cells.append("%.3f / %.2f" % (distance[v].mean(), theta[f].mean()))
            print("| %g | %s | %s |" % (level, method, " | ".join(cells)))
        sys.stdout.flush()


def sharp_faces(clean, edge, angle=30.0, reach=2.0):
    """Faces of @p clean within @p reach mean edge lengths of a sharp edge (by centroid)."""
    xyz = devset.points_of(clean)
    tris = devset.triangles_of(clean)
    normals, _ = devset.face_normals(xyz, tris)
    edges = {}
    for f, t in enumerate(tris):
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edges.setdefault((min(a, b), max(a, b)), []).append(f)
    sharp_points = set()
    cosine = np.cos(np.radians(angle))
    for (a, b), faces in edges.items():
        if len(faces) == 2 and np.dot(normals[faces[0]], normals[faces[1]]) < cosine:
            sharp_points.update((a, b))
    centroids = xyz[tris].mean(axis=1)
    if not sharp_points:
        return np.zeros(len(tris), dtype=bool)
    points = xyz[sorted(sharp_points)]
    near = np.zeros(len(tris), dtype=bool)
    for start in range(0, len(centroids), 2048):
        block = centroids[start:start + 2048]
        d2 = ((block[:, None, :] - points[None, :, :]) ** 2).sum(axis=2).min(axis=1)
        near[start:start + 2048] = d2 <= (reach * edge) ** 2
    return near


def devset_table(data, methods):
    with open(os.path.join(data, "devset", "index.json")) as f:
        index = json.load(f)
    print("CAD parts: theta (degrees) on the faces within 2 mean edge lengths of a sharp edge / "
          "on the others")
    print("| file | " + " | ".join(methods) + " |")
    print("|---|" + "---|" * len(methods))
    for mesh in CAD:
        if mesh not in index:
            continue
        for noise in sorted(index[mesh]["noisy"]):
            case = devset.DevsetCase(data, mesh, noise, index[mesh])
            near = sharp_faces(case.clean, case.edge)
            cells = []
            for method in methods:
                out = run(method, case.noisy)
                normals, _ = devset.face_normals(devset.points_of(out), case.tris)
                theta = devset.angle_deg(normals, case.clean_normals)
                cells.append("%.2f / %.2f" % (theta[near].mean(), theta[~near].mean()))
            print("| %s | %s |" % (case.name, " | ".join(cells)))
            sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    parser.add_argument("--method", action="append", choices=METHODS)
    parser.add_argument("--level", action="append", type=float)
    parser.add_argument("--no-devset", action="store_true")
    parser.add_argument("--no-panel", action="store_true")
    args = parser.parse_args()
    methods = args.method or METHODS
    start = time.time()
    if not args.no_panel:
        panel_table(methods, args.level or LEVELS)
        print()
    if not args.no_devset:
        devset_table(args.data, methods)
    print("\n(%.0f s)" % (time.time() - start))


if __name__ == "__main__":
    main()
