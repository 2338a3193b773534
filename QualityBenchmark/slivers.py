"""Where the Block's face-normal error comes from: its slivers and its crease vertices.

The shared block.off has thin strips of sliver triangles along its creases, whose clean normals
are set by offsets far below an edge length. This script noises the Block along its clean
angle-weighted vertex normals (numpy's generator, its own seed: not the quality benchmark's
noise), smooths it with the robust preset and prints the mean face-normal error of the slivers
(altitude below 0.05 mean edge lengths) and of the other faces, and the slivers' altitude before
and after; then the other faces that touch a crease vertex (an end of a clean edge of dihedral
angle above 15 degrees) and those that do not, and the crease vertices left more than 0.3 mean
edge lengths off the clean plane of one of their faces (noise along a crease vertex's diagonal
normal that the update took out along one side only) with the error of the faces around them.
Before that it prints how well a sliver's normal can be guessed at all from the clean normals
of the faces around it (the normalised sum of the means of their clusters, 20 degrees apart): a
bound that no smoothing of the noisy mesh can beat on average. It asserts nothing.

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 QualityBenchmark/slivers.py \\
      ../shared/data/block.off [LEVEL ...]
"""
import sys

import numpy as np
import polysmooth
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def read_off(path):
    words = open(path).read().split()
    nv, nf = int(words[1]), int(words[2])
    points = np.array(words[4:4 + 3 * nv], float).reshape(nv, 3)
    faces = np.array(words[4 + 3 * nv:4 + 3 * nv + 4 * nf], int).reshape(nf, 4)
    if (faces[:, 0] != 3).any():
        sys.exit("only triangles are read")
    return points, faces[:, 1:]


def face_normals(points, faces):
    cross = np.cross(points[faces[:, 1]] - points[faces[:, 0]],
                     points[faces[:, 2]] - points[faces[:, 0]])
    length = np.linalg.norm(cross, axis=1)
    return cross / np.maximum(length, 1e-300)[:, None], length / 2


def altitudes(points, faces):
    _, area = face_normals(points, faces)
    longest = np.max([np.linalg.norm(points[faces[:, (k + 1) % 3]] - points[faces[:, k]], axis=1)
                      for k in range(3)], axis=0)
    return 2 * area / longest


def polydata(points, faces):
    mesh = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=1))
    mesh.SetPoints(vtk_points)
    cells = vtkCellArray()
    connectivity = np.hstack([np.full((len(faces), 1), 3), faces]).ravel().astype(np.int64)
    cells.SetCells(len(faces), numpy_to_vtkIdTypeArray(connectivity, deep=1))
    mesh.SetPolys(cells)
    return mesh


def main():
    points, faces = read_off(sys.argv[1])
    levels = [float(a) for a in sys.argv[2:]] or [0.1, 0.4]
    normals, _ = face_normals(points, faces)
    # The faces of each edge (a sorted pair of point ids), in face order.
    edge_faces = {}
    for f, face in enumerate(faces):
        for k in range(3):
            edge_faces.setdefault(tuple(sorted((face[k], face[(k + 1) % 3]))), []).append(f)
    edges = np.array(sorted(edge_faces))
    edge = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean()
    # Angle-weighted vertex normals of the clean mesh: the directions of the noise.
    vertex_normals = np.zeros_like(points)
    for k in range(3):
        e1 = points[faces[:, (k + 1) % 3]] - points[faces[:, k]]
        e2 = points[faces[:, (k + 2) % 3]] - points[faces[:, k]]
        angle = np.arctan2(np.linalg.norm(np.cross(e1, e2), axis=1), (e1 * e2).sum(1))
        np.add.at(vertex_normals, faces[:, k], angle[:, None] * normals)
    vertex_normals /= np.linalg.norm(vertex_normals, axis=1)[:, None]
    clean_altitude = altitudes(points, faces)
    sliver = clean_altitude < 0.05 * edge
    print("%d of %d faces are slivers; their median altitude %.4f mean edge lengths"
          % (sliver.sum(), len(faces), np.median(clean_altitude[sliver]) / edge))
    point_faces = [[] for _ in range(len(points))]
    for f, face in enumerate(faces):
        for v in face:
            point_faces[v].append(f)
    guess = []
    for f in np.flatnonzero(sliver):
        around = sorted({g for v in faces[f] for g in point_faces[v] if not sliver[g]})
        clusters = []
        for g in around:
            for cluster in clusters:
                if np.dot(cluster[0], normals[g]) > np.cos(np.radians(20.0)):
                    cluster.append(normals[g])
                    break
            else:
                clusters.append([normals[g]])
        means = [np.mean(c, axis=0) for c in clusters]
        bisector = np.sum([m / np.linalg.norm(m) for m in means], axis=0)
        bisector /= np.linalg.norm(bisector)
        guess.append(np.degrees(np.arccos(np.clip(np.dot(bisector, normals[f]), -1.0, 1.0))))
    guess = np.array(guess)
    print("sliver normals guessed from the clean normals around them: %.1f degrees off on average "
          "(median %.1f; %d more than 90 off: slivers folded in the clean mesh); at that error "
          "the slivers alone would add %.2f degrees to the mean over all faces"
          % (guess.mean(), np.median(guess), (guess > 90).sum(), guess.sum() / len(faces)))
    # Crease vertices: the ends of clean edges whose dihedral angle is above 15 degrees.
    crease = np.zeros(len(points), bool)
    for (a, b), around in edge_faces.items():
        if len(around) == 2 and np.dot(normals[around[0]], normals[around[1]]) < np.cos(
                np.radians(15.0)):
            crease[[a, b]] = True
    touches = crease[faces].any(axis=1)
    random = np.random.default_rng(7)
    for level in levels:
        noisy = points + vertex_normals * (level * edge * random.standard_normal(len(points)))[:, None]
        smoother = polysmooth.vtkPolynomialSmoothingFilter()
        smoother.SetPresetToRobust()
        smoother.SetInputData(polydata(noisy, faces))
        smoother.Update()
        smoothed = vtk_to_numpy(smoother.GetOutput().GetPoints().GetData()).astype(float)
        result, _ = face_normals(smoothed, faces)
        error = np.degrees(np.arccos(np.clip((normals * result).sum(1), -1.0, 1.0)))
        print("noise %.2f: error all %.2f, slivers %.2f, others %.2f degrees; sliver altitude "
              "after %.4f (median), %d slivers turned over (error above 90)"
              % (level, error.mean(), error[sliver].mean(), error[~sliver].mean(),
                 np.median(altitudes(smoothed, faces)[sliver]) / edge, (error[sliver] > 90).sum()))
        near = ~sliver & touches
        print("  others touching a crease vertex: %d faces, error %.2f; not touching one: %d, %.2f"
              % (near.sum(), error[near].mean(), (~sliver & ~touches).sum(),
                 error[~sliver & ~touches].mean()))
        off = np.zeros(len(points), bool)
        for v in np.flatnonzero(crease):
            for f in point_faces[v]:
                if not sliver[f] and abs(np.dot(normals[f], smoothed[v] - points[faces[f][0]])) > \
                        0.3 * edge:
                    off[v] = True
        around = off[faces].any(axis=1)
        print("  %d of %d crease vertices left more than 0.3 edge off a plane of theirs; the %d "
              "faces around them: error %.1f, %.2f degrees of the mean over all faces"
              % (off.sum(), crease.sum(), around.sum(), error[around].mean(),
                 error[around].sum() / len(faces)))


if __name__ == "__main__":
    main()
