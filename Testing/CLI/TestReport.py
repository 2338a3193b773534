"""The report: the default run without INPUT smooths the bundled sample into
polysmooth-output/ with report.html and its images at the default size, one image matches the
committed baseline, and the report options (--image-size, --view, --curvature, --stripes,
--iterations 0) do what they say. Needs a display: CTest runs it under xvfb-run.

The baseline, Testing/Data/Baseline/polysmooth_report_displacement.png, depends on the
smoothing's numbers: after an intended change, run the test once with
POLYSMOOTH_UPDATE_BASELINES=1 in the environment, look at the new image, and commit it."""
import os
import re
import shutil

import numpy as np
import polysmooth
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from polysmooth_cli_testing import Checker, arguments, read_mesh, run

IMAGES = ("shaded.png", "curvature.png", "reflection.png", "displacement.png", "convergence.png")
# vtkImageDifference's thresholded error of the displacement map against the baseline (the Auto
# preset's). The same run gives 0; the paper preset's smoothing gives 404, Auto with the narrow
# kernel only (sigma 1.5) 50.
THRESHOLD = 1.0


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def image_size(path):
    dimensions = read_png(path).GetDimensions()
    return dimensions[0], dimensions[1]


def compare_to_baseline(check, produced, baseline, temporary):
    if os.environ.get("POLYSMOOTH_UPDATE_BASELINES") == "1":
        # After an intended change of the smoothing or the rendering: look at the image first.
        shutil.copyfile(produced, baseline)
        print("baseline updated: %s (from %s)" % (baseline, produced))
        return
    if not os.path.isfile(baseline):
        check.expect(False, "no baseline %s; the image produced is %s" % (baseline, produced))
        return
    difference = vtkImageDifference()
    difference.SetInputData(read_png(produced))
    difference.SetImageData(read_png(baseline))
    difference.Update()
    error = difference.GetThresholdedError()
    print("image error against the baseline: %g (threshold %g)" % (error, THRESHOLD))
    if not check.expect(error <= THRESHOLD, "%s differs from the baseline %s: error %g > %g" % (
            produced, baseline, error, THRESHOLD)):
        name = os.path.splitext(os.path.basename(baseline))[0]
        kept = os.path.join(temporary, name + ".png")
        shutil.copyfile(produced, kept)
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(temporary, name + ".diff.png"))
        writer.SetInputConnection(difference.GetOutputPort())
        writer.Write()
        print("the image produced is kept as %s, the difference as %s.diff.png" % (
            kept, os.path.join(temporary, name)))


def table_row(html, name):
    """The numbers of the report's table row whose header is @p name."""
    match = re.search(r"<tr><th>%s</th>(.*?)</tr>" % re.escape(name), html)
    return [float(v) for v in re.findall(r'<td class="n">([-+0-9.eE]+)', match.group(1))] \
        if match else []


def check_default_run(check, args):
    """`polysmooth` alone, in an empty folder."""
    cwd = os.path.join(args.work, "default")
    os.makedirs(cwd)
    code, out, err = run(args.polysmooth, [], cwd)
    check.expect(code == 0, "the default run failed (%d): %s" % (code, err))
    folder = os.path.join(cwd, "polysmooth-output")
    for name in ("panel_smoothed.vtp", "report.html", "convergence.csv") + IMAGES:
        check.expect(os.path.isfile(os.path.join(folder, name)), "the default run wrote no " + name)
    if not os.path.isfile(os.path.join(folder, "report.html")):
        return
    for name in IMAGES:
        size = image_size(os.path.join(folder, name))
        check.expect(size == (800, 600), "%s is %dx%d, expected the default 800x600" % (
            (name,) + size))
    check.expect("report: " in out and "report.html" in out, "the report was not announced")

    smoothed = read_mesh(os.path.join(folder, "panel_smoothed.vtp"))
    check.expect(smoothed.GetNumberOfPoints() == 50052, "the sample was not smoothed")
    with open(os.path.join(folder, "report.html")) as stream:
        html = stream.read()
    for name in IMAGES + ("convergence.csv",):
        check.expect('src="%s"' % name in html or 'href="%s"' % name in html,
                     "report.html does not show " + name)
    # The default run is the Auto preset's: the report names what it chose.
    for name in ("Estimated noise", "Branch kept", "Residual covariance (smooth, sharp)",
                 "Residual energy (smooth, sharp)"):
        check.expect("<th>%s</th>" % name in html, "report.html does not give " + name)
    check.expect("<th>Preset</th><td>auto" in html, "report.html does not name the auto preset")
    check.expect("<th>Branch kept</th><td>smooth" in html,
                 "the sample (a smooth panel) does not keep the smooth branch")
    # The figures shown are those of the smoothing: the mean displacement of the report is the
    # last row of the convergence table, and the noise-free twin measures the improvement.
    with open(os.path.join(folder, "convergence.csv")) as stream:
        rows = [line.strip().split(",") for line in stream]
    header, last = rows[0], [float(v) for v in rows[-1]]
    check.expect(len(rows) == 6, "convergence.csv has %d rows, expected the smooth branch's 5 "
                 "iterations" % (len(rows) - 1))
    mean = last[header.index("MeanDisplacement")]
    shown = table_row(html, "Mean displacement")
    check.expect(shown and abs(shown[0] - mean) <= 1e-3 * mean,
                 "report.html shows a mean displacement of %s, the table %g" % (shown, mean))
    rms = table_row(html, "RMS distance")
    noise = 0.05 * 1.7976702633132875  # the sample's noise: 0.05 mean edge lengths
    check.expect(len(rms) == 2 and abs(rms[0] - noise) < 0.02 * noise,
                 "the input's RMS distance to the clean panel is %s, expected the noise %g" % (
                     rms, noise))
    check.expect(len(rms) == 2 and rms[1] < 0.8 * rms[0],
                 "smoothing did not bring the panel closer to the clean one: %s" % rms)

    compare_to_baseline(check, os.path.join(folder, "displacement.png"),
                        os.path.join(args.baseline_dir, "polysmooth_report_displacement.png"),
                        args.work)


def check_options(check, args):
    """A small panel, the report options."""
    source = polysmooth.vtkSyntheticPanelSource()
    source.SetResolution(41, 31)
    source.SetNoiseLevel(0.05)
    panel = os.path.join(args.work, "small.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()
    writer.SetFileName(panel)
    writer.SetInputConnection(source.GetOutputPort())
    writer.Write()

    reports = {}
    for name, options in (
            ("top", ["--image-size", "320x240", "--view", "0,0,-1", "--preset", "paper",
                     "--iterations", "2"]),
            ("oblique", ["--image-size", "320x240", "--view", "1,1,-1", "--preset", "paper",
                         "--iterations", "2",
                         "--curvature", "fitted", "--stripes", "10"]),
            ("none", ["--image-size", "200x400", "--preset", "paper", "--iterations", "0"])):
        folder = os.path.join(args.work, name)
        code, out, err = run(args.polysmooth, [panel, "-o", os.path.join(args.work, name + ".ply"),
                                               "--report", folder, "-q"] + options, args.work)
        if not check.expect(code == 0, "`%s` failed (%d): %s" % (" ".join(options), code, err)):
            continue
        with open(os.path.join(folder, "report.html")) as stream:
            reports[name] = stream.read()
        expected = (320, 240) if name != "none" else (200, 400)
        for image in IMAGES:
            path = os.path.join(folder, image)
            if name == "none" and image == "convergence.png":
                check.expect(not os.path.exists(path), "--iterations 0 drew a convergence graph")
                continue
            if check.expect(os.path.isfile(path), "`%s` wrote no %s" % (name, image)):
                check.expect(image_size(path) == expected, "%s/%s is %s, expected %s" % (
                    name, image, image_size(path), expected))
    if len(reports) == 3:
        check.expect("No iteration was run" in reports["none"],
                     "the report of --iterations 0 does not say that no iteration ran")
        check.expect("quadric fit" in reports["oblique"] and "1-ring" in reports["top"],
                     "the curvature method is not reported")
        check.expect("(10 stripes" in reports["oblique"], "--stripes 10 is not reported")
        # --view changes the picture.
        a = vtk_to_numpy(read_png(os.path.join(args.work, "top", "displacement.png"))
                         .GetPointData().GetScalars())
        b = vtk_to_numpy(read_png(os.path.join(args.work, "oblique", "displacement.png"))
                         .GetPointData().GetScalars())
        check.expect(np.mean(a != b) > 0.05, "--view did not change the displacement image")


def main():
    args = arguments({"--baseline-dir": "Testing/Data/Baseline"})
    check = Checker("PolySmooth::CLI::Report")
    check_default_run(check, args)
    check_options(check, args)
    check.finish()


if __name__ == "__main__":
    main()
