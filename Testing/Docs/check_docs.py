"""README.md, docs/*.md and Applications/README.md against the build: every code block marked runnable runs and succeeds,
every relative link resolves (to a file, and to a heading where it names one), every image
exists.

A block is runnable when the line before its opening fence is `<!-- runnable -->` (sh and bash
blocks run with bash -e, python blocks with the --python interpreter) or
`<!-- runnable: pvpython -->` / `<!-- runnable: pvbatch -->` (a python block run by that
program). Each block runs in a fresh temporary folder that looks like the repository root: every
top-level entry of the source tree is linked in, and `build` links to the build tree, so a block
reads as a user types it from the root (`build/bin/polysmooth Data/panel_noisy.vtp ...`) and
writes only into the temporary folder. PYTHONPATH points at the build's `polysmooth` package and
PV_PLUGIN_PATH at its ParaView plugin.

    python3 check_docs.py --source REPO --build BUILD [--python PYTHON] [--only FILE]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(\s*)```(\w*)\s*$")
MARK = re.compile(r"^\s*<!--\s*runnable(?::\s*(\w+))?\s*-->\s*$")
LINK = re.compile(r"(!?)\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HTML_IMAGE = re.compile(r"<img\s[^>]*src=\"([^\"]+)\"")


def documents(source):
    yield os.path.join(source, "README.md")
    folder = os.path.join(source, "docs")
    for entry in sorted(os.listdir(folder)):
        if entry.endswith(".md"):
            yield os.path.join(folder, entry)
    yield os.path.join(source, "Applications", "README.md")


def blocks(path):
    """(line number, language, runner or None, code) of every fenced block."""
    lines = open(path).read().splitlines()
    found = []
    k = 0
    while k < len(lines):
        fence = FENCE.match(lines[k])
        if not fence:
            k += 1
            continue
        mark = MARK.match(lines[k - 1]) if k > 0 else None
        start = k
        indent = len(fence.group(1))
        body = []
        k += 1
        while k < len(lines) and not FENCE.match(lines[k]):
            body.append(lines[k][indent:] if lines[k][:indent].strip() == "" else lines[k])
            k += 1
        runner = (mark.group(1) or "default") if mark else None
        found.append((start + 1, fence.group(2), runner, "\n".join(body) + "\n"))
        k += 1
    return found


def slug(heading):
    """GitHub's anchor of a heading."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    result = set()
    inside = False
    for line in open(path):
        if FENCE.match(line):
            inside = not inside
        elif not inside and line.startswith("#"):
            result.add(slug(line.lstrip("#")))
    return result


def check_links(path, source, fail):
    text = open(path).read()
    text = re.sub(r"```.*?```", "", text, flags=re.S)  # links in code are code
    targets = [(bang == "!", target) for bang, target in LINK.findall(text)]
    targets += [(True, target) for target in HTML_IMAGE.findall(text)]
    count = 0
    for image, target in targets:
        if re.match(r"^[a-z]+:", target) or target.startswith("#") and not target[1:]:
            continue
        count += 1
        file_part, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) \
            if file_part else path
        where = "%s: %s %s" % (os.path.relpath(path, source), "image" if image else "link",
                               target)
        if not resolved.startswith(source + os.sep) and resolved != source:
            fail(where + " points outside the repository")
        elif not os.path.exists(resolved):
            fail(where + " does not exist")
        elif image and not os.path.isfile(resolved):
            fail(where + " is not a file")
        elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
            fail(where + ": no heading with that anchor in " + os.path.relpath(resolved, source))
    return count


def run_block(path, line, language, runner, code, args, fail):
    where = "%s:%d" % (os.path.relpath(path, args.source), line)
    if language in ("sh", "bash", "shell"):
        command = ["bash", "-e", "-o", "pipefail", "block.sh"]
        script = "block.sh"
    elif language == "python":
        program = args.python if runner == "default" else shutil.which(runner)
        if not program:
            fail(where + ": no %s to run this block with" % runner)
            return
        command = [program, "block.py"]
        script = "block.py"
    else:
        fail(where + ": a runnable block must be sh, bash or python, not %r" % language)
        return
    work = tempfile.mkdtemp(prefix="polysmooth-docs-")
    try:
        for entry in os.listdir(args.source):
            if entry not in ("build", ".git"):
                os.symlink(os.path.join(args.source, entry), os.path.join(work, entry))
        os.symlink(args.build, os.path.join(work, "build"))
        with open(os.path.join(work, script), "w") as out:
            out.write(code)
        environment = dict(os.environ)
        environment["PYTHONPATH"] = os.pathsep.join(
            [os.path.join(args.build, "lib", "python3", "dist-packages")] +
            ([environment["PYTHONPATH"]] if environment.get("PYTHONPATH") else []))
        environment["PV_PLUGIN_PATH"] = os.path.join(args.build, "lib", "paraview-5.11",
                                                     "plugins", "PolySmooth")
        start = time.monotonic()
        try:
            completed = subprocess.run(command, cwd=work, env=environment, capture_output=True,
                                       text=True, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            fail("%s: did not finish within %d s" % (where, args.timeout))
            return
        seconds = time.monotonic() - start
        if completed.returncode != 0:
            fail("%s: exit %d after %.1f s\n--- block\n%s--- stdout\n%s--- stderr\n%s"
                 % (where, completed.returncode, seconds, code, completed.stdout[-3000:],
                    completed.stderr[-3000:]))
        else:
            print("ran %s (%s, %.1f s)" % (where, os.path.basename(command[0]), seconds))
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, help="the repository root")
    parser.add_argument("--build", required=True, help="the build tree")
    parser.add_argument("--python", default=sys.executable,
                        help="the interpreter of python blocks (default: this one)")
    parser.add_argument("--timeout", type=int, default=120, help="seconds a block may take")
    parser.add_argument("--only", help="check this one document")
    args = parser.parse_args()
    args.source = os.path.abspath(args.source)
    args.build = os.path.abspath(args.build)
    failures = []

    def fail(message):
        failures.append(message)
        print("FAIL: " + message, flush=True)

    links = runnable = 0
    for path in documents(args.source):
        if args.only and os.path.abspath(args.only) != path:
            continue
        links += check_links(path, args.source, fail)
        for line, language, runner, code in blocks(path):
            if runner:
                runnable += 1
                run_block(path, line, language, runner, code, args, fail)
    print("check_docs: %d links and images, %d runnable blocks, %d failed"
          % (links, runnable, len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
