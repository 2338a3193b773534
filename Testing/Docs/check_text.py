"""The user documentation's text: README.md, docs/*.md and Applications/README.md say how things
are, not how they came to be, and the README keeps its shape. Needs no build and no VTK.

Rejected anywhere in these files (code blocks included; URLs and link targets excepted):

- commit hashes: words of 7 to 40 characters of [0-9a-f] with at least one letter and one digit
  (numbers, DOIs and hex colours do not look like that);
- issue and pull-request references: "issue 7", "issues 5 and 7", "issue #7", "PR 12", "#18".

The README: at most 150 lines; it opens with what PolySmooth does and its picture
(docs/images/sample.png) before the first code block, and it holds the two set-up commands
exactly (SETUP_COMMANDS), in that order.

    python3 check_text.py --source REPO [--only FILE]
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_docs import documents  # noqa: E402 (the same pages as the runnable blocks' check)

HASH = re.compile(r"(?<![\w.\-/#])[0-9a-f]{7,40}(?![\w\-/]|\.\w)")
ISSUE = re.compile(r"\b(?:issues?|pull requests?|PRs?)\s+#?\d+"
                   r"|(?<![\w&#/])#\d{1,5}(?![\w#-])", re.I)
URL = re.compile(r"<?\b[a-z][a-z0-9+.-]*://[^\s)>\]]+>?", re.I)
LINK_TARGET = re.compile(r"\]\([^)\s]*(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*```")

README_MAX_LINES = 150
README_IMAGE = "docs/images/sample.png"
SETUP_COMMANDS = [
    "bash .ci/install-deps.sh && cmake -S . -B build -G Ninja && cmake --build build && "
    "xvfb-run -a build/bin/polysmooth",
    "bash .ci/test-all.sh",
]




def looks_like_hash(word):
    return re.search(r"[a-f]", word) is not None and re.search(r"[0-9]", word) is not None


def findings(line):
    """The hash-like words and issue references of one line of text."""
    text = LINK_TARGET.sub("]()", URL.sub(" ", line))
    if re.match(r"^\s*#+\s", text):  # a heading's own hashes
        text = re.sub(r"^\s*#+", "", text)
    return ([m.group(0) for m in HASH.finditer(text) if looks_like_hash(m.group(0))],
            [m.group(0) for m in ISSUE.finditer(text)])


# (line, hashes found, issue references found): the patterns' own test, run every time.
EXAMPLES = [
    ("measured at 9a91c64 (at c17a09a)", ["9a91c64", "c17a09a"], []),
    ("the full hash 3e05ade1f6b2c0a4d9e8f7a6b5c4d3e2f1a0b9c8.",
     ["3e05ade1f6b2c0a4d9e8f7a6b5c4d3e2f1a0b9c8"], []),
    ("Targets (issue 7), issues 5 and 7, Issue #30, see #18, PR 12", [],
     ["issue 7", "issues 5", "Issue #30", "#18", "PR 12"]),
    ("1000230 points, DOI 10.1115/1.1737381, colour #ff00aa or #123456, 0x1f2e3d4c", [], []),
    ("[DOI](https://doi.org/10.1115/1.1737381), https://github.com/a/b/commit/9a91c64", [], []),
    ("[the Auto preset](design.md#the-auto-preset), [x](#1-setup), deadbeef, 1e-12", [], []),
    ("## 1 Heading", [], []),
]


def self_test():
    for line, hashes, issues in EXAMPLES:
        found = findings(line)
        assert found == (hashes, issues), "check_text's patterns on %r: %s" % (line, found)


def check_history(path, source, fail):
    where = os.path.relpath(path, source)
    for number, line in enumerate(open(path, encoding="utf-8"), start=1):
        hashes, issues = findings(line)
        for word in hashes:
            fail("%s:%d: %r looks like a commit hash: say how things are, not at which "
                 "commit (the history is in git log)" % (where, number, word))
        for reference in issues:
            fail("%s:%d: %r refers to an issue: say what the reader needs here"
                 % (where, number, reference))


def check_readme(path, source, fail):
    lines = open(path, encoding="utf-8").read().splitlines()
    if len(lines) > README_MAX_LINES:
        fail("README.md: %d lines, more than %d: move detail to docs/"
             % (len(lines), README_MAX_LINES))
    first_fence = next((k for k, line in enumerate(lines) if FENCE.match(line)), len(lines))
    image = next((k for k, line in enumerate(lines) if README_IMAGE in line), None)
    if image is None:
        fail("README.md: no picture %s" % README_IMAGE)
    elif image > first_fence:
        fail("README.md: the picture (line %d) comes after the first code block (line %d): open "
             "with what PolySmooth does and its picture" % (image + 1, first_fence + 1))
    if image is not None and not any(line.strip() and not line.startswith("#")
                                     for line in lines[:image]):
        fail("README.md: no description before the picture")
    found = []
    for command in SETUP_COMMANDS:
        where = [k for k, line in enumerate(lines) if line.strip() == command]
        if not where:
            fail("README.md: the set-up command %r is not on a line of its own" % command)
        else:
            found.append(where[0])
    if len(found) == len(SETUP_COMMANDS) and found != sorted(found):
        fail("README.md: the set-up commands are out of order")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, help="the repository root")
    parser.add_argument("--only", help="check this one document")
    args = parser.parse_args()
    self_test()
    source = os.path.abspath(args.source)
    failures = []

    def fail(message):
        failures.append(message)
        print("FAIL: " + message, flush=True)

    checked = 0
    for path in documents(source):
        if args.only and os.path.abspath(args.only) != path:
            continue
        checked += 1
        check_history(path, source, fail)
        if path == os.path.join(source, "README.md"):
            check_readme(path, source, fail)
    print("check_text: %d documents, %d failed" % (checked, len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
