"""The progress bar: on a terminal, a run that takes more than a second shows the iteration, the
percentage, the time elapsed and the time left on stderr; --quiet and a stderr that is not a
terminal show none, and the convergence table stays on stdout. The line fits the terminal's
width (COLUMNS here) and never wraps, and under the Auto preset it follows the schedule the
filter runs: the smooth branch's iterations and widths as its convergence table has them, then
the sharp branch's."""
import os
import pty
import re
import subprocess
import time

from polysmooth_cli_testing import Checker, arguments, run

BAR = re.compile(r"\[[#.]{10,20}\] iteration (\d+)/(\d+) +(\d+)%, [0-9.]+ s elapsed, [0-9.]+ s left")


def run_on_terminal(command, args, cwd, columns=None):
    """Runs the command with stderr on a pseudo-terminal; returns (exit code, stdout, what the
    terminal received, seconds). With @p columns, COLUMNS is set to it."""
    master, slave = pty.openpty()
    start = time.monotonic()
    env = dict(os.environ)
    env.pop("COLUMNS", None)
    if columns:
        env["COLUMNS"] = str(columns)
    process = subprocess.Popen([command] + args, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=slave, stdin=subprocess.DEVNULL, env=env)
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
    options = [sample, "-o", "smoothed.vtp", "--preset", "paper", "--iterations", "20"]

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

    check_narrow(check, args, options)
    check_auto(check, args, sample)
    check.finish()


def progress_lines(terminal):
    """The progress lines the terminal received: the text between carriage returns, without
    the spaces that pad and clear them."""
    return [part.rstrip(" ") for part in re.split(r"[\r\n]", terminal)
            if re.search(r"(iteration|branch) \d+/", part)]


def check_narrow(check, args, options):
    """COLUMNS=40: every progress line fits in 39 columns (never the last one: some terminals
    wrap there), and still says how far the run is."""
    code, stdout, terminal, seconds = run_on_terminal(args.polysmooth, options, args.work,
                                                      columns=40)
    check.expect(code == 0, "COLUMNS=40 run exits with 0, got %d" % code)
    lines = progress_lines(terminal)
    print("COLUMNS=40: %.1f s, %d progress lines, the longest %d columns"
          % (seconds, len(lines), max([len(line) for line in lines] or [0])))
    if seconds > 2.0:
        check.expect(lines, "a run of %.1f s under COLUMNS=40 shows progress; it got %r"
                     % (seconds, terminal[-400:]))
    for line in lines:
        check.expect(len(line) <= 39, "under COLUMNS=40 a progress line is %d columns: %r"
                     % (len(line), line))
        check.expect(re.search(r"iteration \d+/20 +\d+%", line),
                     "under COLUMNS=40 the line lost the iteration and percentage: %r" % line)
    # The spaces that pad and clear the line too (the warnings are messages: they may wrap).
    blanks = [part for part in re.split(r"[\r\n]", terminal) if part and not part.strip(" ")]
    widest = max([len(part) for part in blanks] or [0])
    check.expect(widest <= 39, "under COLUMNS=40 the line was cleared with %d spaces" % widest)


def check_auto(check, args, sample):
    """The Auto preset: the smooth branch's iterations as the convergence table has them (its
    number and each one's width), then the sharp branch's, never the paper's 10 at 6 to 2."""
    code, stdout, terminal, seconds = run_on_terminal(
        args.polysmooth, [sample, "-o", "auto.vtp", "--no-report"], args.work, columns=200)
    check.expect(code == 0, "Auto run exits with 0, got %d" % code)
    lines = progress_lines(terminal)
    print("Auto: %.1f s, %d progress lines, such as:\n  %s" % (seconds, len(lines),
                                                        "\n  ".join(lines[::4])))
    check.expect(not any(re.search(r"iteration \d+/10\b", line) for line in lines),
                 "the Auto progress shows the paper's 10 iterations: %r" % lines[-3:])
    table = [row.split() for row in stdout.splitlines()]
    widths = {}
    for row in table:
        if len(row) == 7 and row[0].isdigit():
            widths[int(row[0])] = int(row[1])
    smooth = [re.search(r"smooth branch (\d+)/(\d+).*width (\d+)", line)
              for line in lines]
    smooth = [match for match in smooth if match]
    branch = [line for line in stdout.splitlines() if line.startswith("auto: noise ")]
    kept_smooth = branch and "smooth branch kept" in branch[0]
    for match in smooth:
        done, total, width = (int(group) for group in match.groups())
        if kept_smooth:
            # The table printed is the smooth branch's: the progress followed it.
            check.expect(total == len(widths), "smooth branch %d/%d, but its table has %d rows"
                         % (done, total, len(widths)))
            check.expect(widths.get(done) == width, "smooth branch iteration %d at width %d, "
                         "the table says %s" % (done, width, widths.get(done)))
    for line in lines:
        check.expect(re.search(r"(smooth|sharp) branch \d+/\d+ +\d+%", line),
                     "an Auto progress line does not name its branch: %r" % line)
        check.expect(len(line) <= 199, "an Auto progress line is wider than the terminal")
    # On 80 columns the Auto line keeps the time left and the width.
    code, stdout, terminal, seconds = run_on_terminal(
        args.polysmooth, [sample, "-o", "auto.vtp", "--no-report"], args.work, columns=80)
    lines = progress_lines(terminal)
    print("Auto on 80 columns, such as:\n  %s" % "\n  ".join(lines[::6]))
    for line in lines:
        check.expect(len(line) <= 79, "an Auto progress line is %d columns on 80" % len(line))
        check.expect(re.search(r"s left, width \d+", line),
                     "on 80 columns the Auto line lost the time left or the width: %r" % line)


if __name__ == "__main__":
    main()
