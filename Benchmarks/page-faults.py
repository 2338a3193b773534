"""Minor page faults and wall time of zero- and one-iteration runs of the smoothing filter.

    PYTHONPATH=build/lib/python3/dist-packages VTK_SMP_BACKEND_IN_USE=STDThread \
        /usr/bin/python3 Benchmarks/page-faults.py [--threads N] [--runs N]

On the 100k-vertex panel of PolySmoothBenchmark (vtkSyntheticPanelSource 365 x 274, noise 0.05),
order 3, width 3, no erosion: each run's minor faults (getrusage), the median over the runs, and
the fastest wall time. A fresh 4 KiB page costs a fault; a fresh 2 MiB huge page costs one.
"""
import argparse
import resource
import statistics
import time

from vtkmodules.vtkCommonCore import vtkSMPTools

import polysmooth

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--threads", type=int, default=1)
parser.add_argument("--runs", type=int, default=12)
args = parser.parse_args()

source = polysmooth.vtkSyntheticPanelSource()
source.SetResolution(365, 274)
source.SetNoiseLevel(0.05)
source.Update()
mesh = source.GetOutput()
vtkSMPTools.Initialize(args.threads)

for iterations in (0, 1):
    faults, seconds = [], []
    for _ in range(args.runs):
        smoother = polysmooth.vtkPolynomialSmoothingFilter()
        smoother.SetInputData(mesh)
        smoother.SetPolynomialOrder(3)
        smoother.SetWidth(3)
        smoother.SetErosionAngle(180.0)
        smoother.SetNumberOfIterations(iterations)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        start = time.perf_counter()
        smoother.Update()
        seconds.append(time.perf_counter() - start)
        faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
    print(f"{iterations} iteration(s), {args.threads} thread(s): minor faults a run median "
          f"{statistics.median(faults):.0f} (min {min(faults)}, max {max(faults)}), "
          f"fastest {min(seconds):.4f} s of {args.runs} runs")
