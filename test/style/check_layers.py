#!/usr/bin/python3
"""docs/architecture.md's dependency rule, checked against the includes.

Usage: check_layers.py SOURCE_DIR

Reads the table "What may include what" of docs/architecture.md (its first
column names folders or files in backticks, its second what they may
include: backticked folders and files, or "everything") and every
`#include "..."` of the tracked sources under the folders it names. A file
falls under the most specific row that names it (the longest path); it may
include its own row's paths, the paths of its second column, and nothing
else of the tree's top-level folders. Prints each include that breaks the
rule as FILE:LINE: INCLUDE (ROW may include ...) and exits 1 if any does.
Includes of files outside the tree's folders (the standard library,
OpenCV, generated headers such as build_info.h) are not the rule's concern.
"""
import os
import re
import subprocess
import sys

TABLE_TITLE = "What may include what"


def read_rules(root):
    text = open(os.path.join(root, "docs", "architecture.md")).read()
    start = text.index(TABLE_TITLE)
    rules = []
    for line in text[start:].splitlines()[1:]:
        line = line.strip()
        if not line:
            if rules:
                break
            continue
        if not line.startswith("|") or set(line) <= set("|- "):
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells[0] == "folder":
            continue
        subjects = re.findall(r"`([^`]+)`", cells[0])
        allowed = re.findall(r"`([^`]+)`", cells[1])
        rules.append((subjects, "everything" in cells[1], allowed))
    return rules


def tracked_sources(root):
    out = subprocess.run(["git", "-C", root, "ls-files", "*.cc", "*.h"],
                         capture_output=True, text=True)
    return out.stdout.split() if out.returncode == 0 else []


def rule_for(path, rules):
    best = None
    for subjects, everything, allowed in rules:
        for s in subjects:
            if path == s or (s.endswith("/") and path.startswith(s)):
                if best is None or len(s) > len(best[0]):
                    best = (s, subjects, everything, allowed)
    return best


def covered(include, paths):
    return any(include == p or (p.endswith("/") and include.startswith(p))
               for p in paths)


def main(root):
    rules = read_rules(root)
    tops = {s.split("/")[0] + "/" for subjects, _, _ in rules for s in subjects}
    bad = []
    checked = 0
    for path in tracked_sources(root):
        rule = rule_for(path, rules)
        if rule is None:
            continue  # test/, scripts: not layers.
        name, subjects, everything, allowed = rule
        if everything:
            continue
        own = [s for s in subjects]
        for n, line in enumerate(open(os.path.join(root, path)), 1):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m:
                continue
            include = m.group(1)
            if include.split("/")[0] + "/" not in tops:
                continue
            checked += 1
            if not covered(include, own + allowed):
                bad.append(f"{path}:{n}: {include} ({name} may include "
                           f"{', '.join(own + allowed)})")
    for b in bad:
        print(b)
    print(f"check_layers: {checked} includes checked, {len(bad)} break "
          "docs/architecture.md's rule")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
