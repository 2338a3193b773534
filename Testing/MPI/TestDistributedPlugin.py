"""The plugin in an MPI pvbatch session (paraview.simple, the script runs on rank 0, the data on
every rank): the README pipeline D3 -> Extract Surface -> Ghost Cells -> Polynomial Smoothing
gives the answer of the same filter on the undistributed surface (all of it on rank 0).

Run: mpirun -np N pvbatch TestDistributedPlugin.py --plugin <PolySmooth.so> --data <Data dir>
"""
import argparse

import numpy as np
from paraview import servermanager
from paraview.simple import (D3, ExtractSurface, GenerateGlobalIds, GhostCellsGenerator,
                             LoadPlugin, XMLPolyDataReader)
from vtkmodules.util.numpy_support import vtk_to_numpy

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, ns=globals())

ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
reader = XMLPolyDataReader(FileName=[args.data + "/panel_noisy.vtp"])
ids = GenerateGlobalIds(Input=reader)
distributed = GhostCellsGenerator(Input=ExtractSurface(Input=D3(Input=ids)))
settings = dict(StartWidth=3, EndWidth=2, NumberOfIterations=3)
whole = PolynomialSmoothing(Input=ids, **settings)  # noqa: F821 (from the plugin)
split = PolynomialSmoothing(Input=distributed, **settings)  # noqa: F821


def owned(proxy):
    data = servermanager.Fetch(proxy)
    ghost = data.GetPointData().GetArray("vtkGhostType")
    keep = np.ones(data.GetNumberOfPoints(), bool) if ghost is None else (
        vtk_to_numpy(ghost) & 1) == 0
    gid = vtk_to_numpy(data.GetPointData().GetGlobalIds())[keep]
    xyz = vtk_to_numpy(data.GetPoints().GetData())[keep].astype(float)
    order = np.argsort(gid)
    edge = data.GetFieldData().GetArray("MeanEdgeLength").GetValue(0)
    return gid[order], xyz[order], edge


failures = []
for proxy in (whole, split):
    proxy.UpdatePipeline()
    proxy.UpdatePropertyInformation()
gw, xw, edge = owned(whole)
gs, xs, edge_split = owned(split)
if not np.array_equal(gw, gs) or len(np.unique(gs)) != 50052:
    failures.append("owned points differ: %d and %d (%d distinct)"
                    % (len(gw), len(gs), len(np.unique(gs))))
else:
    worst = float(np.max(np.abs(xw - xs))) / edge
    print("plugin on %d ranks: max difference %.3g edges" % (ranks, worst), flush=True)
    if not worst <= 1e-9:
        failures.append("positions differ by %.3g edges" % worst)
if abs(edge - edge_split) > 1e-12 * edge:
    failures.append("MeanEdgeLength %r and %r" % (edge, edge_split))
unmoved = [p.GetPropertyValue("NumberOfUnmovedVertices") for p in (whole, split)]
if unmoved[0] != unmoved[1]:
    failures.append("NumberOfUnmovedVertices %s" % unmoved)
print("unmoved %s" % unmoved, flush=True)
if failures:
    raise RuntimeError("; ".join(failures))
