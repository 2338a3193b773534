"""The plugin in an MPI pvbatch session (paraview.simple, the script runs on rank 0, the data on
every rank): the README pipeline RedistributeDataSet (or D3) -> Extract Surface -> Ghost Cells ->
Polynomial Smoothing gives the answer of the same filter on the undistributed surface (all of it
on rank 0).

Run: mpirun -np N pvbatch TestDistributedPlugin.py --plugin <PolySmooth.so> --data <Data dir>
       [--split RedistributeDataSet|D3]
(RedistributeDataSet needs LD_PRELOAD=<build>/lib/libPolySmoothExpatFix.so on Debian 12.)

The same in a client-server session: `pvpython TestDistributedPlugin.py --server "mpiexec|...|
pvserver" ...` starts that command (arguments separated by '|') on a port the system picks and a
connection id, connects to it, loads the plugin on the server, checks, disconnects and stops the
server.
"""
import argparse
import atexit
import os
import random
import re
import signal
import subprocess
import threading
import time

import numpy as np
from paraview import servermanager
from paraview.simple import (Connect, D3, Disconnect, ExtractSurface, GenerateGlobalIds,
                             GhostCellsGenerator, LoadPlugin, RedistributeDataSet,
                             XMLPolyDataReader)
from paraview.modules.vtkRemotingCore import vtkRemotingCoreConfiguration
from vtkmodules.util.numpy_support import vtk_to_numpy

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--split", choices=("RedistributeDataSet", "D3"), default="RedistributeDataSet")
parser.add_argument("--server", help="pvserver command line, arguments separated by '|'")
args, _ = parser.parse_known_args()


# By address: a minimal root (a CI container) may have no /etc/hosts to resolve "localhost".
LOOPBACK = "127.0.0.1"


def start_server(command):
    """The server listening on a port of the system's choosing (--server-port=0; pvserver prints
    the port it got); returns the process, the port and the connection id."""
    connect_id = random.randint(1, 1 << 30)
    # pvpython initialised MPI as a singleton: its Open MPI variables would make the server's
    # mpiexec take itself for a child of this process and stop.
    environment = {k: v for k, v in os.environ.items()
                   if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    server = subprocess.Popen(
        command.split("|") + ["--server-port=0", "--connect-id=%d" % connect_id],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True,
        env=environment)
    ready = threading.Event()
    lines = []
    port = []

    def follow():
        for line in server.stdout:
            lines.append(line)
            if not STOPPING.is_set():  # not the report of the SIGTERM that ends it
                print("pvserver: " + line, end="", flush=True)
            found = re.search(r"Accepting connection\(s\): .*:(\d+)", line)
            if found:
                port.append(int(found.group(1)))
                ready.set()
    threading.Thread(target=follow, daemon=True).start()
    deadline = time.time() + 120
    while not ready.wait(0.2):
        if server.poll() is not None or time.time() > deadline:
            stop_server(server)
            raise RuntimeError("pvserver did not start: %s" % "".join(lines[-20:]))
    return server, port[0], connect_id


STOPPING = threading.Event()


def stop_server(server):
    STOPPING.set()
    if server.poll() is None:
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()


server = None
if args.server:
    server, port, connect_id = start_server(args.server)
    atexit.register(stop_server, server)  # on failures too
    vtkRemotingCoreConfiguration.GetInstance().SetConnectID(connect_id)
    Connect(LOOPBACK, port)
# On the server (the proxies' definitions come back to the client from there), or in pvbatch.
LoadPlugin(args.plugin, remote=server is not None, ns=globals())

ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
reader = XMLPolyDataReader(FileName=[args.data + "/panel_noisy.vtp"])
ids = GenerateGlobalIds(Input=reader)
split_filter = RedistributeDataSet if args.split == "RedistributeDataSet" else D3
distributed = GhostCellsGenerator(Input=ExtractSurface(Input=split_filter(Input=ids)))
# Double output: RedistributeDataSet turns the float points into double ones, and "same as
# input" would then compare double positions with float ones.
settings = dict(Preset="Paper", StartWidth=3, EndWidth=2, NumberOfIterations=3,
                OutputPointsPrecision="Double")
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
if ranks < 2:
    failures.append("the session has %d data partition(s): nothing was distributed" % ranks)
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
    print("plugin on %d ranks split by %s: max difference %.3g edges" % (ranks, args.split, worst),
          flush=True)
    if not worst <= 1e-9:
        failures.append("positions differ by %.3g edges" % worst)
if abs(edge - edge_split) > 1e-12 * edge:
    failures.append("MeanEdgeLength %r and %r" % (edge, edge_split))
unmoved = [p.GetPropertyValue("NumberOfUnmovedVertices") for p in (whole, split)]
if unmoved[0] != unmoved[1]:
    failures.append("NumberOfUnmovedVertices %s" % unmoved)
print("unmoved %s" % unmoved, flush=True)
if server is not None:
    Disconnect()
if failures:
    raise RuntimeError("; ".join(failures))
