"""The command never destroys a file it was not asked to write and never leaves a partial one: user
files named like a temporary file survive, upper-case extensions work, an unwritable output folder
is refused before anything is read or smoothed, SIGTERM and SIGINT during a run (and, in gdb, at the
write, fsync and rename steps) remove the temporary file and leave the old output (or the input,
with --overwrite-input) as it was, and after SIGKILL the old output is intact; a crash signal is
reported as a crash (exit status 3); a write beyond the file size limit fails cleanly. (A full disk: TestFullDisk.py.)"""
import hashlib
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

from polysmooth_cli_testing import Checker, arguments, read_mesh, run

QUICK = ["--preset", "paper", "--iterations", "1", "--width", "2", "--no-report", "-q"]


def digest(path):
    if not os.path.isfile(path):
        return None
    with open(path, "rb") as stream:
        return hashlib.sha1(stream.read()).hexdigest()


def content(path):
    """The text of the file at path, None if there is none."""
    if not os.path.isfile(path):
        return None
    with open(path) as stream:
        return stream.read()


def listing(folder):
    return sorted(os.listdir(folder))


def temporaries(folder):
    return [name for name in os.listdir(folder) if ".polysmooth-" in name]


def collisions(check, args, panel):
    """Files named as the command's temporary files were (NAME.polysmooth-part.EXT) survive."""
    folder = os.path.join(args.work, "collide")
    os.makedirs(folder)
    user = os.path.join(folder, "out.polysmooth-part.vtp")
    with open(user, "w") as stream:
        stream.write("the user's own file\n")
    shutil.copy(panel, os.path.join(folder, "panel.vtp"))
    code, out, err = run(args.polysmooth, ["panel.vtp", "-o", "out.vtp"] + QUICK, folder)
    check.expect(code == 0, "-o out.vtp beside out.polysmooth-part.vtp failed (%d): %s"
                 % (code, err))
    check.expect(content(user) == "the user's own file\n",
                 "out.polysmooth-part.vtp, a user's file, was overwritten or removed")
    # An input named like the old temporary file of its output.
    shutil.copy(panel, os.path.join(folder, "scan.polysmooth-part.vtp"))
    before = digest(os.path.join(folder, "scan.polysmooth-part.vtp"))
    code, out, err = run(args.polysmooth, ["scan.polysmooth-part.vtp", "-o", "scan.vtp"] + QUICK,
                         folder)
    check.expect(code == 0, "smoothing scan.polysmooth-part.vtp into scan.vtp failed (%d): %s"
                 % (code, err))
    scan = os.path.join(folder, "scan.polysmooth-part.vtp")
    check.expect(os.path.isfile(scan) and digest(scan) == before,
                 "the input scan.polysmooth-part.vtp was changed or removed by writing scan.vtp")
    # The default output (polysmooth-output/NAME_smoothed.EXT in the current folder), with a
    # user file there named like its old temporary file.
    default_folder = os.path.join(folder, "polysmooth-output")
    os.makedirs(default_folder)
    user = os.path.join(default_folder, "panel_smoothed.polysmooth-part.vtp")
    with open(user, "w") as stream:
        stream.write("mine\n")
    code, out, err = run(args.polysmooth, ["panel.vtp"] + QUICK, folder)
    check.expect(code == 0, "panel.vtp with its default output failed (%d): %s" % (code, err))
    check.expect(content(user) == "mine\n",
                 "panel_smoothed.polysmooth-part.vtp was overwritten or removed")
    expected = sorted(["out.polysmooth-part.vtp", "panel.vtp", "out.vtp",
                       "scan.polysmooth-part.vtp", "scan.vtp", "polysmooth-output"])
    check.expect(listing(folder) == expected,
                 "files after the collision runs: %s" % listing(folder))
    expected = sorted(["panel_smoothed.polysmooth-part.vtp", "panel_smoothed.vtp"])
    check.expect(listing(default_folder) == expected,
                 "files in polysmooth-output/ after the collision runs: %s"
                 % listing(default_folder))
    for name in ("out.vtp", "scan.vtp", os.path.join("polysmooth-output", "panel_smoothed.vtp")):
        check.expect(read_mesh(os.path.join(folder, name)).GetNumberOfPoints() == 50052,
                     name + " is not the smoothed panel")


def upper_case(check, args, panel):
    folder = os.path.join(args.work, "upper")
    os.makedirs(folder)
    shutil.copy(panel, os.path.join(folder, "PANEL.VTP"))
    for extension in ("PLY", "STL", "OBJ", "VTK", "VTP", "Ply"):
        name = "OUT." + extension
        code, out, err = run(args.polysmooth, ["PANEL.VTP", "-o", name] + QUICK, folder)
        if check.expect(code == 0 and os.path.isfile(os.path.join(folder, name)),
                        "-o %s failed (%d): %s" % (name, code, err)):
            check.expect(read_mesh(os.path.join(folder, name)).GetNumberOfPolys() == 99202,
                         name + " does not hold the panel's triangles")
        # And read back as input, upper case too.
        code, out, err = run(args.polysmooth, [name, "-o", "back_%s.vtp" % extension] + QUICK,
                             folder)
        check.expect(code == 0, "reading %s failed (%d): %s" % (name, code, err))
    check.expect(not temporaries(folder), "temporary files left: %s" % temporaries(folder))
    names = set(listing(folder))
    check.expect(names == {"PANEL.VTP"} | {"OUT." + e for e in ("PLY", "STL", "OBJ", "VTK", "VTP",
                                                                "Ply")}
                 | {"back_%s.vtp" % e for e in ("PLY", "STL", "OBJ", "VTK", "VTP", "Ply")},
                 "unexpected files: %s" % sorted(names))


def read_only_folder(args):
    """A folder the command cannot write to, and how to undo it: a read-only tmpfs when root can
    mount one, a mode-0555 folder for other users, /proc (where no one creates files) else."""
    folder = os.path.join(args.work, "read-only")
    os.makedirs(folder)
    if os.geteuid() != 0:
        os.chmod(folder, 0o555)
        return folder, lambda: os.chmod(folder, 0o755)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", folder],
                      capture_output=True).returncode == 0:
        return folder, lambda: subprocess.run(["umount", folder])
    return "/proc", lambda: None


def unwritable(check, args, panel):
    folder, undo = read_only_folder(args)
    try:
        output = os.path.join(folder, "out.vtp")
        start = time.time()
        # Not quiet: the lines printed after reading the input must not appear.
        code, out, err = run(args.polysmooth, [panel, "-o", output, "--preset", "paper", "--iterations", "30",
                                               "--no-report"], args.work)
        check.expect(code == 1 and "cannot write" in err and "cannot create a file" in err,
                     "an unwritable folder (%s) was not refused (%d): %r" % (folder, code, err))
        check.expect(out == "", "the command read or smoothed before refusing: %r" % out)
        check.expect(time.time() - start < 20, "refusing took %.1f s" % (time.time() - start))
        check.expect(len(err.strip().splitlines()) == 1, "not one line: %r" % err)
        # The report's folder too (the report is written after the mesh).
        code, out, err = run(args.polysmooth, [panel, "-o", "out.vtp", "--preset", "paper", "--iterations", "30",
                                               "--report", os.path.join(folder, "report")],
                             args.work)
        check.expect(code == 1 and "cannot write the report" in err and out == "",
                     "an unwritable report folder was not refused at once (%d): %r %r"
                     % (code, out, err))
        check.expect(not os.path.exists(os.path.join(args.work, "out.vtp")),
                     "out.vtp was written although the report could not be")
    finally:
        undo()


def wait_for_temporary(folder, process, seconds=60):
    end = time.time() + seconds
    while time.time() < end and process.poll() is None:
        if temporaries(folder):
            return True
        time.sleep(0.05)
    return False


def signal_folder(args, name, panel):
    """A folder of its own with the sample as panel.vtp and an old output out.vtp: (folder, the
    old output's path)."""
    folder = os.path.join(args.work, name)
    os.makedirs(folder)
    shutil.copy(panel, os.path.join(folder, "panel.vtp"))
    old = os.path.join(folder, "out.vtp")
    with open(old, "w") as stream:
        stream.write("the old output\n")
    return folder, old


def signalled(check, label, folder, command, number):
    """Runs @p command in @p folder, sends it signal @p number once its temporary output exists,
    and waits for it: (exit status, stderr as text)."""
    process = subprocess.Popen(command, cwd=folder, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE)
    check.expect(wait_for_temporary(folder, process),
                 label + ": no temporary file appeared while the command ran")
    time.sleep(0.5)
    process.send_signal(number)
    try:
        _, err = process.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        process.kill()
        _, err = process.communicate()
        check.expect(False, label + ": the command did not stop")
    return process.returncode, err.decode("latin-1")


def signals(check, args, panel):
    """SIGTERM, SIGINT: the temporary file goes and the old file stays; SIGKILL: the old file
    stays (the temporary file cannot be removed by a killed process)."""
    folder, _ = signal_folder(args, "signals", panel)
    slow = ["--preset", "paper", "--iterations", "40", "--no-report", "-q"]
    for number, cases in ((signal.SIGTERM, (["-o", "out.vtp"], ["-o", "panel.vtp",
                                                                 "--overwrite-input"])),
                          (signal.SIGINT, (["-o", "out.vtp"],)),
                          (signal.SIGKILL, (["-o", "out.vtp"], ["-o", "panel.vtp",
                                                                 "--overwrite-input"]))):
        for case in cases:
            label = "%s with %s" % (signal.Signals(number).name, " ".join(case))
            target = os.path.join(folder, case[1])
            before = digest(target)
            code, _ = signalled(check, label, folder,
                                [args.polysmooth, "panel.vtp"] + case + slow, number)
            check.expect(code == -number,
                         "%s: exit status %s, expected death by the signal" % (label, code))
            check.expect(digest(target) == before, label + ": " + case[1] + " was changed")
            left = temporaries(folder)
            if number == signal.SIGKILL:
                for name in left:
                    os.remove(os.path.join(folder, name))
            else:
                check.expect(not left, "%s: temporary files left: %s" % (label, left))
    check.expect(listing(folder) == ["out.vtp", "panel.vtp"], "files: %s" % listing(folder))


def crash_signals(check, args, panel):
    """A crash (SIGSEGV or SIGBUS, sent from outside as a stand-in) is reported as one: one line
    saying so, exit status 3, the temporary file removed, the old output intact. In a sanitizer
    build the sanitizer reports it instead (exit status 86)."""
    folder, old = signal_folder(args, "crash", panel)
    for number in (signal.SIGSEGV, signal.SIGBUS):
        label = signal.Signals(number).name
        code, err = signalled(check, label, folder,
                              [args.polysmooth, "panel.vtp", "-o", "out.vtp", "--preset", "paper",
                               "--iterations", "40", "--no-report", "-q"], number)
        if code == 86 and "Sanitizer" in err:
            for name in temporaries(folder):  # the sanitizer's handler does not remove it
                os.remove(os.path.join(folder, name))
        else:
            lines = [line for line in err.splitlines() if line.startswith("polysmooth: crash: ")]
            check.expect(code == 3, "%s: exit status %s, expected 3 (a crash)" % (label, code))
            check.expect(len(lines) == 1 and label in lines[0] and "not a verdict" in lines[0],
                         "%s: expected one crash line naming the signal: %r" % (label, err))
            check.expect(not temporaries(folder), "%s: temporary files left: %s"
                         % (label, temporaries(folder)))
        check.expect(content(old) == "the old output\n", label + ": the old output was changed")
    check.expect(listing(folder) == ["out.vtp", "panel.vtp"], "files: %s" % listing(folder))


def signals_while_writing(check, args, panel):
    """A signal at the steps of the write itself, each stopped at in gdb: SIGTERM inside the
    write() of the temporary file, SIGINT at its fsync, SIGTERM and SIGKILL at the rename. The
    output is the old one (at the rename, the old one or the complete new one); the temporary
    file goes (after SIGKILL before the rename it stays, complete)."""
    gdb = shutil.which("gdb")
    if not gdb:
        print("NOTE: gdb not found: signals at the write, fsync and rename steps not tested")
        return
    # A container may forbid ptrace: then gdb cannot run a program at all.
    probe = subprocess.run([gdb, "-q", "-batch", "-ex", "run", "--args", sys.executable, "-c", ""],
                           capture_output=True, text=True, timeout=120)
    if "exited normally" not in probe.stdout + probe.stderr:
        print("NOTE: gdb cannot run programs here (no ptrace?): signals at the write, fsync and "
              "rename steps not tested: " + (probe.stdout + probe.stderr)[-300:])
        return
    folder = os.path.join(args.work, "writing")
    os.makedirs(folder)
    shutil.copy(panel, os.path.join(folder, "panel.vtp"))
    old = os.path.join(folder, "out.vtp")
    with open(args.polysmooth, "rb") as stream:
        sanitized = b"libasan.so" in stream.read()  # a POLYSMOOTH_SANITIZE build
    for syscall, name in (("write", "SIGTERM"), ("fsync", "SIGINT"),
                          ("rename renameat renameat2", "SIGTERM"),
                          ("rename renameat renameat2", "SIGKILL")):
        label = "%s at %s" % (name, syscall.split()[0])
        with open(old, "w") as stream:
            stream.write("the old output\n")
        script = ["set pagination off", "handle SIGTERM nostop noprint pass",
                  "handle SIGINT nostop noprint pass", "catch syscall " + syscall]
        if syscall == "write":
            condition = "$rdi > 2"  # not stdout or stderr: the output file
            if sanitized:
                # Not the sanitizers' own writes to a pipe either (UBSan's vptr check probes
                # memory that way). Only there: the function fails on frames without a name.
                condition += ' && !$_any_caller_matches("^__sanitizer::", 3)'
            script.append("condition 1 " + condition)
        script += ["run", "delete 1", "signal " + name]
        command = [gdb, "-q", "-batch"]
        for line in script:
            command += ["-ex", line]
        command += ["--args", args.polysmooth, "panel.vtp", "-o", "out.vtp"] + QUICK
        completed = subprocess.run(command, cwd=folder, capture_output=True, text=True,
                                   timeout=300)
        output = completed.stdout + completed.stderr
        check.expect("hit Catchpoint 1" in output, label + ": gdb did not stop there: " +
                     output[-500:])
        check.expect("Program terminated with signal " + name in output,
                     "%s: the command did not die of %s: %s" % (label, name, output[-500:]))
        with open(old, "rb") as stream:
            unchanged = stream.read() == b"the old output\n"
        if syscall == "write" or syscall == "fsync":
            check.expect(unchanged, label + ": the old output changed")
        elif not unchanged:
            # Stopped on entering rename, the signal comes once the rename is done: the output
            # is then the complete new one.
            check.expect(read_mesh(old).GetNumberOfPoints() == 50052,
                         label + ": the output is neither the old one nor the complete new one")
        left = temporaries(folder)
        if name == "SIGKILL" and unchanged:
            check.expect(len(left) == 1 and os.path.getsize(os.path.join(folder, left[0])) > 0,
                         "%s: expected the complete temporary file, found %s" % (label, left))
            for stray in left:
                os.remove(os.path.join(folder, stray))
        else:
            check.expect(not left, "%s: temporary files left: %s" % (label, left))


def file_size_limit(check, args, panel):
    """A write that fails half-way (the file size limit, `ulimit -f`, which needs no root: the
    full disk of TestFullDisk.py without a tmpfs): exit 1, the old output as it was, nothing
    left behind, in every format."""
    folder = os.path.join(args.work, "limit")
    os.makedirs(folder)
    limit = 200000  # bytes; the panel takes 1.9 MB or more in every format
    for name in ("out.vtp", "out.ply", "out.stl", "out.obj", "out.vtk"):
        old = os.path.join(folder, name)
        with open(old, "w") as stream:
            stream.write("the old output\n")
        completed = subprocess.run(
            [args.polysmooth, panel, "-o", name] + QUICK, cwd=folder, capture_output=True,
            text=True, timeout=300,
            preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
        errors = [line for line in completed.stderr.splitlines()
                  if line.startswith("polysmooth: error:")]
        check.expect(completed.returncode == 1 and len(errors) == 1 and "cannot write" in errors[0],
                     "%s beyond the file size limit: exit %d, %r"
                     % (name, completed.returncode, completed.stderr))
        with open(old) as stream:
            check.expect(stream.read() == "the old output\n", name + ": the old output changed")
    check.expect(not temporaries(folder), "temporary files left: %s" % temporaries(folder))


def overwrite_input(check, args, panel):
    """--overwrite-input goes through the same temporary file; the input's mode is kept."""
    folder = os.path.join(args.work, "overwrite")
    os.makedirs(folder)
    path = os.path.join(folder, "panel.vtp")
    shutil.copy(panel, path)
    os.chmod(path, 0o640)
    before = digest(path)
    code, out, err = run(args.polysmooth, ["panel.vtp", "--overwrite-input", "-o", "panel.vtp"]
                         + QUICK, folder)
    check.expect(code == 0 and digest(path) != before,
                 "--overwrite-input did not replace the input (%d): %s" % (code, err))
    check.expect(os.stat(path).st_mode & 0o777 == 0o640,
                 "the input's mode changed to %o" % (os.stat(path).st_mode & 0o777))
    check.expect(listing(folder) == ["panel.vtp"], "files: %s" % listing(folder))
    check.expect(read_mesh(path).GetNumberOfPoints() == 50052, "the replaced input is unreadable")


def main():
    args = arguments()
    check = Checker("PolySmooth::CLI::DataSafety")
    panel = os.path.join(args.sample_dir, "panel_noisy.vtp")
    collisions(check, args, panel)
    upper_case(check, args, panel)
    unwritable(check, args, panel)
    signals(check, args, panel)
    crash_signals(check, args, panel)
    signals_while_writing(check, args, panel)
    file_size_limit(check, args, panel)
    overwrite_input(check, args, panel)
    check.finish()


if __name__ == "__main__":
    main()
