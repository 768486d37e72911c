#!/usr/bin/python3
"""The repository stands alone: no tracked file names the folder beside it (the developers'
shared reading material) or a path of a particular machine, and no link points outside the tree.

    check_standalone.py REPO_ROOT

Lists the tracked files with git where the tree is a checkout, else every file under the root
(a copied tree) outside build and output folders. Exit 1 with file:line for every hit.
"""
import os
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "validation"))
import qsrun  # noqa: E402

# Split so that this file does not match itself.
SIBLING = re.escape("../" + "shared")
# Absolute paths of a particular machine: home and work folders. /tmp and /usr are fine (every
# Debian machine has them, and the scratch folders are overridable).
MACHINE = r"(?<![\w.$])/(?:" + "|".join(["ho" + "me/", "ro" + "ot/", "Us" + "ers/", "wo" + "rk/", "fa" + "rm/",
                                          "mn" + "t/"]) + r")"
PATTERN = re.compile(SIBLING + "|" + MACHINE)
SKIP_DIRS = {".git", "build", "out", "__pycache__"}


def tracked(root):
    out = qsrun.git(["ls-files", "-z"], root)
    if out is not None:
        return [root / p for p in out.split("\0") if p]
    files = []  # not a checkout (or no git): every file
    for d, dirs, names in os.walk(root):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        files += [Path(d) / n for n in names]
    return files


def main():
    root = Path(sys.argv[1]).resolve()
    hits = []
    for f in tracked(root):
        if f.is_symlink():
            target = (f.parent / os.readlink(f)).resolve()
            if root not in target.parents and target != root:
                hits.append(f"{f.relative_to(root)}: link to {os.readlink(f)} outside the repository")
            continue
        if not f.is_file():
            continue
        try:
            text = f.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue  # binary
        for n, line in enumerate(text.splitlines(), 1):
            if PATTERN.search(line):
                hits.append(f"{f.relative_to(root)}:{n}: {line.strip()[:120]}")
    for h in hits:
        print(h)
    print(f"standalone: {len(hits)} path(s) outside the repository in {root}")
    return 1 if hits else 0


if __name__ == "__main__":
    sys.exit(main())
