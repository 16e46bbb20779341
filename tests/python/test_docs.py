"""docs/python.md is true: every python block without a marker runs, in
order, in one namespace, from the top of the source tree; every block
marked <!-- docs/examples/python/FILE --> is a verbatim run of lines of
that file; the output it shows of the worked example is what the
example prints."""
import contextlib
import io
import os
import re
import subprocess
import sys


ROOT = os.environ.get("NUTATE_SOURCE_ROOT", "")
GUIDE = os.path.join(ROOT, "docs", "python.md")
MARKER = re.compile(r"^<!-- (docs/examples/python/\S+) -->$")


def blocks():
    """(line, language, marker or None, text) of every fenced block."""
    with open(GUIDE) as f:
        lines = f.read().split("\n")
    out, i, last = [], 0, None
    while i < len(lines):
        m = re.match(r"^```(\w*)$", lines[i])
        if m:
            start, j = i + 1, i + 1
            while lines[j] != "```":
                j += 1
            out.append((start, m.group(1), last, "\n".join(lines[start:j])))
            i, last = j + 1, None
            continue
        if lines[i].strip():
            mm = MARKER.match(lines[i])
            last = mm.group(1) if mm else None
        i += 1
    return out


def test_excerpts_are_verbatim():
    marked = [b for b in blocks() if b[2]]
    assert marked
    for line, lang, marker, text in marked:
        with open(os.path.join(ROOT, marker)) as f:
            source = f.read()
        assert lang == "python"
        assert text + "\n" in source, "python.md:%d is not in %s" % (
            line, marker)


def default_output():
    """What the source tree's nutate-out holds: each file's name, size
    and modification time (empty when there is none).  The README's
    quick start writes one there before the tests run."""
    top = os.path.join(ROOT, "nutate-out")
    seen = {}
    for base, _, files in os.walk(top):
        for name in files:
            st = os.stat(os.path.join(base, name))
            seen[os.path.join(base, name)] = (st.st_size, st.st_mtime_ns)
    return seen


def test_python_blocks_run(tmp_path):
    code = [b for b in blocks() if b[1] == "python" and not b[2]]
    assert len(code) > 10
    env = {"__name__": "__docs__"}
    before = default_output()
    old = os.getcwd()
    os.chdir(ROOT)
    try:
        for line, _, _, text in code:
            with contextlib.redirect_stdout(io.StringIO()):
                exec(compile(text, "python.md:%d" % line, "exec"), env)
    finally:
        os.chdir(old)
    # Nothing written in the source tree: its nutate-out, if the quick
    # start made one, as it was.
    assert default_output() == before


def test_example_output_is_shown(tmp_path):
    shown = [b for b in blocks() if b[1] == "text" and
             b[3].startswith("reference: dop853")]
    assert len(shown) == 1
    out = subprocess.run([sys.executable, os.path.join(
        ROOT, "docs", "examples", "python", "study_row.py"), "--output",
        str(tmp_path)], capture_output=True, text=True, check=True,
        timeout=300).stdout
    printed = "\n".join(l.rstrip() for l in out.split("\n"))
    assert shown[0][3] + "\n" in printed
    assert (tmp_path / "sweep.png").stat().st_size > 10000
