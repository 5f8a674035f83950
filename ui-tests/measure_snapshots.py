#!/usr/bin/env python3
"""Measure the committed compile-error snapshots against the readability goal of
docs/diagnostics.md: no line naming the type-level machinery, no line over 160 characters,
no error over 25 lines. Prints one Markdown row per snapshot and a summary.

    python3 ui-tests/measure_snapshots.py            # every snapshot
    python3 ui-tests/measure_snapshots.py --failing  # only those that miss the goal
"""
import glob
import os
import re
import sys

INTERNAL = re.compile(
    r"typenum|PInt|NInt|UInt|UTerm|\bB0\b|\bB1\b|\bZ0\b|\bCons\b|\bNil\b|Tagged|kinestat::typelevel"
)
LONGEST_LINE, LONGEST_ERROR = 160, 25


def errors(lines):
    """The snapshot split into its diagnostics (each starts at `error`/`warning`)."""
    out, current = [], []
    for line in lines:
        if re.match(r"^(error|warning)(\[E\d+\])?:", line) and current:
            out.append(current)
            current = []
        current.append(line)
    if current:
        out.append(current)
    return [e for e in out if not e[0].startswith("error: aborting")]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    files = sorted(glob.glob(os.path.join(here, "*.stderr")) + glob.glob(os.path.join(here, "*", "*.stderr")))
    only_failing = "--failing" in sys.argv
    met = 0
    print("| snapshot | lines | longest error (lines) | longest line (chars) | lines naming internals |")
    print("|---|---|---|---|---|")
    for path in files:
        lines = open(path, encoding="utf-8").read().rstrip("\n").split("\n")
        longest_error = max(len([x for x in e if x.strip()]) for e in errors(lines))
        longest_line = max(len(line) for line in lines)
        internal = sum(1 for line in lines if INTERNAL.search(line))
        ok = internal == 0 and longest_line <= LONGEST_LINE and longest_error <= LONGEST_ERROR
        met += ok
        if not (ok and only_failing):
            name = os.path.relpath(path, here)[: -len(".stderr")]
            print(f"| `{name}` | {len(lines)} | {longest_error} | {longest_line} | {internal} |")
    print(f"\n{met} of {len(files)} snapshots meet the goal.")


if __name__ == "__main__":
    main()
