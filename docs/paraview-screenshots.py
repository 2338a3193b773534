"""Screenshots of the real paraview window for docs/paraview.md. paraview plays the GUI test's
events (Testing/Plugin/TestPluginGUI.xml: Tools > Manage Plugins > Load New, File > Open,
Filters > PolySmooth > Polynomial Smoothing, Apply, colour by FitResidual), stopping after a
given event, and the X screen is captured once the window has settled. From the repository
root, after a build against ParaView:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
        /usr/bin/python3 docs/paraview-screenshots.py [BUILD]

BUILD defaults to build/. Needs PIL with XCB (Debian's python3-pil) to read the screen. Writes
docs/images/paraview-plugins.png and docs/images/paraview-smoothing.png.
"""
import os
import subprocess
import sys
import tempfile
import time

from PIL import Image, ImageChops, ImageGrab

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build"))
PLUGIN = os.path.join(BUILD, "lib", "paraview-5.11", "plugins", "PolySmooth", "PolySmooth.so")
SAMPLE = os.path.join(ROOT, "Data", "panel_noisy.vtp")
EVENTS = os.path.join(ROOT, "Testing", "Plugin", "TestPluginGUI.xml")

# The Output Messages window that the smoothing's warning opens, closed for the picture.
CLOSE_MESSAGES = ('<pqevent object="pqClientMainWindow/outputWidgetDock/qt_dockwidget_closebutton"'
                  ' command="activate" arguments="" />')
# (image, the last event played: a substring of its line in TestPluginGUI.xml, events added)
SHOTS = (
    ("paraview-plugins.png", 'command="filesSelected" arguments="@POLYSMOOTH_PLUGIN_FILE@"', []),
    ("paraview-smoothing.png", 'arguments="FitResidual"', [CLOSE_MESSAGES]),
)


def events_until(last, added):
    """The GUI test's events up to and including the first line containing @p last, then
    @p added."""
    lines = open(EVENTS).read().replace("@POLYSMOOTH_PLUGIN_FILE@", PLUGIN) \
        .replace("@POLYSMOOTH_SAMPLE_FILE@", SAMPLE).splitlines()
    last = last.replace("@POLYSMOOTH_PLUGIN_FILE@", PLUGIN)
    kept = []
    for line in lines:
        if line.strip().startswith("<pqevent "):
            kept.append(line)
            if last in line:
                return "<?xml version=\"1.0\" ?>\n<pqevents>\n%s\n</pqevents>\n" % "\n".join(
                    kept + added)
    sys.exit("no event matches " + last)


def settled_screen(process, minimum=20.0, still=8, timeout=240.0):
    """The screen once it has not changed for @p still seconds, after at least @p minimum."""
    start = time.monotonic()
    previous, unchanged = None, 0
    while time.monotonic() - start < timeout:
        if process.poll() is not None:
            sys.exit("paraview ended early with %d" % process.returncode)
        time.sleep(1.0)
        screen = ImageGrab.grab(xdisplay=os.environ.get("DISPLAY")).convert("RGB")
        same = previous is not None and ImageChops.difference(screen, previous).getbbox() is None
        shown = screen.getbbox() is not None  # the bare Xvfb screen is black
        unchanged = unchanged + 1 if same and shown else 0
        previous = screen
        if unchanged >= still and time.monotonic() - start >= minimum:
            return screen
    sys.exit("the screen did not settle within %d s" % timeout)


def main():
    if not os.path.exists(PLUGIN):
        sys.exit("no plugin at %s: build against ParaView first" % PLUGIN)
    os.makedirs(os.path.join(HERE, "images"), exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        for image, last, added in SHOTS:
            script = os.path.join(work, image + ".xml")
            with open(script, "w") as out:
                out.write(events_until(last, added))
            # --dr: no user settings; no --exit: paraview stays open after the last event.
            process = subprocess.Popen(["paraview", "--dr", "--test-script=" + script],
                                       env=dict(os.environ, VTK_SMP_BACKEND_IN_USE="STDThread"),
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                screen = settled_screen(process)
            finally:
                process.terminate()
                process.wait()
            box = ImageChops.difference(screen, Image.new("RGB", screen.size)).getbbox()
            window = screen.crop(box) if box else screen
            path = os.path.join(HERE, "images", image)
            window.quantize(128).save(path, optimize=True)
            print("wrote %s (%d x %d, %d bytes)" % (path, window.width, window.height,
                                                     os.path.getsize(path)))


if __name__ == "__main__":
    main()
