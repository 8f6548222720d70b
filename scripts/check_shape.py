#!/usr/bin/env python3
"""Reports source files over 800 lines and functions over 120 lines (outside tests).

Usage: scripts/check_shape.py [--max-file N] [--max-function N] [DIR...]
Exit status 1 when something is over a limit. Functions are found by brace matching on the
source with comments and string literals blanked: a block whose head (the text since the last
`;`, `{` or `}`) is a name with a parameter list, not a control statement, counts from its head
to its closing brace; lambdas and local classes count as part of the function that holds them.
"""
import argparse
import pathlib
import re
import sys

HEAD = re.compile(
    r"([~A-Za-z_][\w:~]*)\s*(?:<[^()]*>)?\s*\(.*\)\s*(?:const|override|noexcept|final|->[^{};]*|\s)*(?::.*)?$",
    re.S)
NOT_FUNCTIONS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "defined", "else"}


def blank(text):
    """Comments and string/char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length in lines) of every outermost function body in the file."""
    text = blank(path.read_text())
    stack = []  # one entry per open brace: (line of the head, is a function)
    found = []
    inside = 0  # open function bodies (their nested blocks and lambdas are part of them)
    last = 0  # end of the previous statement, block start or block end
    line = 1
    for i, ch in enumerate(text):
        if ch == "\n":
            line += 1
        elif ch == "{":
            head = " ".join(text[last:i].split())
            head = re.sub(r"^#.*?(?=\S+\s*\()", "", head)
            m = HEAD.search(head) if inside == 0 else None
            is_fn = bool(m) and m.group(1).split("::")[-1] not in NOT_FUNCTIONS
            start = line - text[last:i].lstrip().count("\n") if is_fn else line
            stack.append((start, is_fn, m.group(1) if is_fn else ""))
            inside += is_fn
            last = i + 1
        elif ch == "}":
            if stack:
                start, is_fn, name = stack.pop()
                if is_fn:
                    inside -= 1
                    found.append((name, start, line - start + 1))
            last = i + 1
        elif ch == ";":
            last = i + 1
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-file", type=int, default=800)
    ap.add_argument("--max-function", type=int, default=120)
    ap.add_argument("dirs", nargs="*", default=["core", "server", "client", "idl/src", "bench"])
    args = ap.parse_args()
    bad = 0
    for d in args.dirs:
        for path in sorted(pathlib.Path(d).rglob("*")):
            if path.suffix not in {".cpp", ".hpp", ".h"} or "tests" in path.parts:
                continue
            count = path.read_text().count("\n")
            if count > args.max_file:
                print(f"{path}: {count} lines (limit {args.max_file})")
                bad += 1
            for name, start, length in functions(path):
                if length > args.max_function:
                    print(f"{path}:{start}: {name}: {length} lines (limit {args.max_function})")
                    bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
