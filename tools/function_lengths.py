#!/usr/bin/env python3
"""Functions longer than a limit (default 120 lines), for the house rule in README.md's Layout.

A heuristic, not a parser: a definition is a line that opens a brace after a closing parenthesis
(not an if/for/while/switch/catch), at any depth, and its length runs to the matching brace.
Lambdas and tables inside a function count toward it.
    tools/function_lengths.py [--limit N] [FILES...]   (default: every src/ file git knows)
"""
import re
import subprocess
import sys

CONTROL = re.compile(r"^\s*(}\s*)?(if|for|while|switch|catch|else|do)\b")
OPENER = re.compile(r"\)\s*(const\s*)?(override\s*)?(noexcept\s*)?(->\s*[\w:<>&*, ]+)?\s*\{\s*$")


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//")[0]


def functions(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    code = [strip(l) for l in lines]
    for i, line in enumerate(code):
        if not OPENER.search(line) or CONTROL.match(line) or "[" in line.split("(")[0][-3:]:
            continue
        depth = 0
        for j in range(i, len(code)):
            depth += code[j].count("{") - code[j].count("}")
            if depth == 0:
                yield i + 1, j - i + 1, lines[i].strip()
                break


def main():
    args = sys.argv[1:]
    limit = 120
    if args[:1] == ["--limit"]:
        limit, args = int(args[1]), args[2:]
    files = args or [f for f in subprocess.check_output(["git", "ls-files", "src"]).decode().split()
                     if f.endswith((".cpp", ".h"))]
    found = 0
    for f in files:
        for line, length, text in functions(f):
            if length > limit:
                print(f"{f}:{line}: {length} lines: {text[:80]}")
                found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
