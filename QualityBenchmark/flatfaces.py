#!/usr/bin/env python3
"""Where on the development set a method's face-normal error lies: flat faces and the others.

A face is flat when, on the clean mesh, each of its vertices has all its faces within ANGLE
degrees (default 1) of their mean normal. For every noisy file of ../shared/data/devset/ the
script smooths the file with the method (a preset of vtkPolynomialSmoothingFilter, Auto by
default, or VTK's windowed sinc at pass band 0.1, 20 iterations) and prints theta (the mean
angle in degrees between each face's normal and the clean face's, as in devset.py) over all
faces, over the flat ones and over the others. Noise that a smoothing leaves at scales wider
than an edge shows on the flat faces first. It asserts nothing.

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 QualityBenchmark/flatfaces.py \\
      --data ../shared/data [--method auto|robust|paper|sinc] [--angle DEG] [--only NAME]...
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import devset  # noqa: E402 (the benchmark's readers, measures and VTK runs)


def flat_faces(xyz, tris, angle):
    """True for the faces whose three vertices have every face within angle of their mean."""
    normals, _ = devset.face_normals(xyz, tris)
    n = len(xyz)
    mean = np.zeros((n, 3))
    for k in range(3):
        np.add.at(mean, tris[:, k], normals)
    mean /= np.maximum(np.linalg.norm(mean, axis=1), 1e-300)[:, None]
    worst = np.ones(n)
    for k in range(3):
        np.minimum.at(worst, tris[:, k], np.sum(normals * mean[tris[:, k]], axis=1))
    flat_vertex = worst > np.cos(np.radians(angle))
    return np.all(flat_vertex[tris], axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="the shared data folder")
    parser.add_argument("--method", default="auto", choices=["auto", "robust", "paper", "sinc"])
    parser.add_argument("--angle", type=float, default=1.0, help="degrees (default 1)")
    parser.add_argument("--only", action="append", default=[], help="part of a file name")
    args = parser.parse_args()
    with open(os.path.join(args.data, "devset", "index.json")) as f:
        index = json.load(f)
    if args.method == "sinc":
        run = devset.sinc_run(0.1)
    else:
        run = devset.settings_of(args.method)[0][1]
    print("| file | flat faces | theta all | theta flat | theta others |")
    print("|---|---:|---:|---:|---:|")
    for mesh in sorted(index):
        entry = index[mesh]
        for noise in sorted(entry["noisy"]):
            case = devset.DevsetCase(args.data, mesh, noise, entry)
            if args.only and not any(o in case.name for o in args.only):
                continue
            flat = flat_faces(devset.points_of(case.clean), case.tris, args.angle)
            out = devset.points_of(run(case.noisy))
            normals, _ = devset.face_normals(out, case.tris)
            theta = devset.angle_deg(normals, case.clean_normals)
            cells = [theta.mean(), theta[flat].mean() if flat.any() else float("nan"),
                     theta[~flat].mean() if (~flat).any() else float("nan")]
            print("| %s | %.1f %% | %s |" % (case.name, 100.0 * flat.mean(),
                                             " | ".join("%.2f" % c for c in cells)), flush=True)


if __name__ == "__main__":
    main()
