#!/usr/bin/python3
"""The longest function bodies under a source folder (issue 16's evidence: under 80 lines).

    /usr/bin/python3 scripts/longest_functions.py [src] [count]

A function is a line that ends a signature with '{' (not a control statement), counted to its
closing brace at the same depth; comments and strings are blanked first. A heuristic for this
code base's style (clang-format, one definition per signature line), not a C++ parser."""
import pathlib
import re
import sys

CONTROL = re.compile(r"\s*(if|for|while|switch|else|do|catch)\b")
SIGNATURE = re.compile(r"\)\s*(const)?\s*(override)?\s*(noexcept)?\s*(->\s*[\w:<>]+)?\s*\{")


def functions(path):
    lines = path.read_text().splitlines()
    depth, start, name, at = 0, None, None, 0
    for i, line in enumerate(lines):
        code = re.sub(r'"(\\.|[^"\\])*"', '""', re.sub(r"//.*", "", line))
        if start is None and SIGNATURE.search(code) and not CONTROL.match(code) and not re.search(r"\b(if|for|while|switch)\s*\(", code):
            start, name, at = i, code.strip()[:90], depth
        depth += code.count("{") - code.count("}")
        if start is not None and depth <= at:
            yield i - start + 1, start + 1, name
            start = None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "src")
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    found = [(n, f"{p}:{line}", name) for p in sorted(root.rglob("*.[ch]pp")) for n, line, name in functions(p)]
    for n, where, name in sorted(found, reverse=True)[:count]:
        print(f"{n:4d}  {where}  {name}")


if __name__ == "__main__":
    main()
