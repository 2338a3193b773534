"""The installed plugin: `cmake --install` into a fresh prefix, then a pvpython that knows nothing of
the build tree (no PYTHONPATH) loads it three ways, each in its own process:
  - LoadPlugin("<prefix>/<plugin dir>/PolySmooth/PolySmooth.so");
  - LoadDistributedPlugin("PolySmooth") with PV_PLUGIN_CONFIG_FILE=<prefix>/<plugin dir>/polysmooth.plugins.xml;
  - nothing at all with PV_PLUGIN_PATH=<prefix>/<plugin dir>/PolySmooth (loaded at start-up);
and runs Synthetic Panel -> Polynomial Smoothing with the libraries of the prefix.

Run as `pvpython TestPluginInstall.py --cmake <cmake> --build <build> --work <folder>
--plugin-subdir <lib/paraview-X.Y/plugins> --pvpython <pvpython>`.
"""
import argparse
import ast
import os
import shutil
import subprocess
import sys

from plugin_testing import Checker

parser = argparse.ArgumentParser(description=__doc__)
for option in ("--cmake", "--build", "--work", "--plugin-subdir", "--pvpython"):
    parser.add_argument(option, required=True)
args, _ = parser.parse_known_args()
check = Checker("TestPluginInstall")

shutil.rmtree(args.work, ignore_errors=True)
prefix = os.path.join(args.work, "prefix")
install = subprocess.run([args.cmake, "--install", args.build, "--prefix", prefix],
                         capture_output=True, text=True)
if not check.expect(install.returncode == 0, "cmake --install: %s" % install.stderr):
    sys.exit(1)
plugins = os.path.join(prefix, args.plugin_subdir)
library = os.path.join(plugins, "PolySmooth", "PolySmooth.so")
config = os.path.join(plugins, "polysmooth.plugins.xml")
for path in (library, config):
    check.expect(os.path.isfile(path), "installed: " + path)

# The child: load as told, run a tiny pipeline, print where the module library came from.
CHILD = """
import sys
import paraview.simple as simple
how = sys.argv[1]
if how == "LoadPlugin":
    simple.LoadPlugin(sys.argv[2])
elif how == "LoadDistributedPlugin":
    simple.LoadDistributedPlugin("PolySmooth")
panel = simple.SyntheticPanel(Resolution=[30, 20], NoiseLevel=0.05)
smooth = simple.PolynomialSmoothing(Input=panel, Preset="Paper", NumberOfIterations=2)
smooth.UpdatePipeline()
smooth.UpdatePropertyInformation()
print("iterations", smooth.GetPropertyValue("NumberOfIterationsRun"))
print("libraries", sorted({line.split()[-1] for line in open("/proc/self/maps")
                          if "PolySmooth" in line.split()[-1]}))
"""
base = {k: v for k, v in os.environ.items()
        if k not in ("PYTHONPATH", "PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE")}
real_prefix = os.path.realpath(prefix)
for how, extra in (("LoadPlugin", {}),
                   ("LoadDistributedPlugin", {"PV_PLUGIN_CONFIG_FILE": config}),
                   ("PV_PLUGIN_PATH", {"PV_PLUGIN_PATH": os.path.dirname(library)})):
    run = subprocess.run([args.pvpython, "-c", CHILD, how, library], capture_output=True,
                         text=True, env=dict(base, **extra), cwd=args.work)
    lines = run.stdout.splitlines()
    check.expect(run.returncode == 0 and "iterations 2" in lines,
                 "%s: the installed plugin smooths (%d)\n%s%s"
                 % (how, run.returncode, run.stdout, run.stderr))
    used = [ast.literal_eval(line[len("libraries "):]) for line in lines
            if line.startswith("libraries ")]
    names = {os.path.basename(path).split(".")[0] for path in (used[0] if used else [])}
    check.expect(used and {"PolySmooth", "libPolySmoothFilters"} <= names and
                 all(path.startswith(real_prefix + "/") for path in used[0]),
                 "%s: the plugin and the module come from the prefix: %s" % (how, used))
check.exit()
