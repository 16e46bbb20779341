#!/usr/bin/env python3
"""check-outputs.py --program NUTATE --root SRC DOC.md...: the example
outputs the docs show are the program's.

A fenced block right after a marker line

    <!-- output of: nutate run configs/thesis/steep-low.ini -->
    <!-- last line of the output of: nutate regress configs/regress/all.ini -->
    <!-- error output of: nutate run -s 'initial.altitude=500000' -->
    <!-- lines 1-2 of mc-out/mc.csv after: nutate mc CONFIG -n 3 -o mc-out -->
    <!-- output of the command above -->   (the fenced block before it)

must be what the command prints on stdout (or its last line; or on
stderr, for a command that must fail; or lines A to B of a file it
wrote), run in a scratch directory that sees the source tree's configs/,
tests/ and docs/ (so that the files it writes land nowhere else).  The
command's first word (nutate, build/core/nutate) is the program under
test.  What no two runs share is masked on both sides first: times
("0.007 s wall", "in 0.49 s", "; 9.2 s"), rates ("2039.3 runs/s", "0.229
ms CPU a run"), the number of workers ("on 1 x 2 workers") and where a
plugin file is ("file: /some/where/two-layer.so", "plugin 'table'
(build/plugins/table.so)").  Exits 1, with a
diff, when a block differs."""
import argparse
import difflib
import os
import re
import shlex
import subprocess
import sys
import tempfile

MARKER = re.compile(r"^<!-- (last line of the |error )?output of: (.+?) -->$")
ABOVE_MARKER = re.compile(r"^<!-- (error )?output of the command above -->$")
FILE_MARKER = re.compile(
    r"^<!-- lines (\d+)-(\d+) of (\S+) after: (.+?) -->$")
VOLATILE = [
    (re.compile(r"\d+(\.\d+)? s wall"), "T s wall"),
    (re.compile(r"in \d+(\.\d+)? s\b"), "in T s"),
    (re.compile(r"; \d+(\.\d+)? s$", re.M), "; T s"),
    (re.compile(r"\d+(\.\d+)? runs/s"), "R runs/s"),
    (re.compile(r"\d+(\.\d+)? ms CPU"), "C ms CPU"),
    (re.compile(r"on \d+ x \d+ workers?"), "on N x N workers"),
    (re.compile(r"file: \S+/"), "file: PATH/"),
    (re.compile(r"(plugin '[^']*' )\(\S+/"), r"\1(PATH/"),
]


def masked(text):
    for pattern, repl in VOLATILE:
        text = pattern.sub(repl, text)
    return text.rstrip("\n")


def marker(line, above):
    """(what, command) of a marker line, or None: what is "stdout",
    "last", "stderr" or ("file", first, last, path); above: the fenced
    block before it, for "the command above" (one command, lines joined
    at a backslash, a leading "$ " dropped)."""
    m = ABOVE_MARKER.match(line.strip())
    if m:
        command = re.sub(r"\\\n\s*", " ", above or "").strip()
        if command.startswith("$ "):
            command = command[2:]
        return ("stderr" if m.group(1) else "stdout"), command
    m = MARKER.match(line.strip())
    if m:
        kind = {None: "stdout", "last line of the ": "last",
                "error ": "stderr"}[m.group(1)]
        return kind, m.group(2)
    m = FILE_MARKER.match(line.strip())
    if m:
        return ("file", int(m.group(1)), int(m.group(2)), m.group(3)), \
            m.group(4)
    return None


def blocks(path):
    """(line, what, command, block text) of each marked block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    above, fence = None, None
    for i, line in enumerate(lines):
        if line.startswith("```"):  # remember the last block's text
            if fence is None:
                fence = i
            else:
                above, fence = "\n".join(lines[fence + 1:i]), None
        m = marker(line, above) if fence is None else None
        if not m:
            continue
        j = i + 1
        if j >= len(lines) or not lines[j].startswith("```"):
            yield i + 1, m[0], m[1], None
            continue
        k = j + 1
        while k < len(lines) and not lines[k].startswith("```"):
            k += 1
        yield i + 1, m[0], m[1], "\n".join(lines[j + 1:k])


def run(program, root, command, what):
    """(exit status, the text the block shows)."""
    argv = shlex.split(command)
    argv[0] = program
    with tempfile.TemporaryDirectory(prefix="nutate-docs-") as d:
        for name in ("configs", "tests", "docs"):
            os.symlink(os.path.join(root, name), os.path.join(d, name))
        p = subprocess.run(argv, cwd=d, capture_output=True, text=True,
                           timeout=600)
        if what == "stdout":
            return p.returncode, p.stdout
        if what == "last":
            return p.returncode, p.stdout.rstrip("\n").split("\n")[-1]
        if what == "stderr":  # a command shown failing must fail
            return (0 if p.returncode else 1), p.stderr
        _, first, last, path = what
        try:
            with open(os.path.join(d, path), encoding="utf-8") as f:
                text = f.read().split("\n")[first - 1:last]
        except OSError as e:
            return p.returncode or 1, str(e)
        return p.returncode, "\n".join(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--program", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("docs", nargs="+")
    a = ap.parse_args()
    a.program = os.path.abspath(a.program)  # the commands run elsewhere
    failed = checked = 0
    for doc in a.docs:
        for line, what, command, want in blocks(doc):
            where = "%s:%d" % (os.path.relpath(doc, a.root), line)
            if want is None:
                print("%s: a marker without a fenced block after it" % where)
                failed += 1
                continue
            status, got = run(a.program, a.root, command, what)
            if status != 0:
                print("%s: '%s' %s" % (where, command,
                                       "succeeds" if what == "stderr" else
                                       "exits %d" % status))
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
