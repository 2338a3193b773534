"""What the plugin tests share: their command line, loading the plugin, counting failures.

Every script is run as `<pvpython|pvbatch> Script.py --plugin <PolySmooth.so> --data <Data/>
--baseline <Baseline/> --temp <Testing/Temporary>` (see CMakeLists.txt), with the build tree's
`polysmooth` package on PYTHONPATH.
"""
import argparse
import math
import sys


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True, help="path of PolySmooth.so")
    parser.add_argument("--data", required=True, help="the repository's Data/ folder")
    parser.add_argument("--baseline", help="folder of the baseline images")
    parser.add_argument("--temp", help="where images of failing comparisons are left")
    parser.add_argument("--label", default="", help="interpreter name, for output file names")
    # pvbatch passes its own options (e.g. --force-offscreen-rendering) on to the script.
    args, _ = parser.parse_known_args()
    return args


def load_plugin(path):
    """Loads the plugin the way a user does from pvpython: its proxies then exist, and
    paraview.simple has their functions (import them after this call)."""
    from paraview import servermanager
    from paraview.simple import LoadPlugin

    LoadPlugin(path)
    pxm = servermanager.ProxyManager()
    if pxm.SMProxyManager.GetProxyDefinition("filters", "PolynomialSmoothing") is None:
        print("FAILED: the plugin %s did not define PolynomialSmoothing" % path)
        sys.exit(1)


class Checker:
    """Collects failed expectations, prints each, and gives the exit code."""

    def __init__(self, name):
        self.name = name
        self.failures = 0

    def expect(self, condition, what):
        if not condition:
            self.failures += 1
            print("%s: FAILED: %s" % (self.name, what))
        return condition

    def near(self, value, expected, tolerance, what):
        ok = abs(value - expected) <= tolerance
        if not ok:
            self.failures += 1
            print("%s: FAILED: %s: %.12g, expected %.12g +- %.3g"
                  % (self.name, what, value, expected, tolerance))
        return ok

    def info(self, what):
        print("%s: %s" % (self.name, what))

    def exit(self):
        """Ends the session, then the process with 0 when every expectation held. Exiting with
        render views still alive makes pvpython crash on its way out under X."""
        from paraview.simple import Disconnect

        if self.failures:
            print("%s: %d failure(s)" % (self.name, self.failures))
        sys.stdout.flush()
        Disconnect()
        sys.exit(1 if self.failures else 0)


def is_nan(value):
    return isinstance(value, float) and math.isnan(value)
