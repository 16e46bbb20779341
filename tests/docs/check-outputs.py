#!/usr/bin/env python3
"""check-outputs.py --program NUTATE --root SRC DOC.md...: the example
outputs the docs show are the program's.

A fenced block right after a marker line

    <!-- output of: nutate run configs/thesis/steep-low.ini -->
    <!-- last line of the output of: nutate regress configs/regress/all.ini -->

must be what the command prints on stdout (or its last line), run in a
scratch directory that sees the source tree's configs/, tests/ and docs/
(so that the files it writes land nowhere else).  The command's first
word (nutate, build/core/nutate) is the program under test.  What no two
runs share is masked on both sides first: times ("0.007 s wall", "in
0.49 s", "; 9.2 s"), rates ("2039.3 runs/s", "0.229 ms CPU a run") and the
number of workers ("on 1 x 2 workers").  Exits 1, with a diff, when a
block differs."""
import argparse
import difflib
import os
import re
import shlex
import subprocess
import sys
import tempfile

MARKER = re.compile(r"^<!-- (last line of the )?output of: (.+?) -->$")
VOLATILE = [
    (re.compile(r"\d+(\.\d+)? s wall"), "T s wall"),
    (re.compile(r"in \d+(\.\d+)? s\b"), "in T s"),
    (re.compile(r"; \d+(\.\d+)? s$", re.M), "; T s"),
    (re.compile(r"\d+(\.\d+)? runs/s"), "R runs/s"),
    (re.compile(r"\d+(\.\d+)? ms CPU"), "C ms CPU"),
    (re.compile(r"on \d+ x \d+ workers?"), "on N x N workers"),
]


def masked(text):
    for pattern, repl in VOLATILE:
        text = pattern.sub(repl, text)
    return text.rstrip("\n")


def blocks(path):
    """(line, last_line_only, command, block text) of each marked block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    for i, line in enumerate(lines):
        m = MARKER.match(line.strip())
        if not m:
            continue
        j = i + 1
        if j >= len(lines) or not lines[j].startswith("```"):
            yield i + 1, False, m.group(2), None
            continue
        k = j + 1
        while k < len(lines) and not lines[k].startswith("```"):
            k += 1
        yield i + 1, bool(m.group(1)), m.group(2), "\n".join(lines[j + 1:k])


def run(program, root, command):
    argv = shlex.split(command)
    argv[0] = program
    with tempfile.TemporaryDirectory(prefix="nutate-docs-") as d:
        for name in ("configs", "tests", "docs"):
            os.symlink(os.path.join(root, name), os.path.join(d, name))
        p = subprocess.run(argv, cwd=d, capture_output=True, text=True,
                           timeout=600)
    return p.returncode, p.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--program", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("docs", nargs="+")
    a = ap.parse_args()
    a.program = os.path.abspath(a.program)  # the commands run elsewhere
    failed = checked = 0
    for doc in a.docs:
        for line, last, command, want in blocks(doc):
            where = "%s:%d" % (os.path.relpath(doc, a.root), line)
            if want is None:
                print("%s: a marker without a fenced block after it" % where)
                failed += 1
                continue
            status, out = run(a.program, a.root, command)
            got = out.rstrip("\n").split("\n")[-1] if last else out
            if status != 0:
                print("%s: '%s' exits %d" % (where, command, status))
                failed += 1
            elif masked(got) != masked(want):
                print("%s: the output of '%s' differs (- the doc, + the "
                      "program):" % (where, command))
                sys.stdout.writelines(difflib.unified_diff(
                    [x + "\n" for x in masked(want).split("\n")],
                    [x + "\n" for x in masked(got).split("\n")]))
                failed += 1
            checked += 1
    print("%d example outputs checked, %d differ" % (checked, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
