"""A full disk: the command writes the smoothed panel into a 512 KiB tmpfs, in every format. Each
run must fail with exit 1 and one line saying that no space is left, leave no file behind, and
keep an old output as it was. It needs root and `mount -t tmpfs`; without them the test says so
and exits with 77, which CTest reports as skipped (SKIP_RETURN_CODE)."""
import hashlib
import os
import subprocess
import sys

from polysmooth_cli_testing import Checker, arguments, run

SKIP = 77
QUICK = ["--preset", "paper", "--iterations", "1", "--width", "2", "--no-report", "-q"]


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::FullDisk")
    panel = os.path.join(args.sample_dir, "panel_noisy.vtp")
    disk = os.path.join(args.work, "disk")
    os.makedirs(disk)
    if os.geteuid() != 0:
        print("SKIP: a full disk needs a small tmpfs, and mounting one needs root")
        sys.exit(SKIP)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", disk],
                             capture_output=True, text=True)
    if mounted.returncode != 0:
        print("SKIP: `mount -t tmpfs` failed (%s)" % mounted.stderr.strip())
        sys.exit(SKIP)
    try:
        old = os.path.join(disk, "old.vtp")
        with open(old, "w") as stream:
            stream.write("the old output\n")
        with open(old, "rb") as stream:
            before = hashlib.sha1(stream.read()).hexdigest()
        for name in ("old.vtp", "out.ply", "out.stl", "out.obj", "out.vtk", "out.vtp",
                     "text.ply", "text.vtp"):
            extra = ["--ascii"] if name.startswith("text") else []
            code, out, err = run(args.polysmooth, [panel, "-o", os.path.join(disk, name)] + QUICK
                                 + extra, args.work)
            check.expect(code == 1, "%s on a full disk: exit %d, expected 1: %s"
                         % (name, code, err))
            # The smoothing's warnings may come first; one error line follows them.
            errors = [line for line in err.splitlines() if line.startswith("polysmooth: error:")]
            check.expect(len(errors) == 1 and "no space left" in errors[0] and
                         err.strip().splitlines()[-1] == errors[0],
                         "%s: the message does not say that no space is left: %r" % (name, err))
            check.expect(sorted(os.listdir(disk)) == ["old.vtp"],
                         "%s: files left on the full disk: %s" % (name, os.listdir(disk)))
        with open(old, "rb") as stream:
            check.expect(hashlib.sha1(stream.read()).hexdigest() == before,
                         "the old output was changed by a failed write")
    finally:
        subprocess.run(["umount", disk])
    check.finish()


if __name__ == "__main__":
    main()
