#!/usr/bin/env python3
"""The repository stands alone: every path a tracked file mentions exists.

Scans every tracked text file for references to files (markdown links,
`folder/file.ext` paths in prose, comments and scripts) and fails, naming
the file and line, when one names a path that is neither in the repository
(relative to its root or to the mentioning file's folder) nor something a run
creates (runs/, build folders, temporary folders). References to documents
kept outside the repository are refused outright.

Usage: check_references.py REPO_ROOT
"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")

EXTS = "md|h|hpp|cpp|toml|py|sh|cmake|txt|json|csv|png|svg|dbw|vtu|pvd|in"
# A path: at least one folder, then a file name with a known extension.
PATH = re.compile(r"(?<![\w$/.{-])((?:\.\./|\./)?(?:[\w.+-]+/)+[\w.+-]+\.(?:" + EXTS + r"))(?![\w/])")
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
OUTSIDE = re.compile(r"\.\./shared|\b(?:MODELS|SCENARIOS)(?:-3D)?\.md\b|\bSTYLE\.md\b")
# Folders that runs, builds and tests create; paths under them are outputs.
CREATED = ("runs/", "build", "out/", "tmp/", "/", "~", "$", "<", "{", "path/", "my-", "mine/",
           # the layout of an installed copy (cmake --install)
           "include/debond/", "debond/", "lib/cmake/", "share/debond/")
# Files whose paths name throwaway trees they build themselves.
SYNTHETIC = {"tests/layers/test_check_layers.py"}


def tracked_files():
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True)
        return [f for f in out.stdout.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, subdirs, names in os.walk(root):
            subdirs[:] = [s for s in subdirs if not s.startswith((".", "build"))]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
        return files


def exists(ref, mentioned_in, known):
    ref = ref.rstrip(".,;:")
    # Relative to the root, to the mentioning file, to src/ (the include root)
    # and to a scenario folder (an `include` written from scenarios/paper/).
    bases = ["", "src", "scenarios/paper"]
    d = os.path.dirname(mentioned_in)
    while d:
        bases.append(d)
        d = os.path.dirname(d)
    for base in bases:
        p = os.path.normpath(os.path.join(base, ref))
        if p in known or os.path.exists(os.path.join(root, p)):
            return True
    return False


def main():
    files = tracked_files()
    known = set(files)
    known |= {os.path.dirname(f) for f in files}
    problems = []
    for f in files:
        if f.endswith((".png", ".svg", ".dbw", ".vtu")) or f in SYNTHETIC:
            continue
        try:
            text = open(os.path.join(root, f), encoding="utf-8").read()
        except (UnicodeDecodeError, OSError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line) and f != "tests/repo/check_references.py":
                problems.append(f"{f}:{n}: cites a document outside the repository: {line.strip()[:100]}")
                continue
            if re.match(r"\s*#\s*include\s*<", line):
                continue  # a system or library header
            if f.endswith((".cpp", ".h", ".hpp")) and not re.match(r"\s*#\s*include", line):
                # In C++ only comments cite files; string literals are test data,
                # some of it made (or deliberately missing) at run time.
                cut = line.find("//")
                line = line[cut:] if cut >= 0 else ""
            refs = [m.group(1) for m in PATH.finditer(line)]
            if f.endswith(".md"):
                refs += [m.group(1) for m in LINK.finditer(line) if "://" not in m.group(1)]
            for ref in refs:
                first = ref.split("/")[0]
                if ref.startswith(CREATED) or "*" in ref or "://" in ref:
                    continue
                if first.isupper() or len(first) == 1 or "no_such" in ref:
                    continue  # a placeholder (OUT/, PATH/, a/) or a name meant to be missing
                if not exists(ref, f, known):
                    problems.append(f"{f}:{n}: names '{ref}', which is not in the repository")
    for p in problems:
        print(p)
    print(f"{len(files)} tracked files checked, {len(problems)} reference(s) to missing paths")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
