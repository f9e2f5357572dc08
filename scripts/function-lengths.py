#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""List the C++ functions longer than a limit (default 100 lines), with file and line.

    scripts/function-lengths.py [--limit N] [FILES...]   (default: source/ scenes/ mesh_generators/)

A function is a brace block opened after a parameter list ')' at namespace or
class level (lambdas and control blocks count towards the function around
them). Comments and string literals are blanked first. Exit status 1 if any
function is over the limit.
"""
import argparse
import glob
import re
import sys


def blank(src):
    """Comments and literals replaced by spaces, newlines kept (so line numbers stay)."""
    keep_lines = lambda m: re.sub(r"[^\n]", " ", m.group(0))
    src = re.sub(r'R"\((.*?)\)"', keep_lines, src, flags=re.S)
    src = re.sub(r"/\*.*?\*/", keep_lines, src, flags=re.S)
    src = re.sub(r"//[^\n]*", "", src)
    src = re.sub(r'"(\\.|[^"\\\n])*"', '""', src)
    return re.sub(r"'(\\.|[^'\\\n])*'", "''", src)


CONTROL = re.compile(r"\b(if|for|while|switch|catch|else|do|try)\b")
AGGREGATE = re.compile(r"\b(namespace|class|struct|enum|union)\b")


def functions(path):
    src = blank(open(path).read())
    found, stack, line, start = [], [], 1, 0
    for i, c in enumerate(src):
        if c == "\n":
            line += 1
        elif c in ";{}":
            if c == "{":
                head = src[start:i].strip()
                inside_function = any(kind == "function" for kind, _, _ in stack)
                is_function = (not inside_function and head.endswith(")") or
                               re.search(r"\)\s*(const|override|noexcept|final|\s)*$", head)
                               or re.search(r"\)\s*:.*\)$", head, re.S)) and \
                    not CONTROL.match(head) and not AGGREGATE.search(head.split("(")[0]) and \
                    not inside_function and "=" not in head.split("(")[0]
                name = " ".join(head.split())[-70:]
                stack.append(("function" if is_function else "block", line, name))
            elif c == "}" and stack:
                kind, first, name = stack.pop()
                if kind == "function":
                    found.append((line - first + 1, path, first, name))
            start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("files", nargs="*")
    args = parser.parse_args()
    files = args.files or sorted(glob.glob("source/**/*.cc", recursive=True) + glob.glob("scenes/*.cc") +
                                 glob.glob("mesh_generators/*.cc"))
    all_functions = [f for path in files for f in functions(path)]
    over = sorted((f for f in all_functions if f[0] > args.limit), reverse=True)
    longest = max(all_functions, default=(0, "", 0, ""))
    print(f"{len(all_functions)} functions in {len(files)} files; the longest: "
          f"{longest[0]} lines ({longest[1]}:{longest[2]})")
    for n, path, first, name in over:
        print(f"  {n:4d} lines  {path}:{first}  {name}")
    print(f"over {args.limit} lines: {len(over)}")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
