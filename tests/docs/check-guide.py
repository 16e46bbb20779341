#!/usr/bin/env python3
"""check-guide.py GUIDE EXAMPLES_DIR: every code block of the plugin guide
is the real code.

A fenced block whose previous non-blank line is a marker
    <!-- docs/examples/FILE -->
must be a verbatim run of consecutive lines of that file.  A c, meson or
ini block without a marker is an error; shell sessions and output (sh,
console, text) are not checked.
"""
import os
import re
import sys

CHECKED = {"c", "meson", "ini"}
MARKER = re.compile(r"^<!-- docs/examples/(\S+) -->$")


def blocks(lines):
    """(line number, language, marker or None, block lines)"""
    i = 0
    while i < len(lines):
        m = re.match(r"^```(\w*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1)
        j = start - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        marker = MARKER.match(lines[j]) if j >= 0 else None
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        yield start + 1, lang, marker.group(1) if marker else None, body
        i += 1


def contains(haystack, needle):
    n = len(needle)
    return any(haystack[k:k + n] == needle
               for k in range(len(haystack) - n + 1))


def main():
    guide, examples = sys.argv[1], sys.argv[2]
    with open(guide, encoding="utf-8") as f:
        lines = f.read().split("\n")
    checked = failed = 0
    for line, lang, name, body in blocks(lines):
        if name is None:
            if lang in CHECKED:
                print(f"{guide}:{line}: {lang} block without a "
                      f"<!-- docs/examples/FILE --> marker")
                failed += 1
            continue
        path = os.path.join(examples, name)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read().split("\n")
        except OSError as e:
            print(f"{guide}:{line}: {e}")
            failed += 1
            continue
        checked += 1
        if not body or not contains(text, body):
            print(f"{guide}:{line}: block is not a verbatim excerpt of "
                  f"{path}: copy it again from the file")
            failed += 1
    print(f"{checked} code blocks checked against {examples}, "
          f"{failed} problems")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
