#!/usr/bin/env python3
"""Fails when a file of the repository refers to a document or a path outside it.

The repository carries its own reference manual (docs/reference/): a comment, a script or a document
that points to a workshop document that is not in the repository, to a sibling folder of the checkout
or to a path of one machine (the workspace, root's or the current user's home) leaves its reader with
nothing to open. Checked: every file git tracks (plus new files git would add), or, outside a git
checkout, every file below the source directory except build trees. Binary files and this script
itself are skipped.

Usage: self_contained_check.py SOURCE_DIR. Exit 0: no such reference; 1: the offending lines are
printed as path:line: text.
"""
import os
import re
import subprocess
import sys

# What the repository must not refer to (case-insensitive), each with the reason shown on a hit.
FORBIDDEN = [
    (r"design\.md", "a design document outside the repository (see docs/reference/)"),
    (r"models\.md|style\.md", "a reference document outside the repository: cite its public source"),
    (r"\.\./shared|shared/(reference|seeds)", "a folder beside the repository"),
    (r"\.\./seeds/", "a folder beside the repository"),
    (r"/work/", "an absolute path of one machine"),
    (r"(?<![\w.~])/root/", "the home directory of root"),
]
# The home directory of whoever runs the check: a path below it is a path of this machine (an
# example such as /home/me/study.yaml in a document is not).
HOME = os.path.realpath(os.path.expanduser("~"))
if HOME not in ("/", "/root") and HOME.count("/") >= 2:
    FORBIDDEN.append((r"(?<![\w.~])" + re.escape(HOME) + r"(?![\w.-])", "this user's home directory"))
PATTERN = re.compile("|".join(f"(?:{p})" for p, _ in FORBIDDEN), re.IGNORECASE)
PATTERNS = [(re.compile(p, re.IGNORECASE), why) for p, why in FORBIDDEN]
SKIPPED_DIRS = {".git", "out", "__pycache__", ".cache"}


def tracked_files(source_dir):
    """Files git tracks or would add, relative to source_dir; None outside a git checkout."""
    try:
        listing = subprocess.run(
            ["git", "-C", source_dir, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            check=True, capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return [name for name in listing.stdout.decode("utf-8", "replace").split("\0") if name]


def walked_files(source_dir):
    """Every file below source_dir except version-control data and build trees."""
    out = []
    for directory, subdirs, files in os.walk(source_dir):
        subdirs[:] = [d for d in subdirs if d not in SKIPPED_DIRS
                      and not os.path.exists(os.path.join(directory, d, "CMakeCache.txt"))]
        out += [os.path.relpath(os.path.join(directory, f), source_dir) for f in files]
    return out


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    source_dir = os.path.abspath(sys.argv[1])
    own = os.path.realpath(__file__)
    files = tracked_files(source_dir)
    if files is None:
        print(f"{source_dir} is not a git checkout (or git is missing): checking every file below it")
        files = walked_files(source_dir)
    hits = []
    for name in sorted(set(files)):
        path = os.path.join(source_dir, name)
        if not os.path.isfile(path) or os.path.realpath(path) == own:
            continue
        with open(path, "rb") as stream:
            data = stream.read()
        if b"\0" in data[:8192]:
            continue  # binary
        text = data.decode("utf-8", "replace")
        if not PATTERN.search(text):
            continue
        for number, line in enumerate(text.splitlines(), 1):
            for pattern, why in PATTERNS:
                if pattern.search(line):
                    hits.append(f"{name}:{number}: {why}: {line.strip()[:160]}")
                    break
    if hits:
        print(f"{len(hits)} lines refer to something outside the repository:")
        print("\n".join(hits))
        return 1
    print(f"{len(files)} files checked: none refers to a document or path outside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
