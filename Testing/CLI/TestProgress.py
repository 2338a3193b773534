"""The progress bar: on a terminal, a run that takes more than a second shows the iteration, the
percentage, the time elapsed and the time left on stderr; --quiet and a stderr that is not a
terminal show none, and the convergence table stays on stdout."""
import os
import pty
import re
import subprocess
import time

from polysmooth_cli_testing import Checker, arguments, run

BAR = re.compile(r"\[[#.]{20}\] iteration (\d+)/(\d+) +(\d+)%, [0-9.]+ s elapsed, [0-9.]+ s left")


def run_on_terminal(command, args, cwd):
    """Runs the command with stderr on a pseudo-terminal; returns (exit code, stdout, what the
    terminal received, seconds)."""
    master, slave = pty.openpty()
    start = time.monotonic()
    process = subprocess.Popen([command] + args, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    terminal = b""
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:  # EIO once the child has closed the terminal
            break
        if not data:
            break
        terminal += data
    stdout = process.stdout.read().decode()
    code = process.wait()
    os.close(master)
    return code, stdout, terminal.decode(errors="replace"), time.monotonic() - start


def main():
    args = arguments()
    check = Checker("TestProgress")
    sample = os.path.join(args.sample_dir, "panel_noisy.vtp")
    # 20 iterations on the sample: about 3 s on the 2-core build machine.
    options = [sample, "-o", "smoothed.vtp", "--iterations", "20"]

    code, stdout, terminal, seconds = run_on_terminal(args.polysmooth, options, args.work)
    check.expect(code == 0, "terminal run exits with 0, got %d" % code)
    bars = BAR.findall(terminal)
    print("terminal run: %.1f s, %d progress lines" % (seconds, len(bars)))
    if seconds > 2.0:
        check.expect(bars, "a run of %.1f s on a terminal shows the progress bar; it got %r"
                     % (seconds, terminal[-400:]))
    for done, total, percent in bars:
        check.expect(total == "20" and int(percent) == int(done) * 100 // 20,
                     "bar %s/%s at %s%%" % (done, total, percent))
    if bars:
        check.expect(bars[-1][0] == "20", "the last bar is at iteration 20, got %s" % bars[-1][0])
    check.expect("MeanDisplacement" in stdout, "the convergence table is printed on stdout")

    code, stdout, terminal, seconds = run_on_terminal(args.polysmooth, options + ["--quiet"],
                                                      args.work)
    check.expect(code == 0, "quiet run exits with 0, got %d" % code)
    check.expect(not BAR.search(terminal) and "[" not in terminal,
                 "--quiet shows no progress bar, got %r" % terminal[-400:])
    check.expect(stdout == "", "--quiet prints nothing on stdout, got %r" % stdout[-200:])

    code, stdout, stderr = run(args.polysmooth, options, args.work)
    check.expect(code == 0, "piped run exits with 0, got %d" % code)
    check.expect("[" not in stderr and "\r" not in stderr,
                 "a stderr that is not a terminal gets no progress bar, got %r" % stderr[-400:])
    check.expect(re.search(r"^\s+20\s", stdout, re.MULTILINE) is not None,
                 "the convergence table has its 20 rows on stdout")
    check.finish()


if __name__ == "__main__":
    main()
