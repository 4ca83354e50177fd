#!/usr/bin/python3
"""Sizes the controller keeps: no source file over 500 lines, no function
over 100, and no function over 100 in the fit and the Ipopt runner.

    tests/layers/check_sizes.py [ROOT]       # check the tree (default: the repository)
    tests/layers/check_sizes.py --self-test  # the function finder on code it must measure

A function is a brace-delimited body at namespace or class scope whose head
has a parameter list (a lambda or a block inside a function is the
function's); its length runs from the first line of its head to its closing
brace. Exit 0 when every file keeps its sizes, 1 otherwise (one line each:
file, line, what is too long), 2 on bad usage. Standard library only.
"""
import os
import re
import sys

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 100
# Files held to MAX_FILE_LINES: the controller's. Held to MAX_FUNCTION_LINES:
# the controller's, and these two.
FILE_LIMITED = ["control", "include/lynxstack/control"]
FUNCTION_LIMITED = FILE_LIMITED + ["estimators/turntable_fit.cc", "ocp/ipopt_runner.cc"]


def code_only(line):
    """The line without comments and the contents of its literals."""
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return re.sub(r"//.*", "", line)


def functions(text):
    """(first line, number of lines, head) of each function in a C++ text."""
    lines = text.split("\n")
    out = []
    scopes = []  # brace depths that are namespaces or class bodies
    depth = 0
    head_start = None  # the line a declaration at scope level began on
    body = None  # (start line, head) of the function being read
    in_block_comment = False
    for i, raw in enumerate(lines):
        line = code_only(raw)
        if in_block_comment:
            if "*/" not in line:
                continue
            line = line.split("*/", 1)[1]
            in_block_comment = False
        # Inline comments (f(ctx, /*warm=*/true) {) go; the code around stays.
        line = re.sub(r"/\*.*?\*/", " ", line)
        if "/*" in line:
            line = line.split("/*", 1)[0]
            in_block_comment = True
        at_scope = depth == len(scopes) and body is None
        if at_scope and head_start is None and line.strip() and not line.strip().startswith("#"):
            head_start = i
        for ch in line:
            if ch == "{":
                if depth == len(scopes) and body is None:
                    head = " ".join(lines[head_start if head_start is not None else i:i + 1])
                    declared = head.split("{")[0]
                    if "(" not in declared.split(":")[0] and re.search(
                            r"\b(namespace|struct|class|union|enum)\b", declared):
                        scopes.append(depth)
                        head_start = None
                    elif "(" in declared:
                        body = (head_start if head_start is not None else i, declared.strip())
                    else:  # an initialiser, an enum body: not a function
                        body = (None, None)
                depth += 1
            elif ch == "}":
                depth -= 1
                if scopes and depth == scopes[-1] and body is None:
                    scopes.pop()
                    head_start = None
                elif depth == len(scopes) and body is not None:
                    if body[0] is not None:
                        out.append((body[0] + 1, i - body[0] + 1, body[1]))
                    body = None
                    head_start = None
            elif ch == ";" and depth == len(scopes) and body is None:
                head_start = None
    return out


def limited(path, prefixes):
    return any(path == p or path.startswith(p + "/") for p in prefixes)


def check(root):
    problems = []
    for top in sorted(set(p.split("/")[0] for p in FUNCTION_LIMITED)):
        for directory, subdirs, files in os.walk(os.path.join(root, top)):
            subdirs.sort()
            for f in sorted(files):
                if not f.endswith((".cc", ".h")):
                    continue
                path = os.path.relpath(os.path.join(directory, f), root)
                with open(os.path.join(root, path), errors="replace") as text:
                    content = text.read()
                n = content.count("\n")
                if limited(path, FILE_LIMITED) and n > MAX_FILE_LINES:
                    problems.append(f"{path}: {n} lines (at most {MAX_FILE_LINES})")
                if limited(path, FUNCTION_LIMITED):
                    for line, length, head in functions(content):
                        if length > MAX_FUNCTION_LINES:
                            problems.append(f"{path}:{line}: {head[:60]}... is {length} lines "
                                            f"(at most {MAX_FUNCTION_LINES})")
    return problems


def self_test():
    text = "\n".join([
        "namespace a {",                    # 1
        "namespace {",                      # 2
        "struct S {",                       # 3
        "  int f(int x) {",                 # 4: 3 lines
        "    return x;",
        "  }",
        "  int k = 0;",
        "};",
        "}  // namespace",
        "int g(int x,",                     # 10: 8 lines, a lambda and a brace in a string inside
        "      int y) {",
        "  auto h = [](int z) {",
        "    return z; /* { */",
        "  };",
        "  const char* s = \"{\";",
        "  return h(x) + y;",
        "}",
        "bool k(bool b) {",                 # 18: 4 lines, a brace after an inline comment
        "  if (k(/*b=*/true)) {",
        "  }",
        "}",
        "const int kTable[] = {1, 2, 3};",  # not a function
        "enum class E { kA, kB };",         # not a function
        "}  // namespace a",
    ])
    found = [(line, length) for line, length, _ in functions(text)]
    expected = [(4, 3), (10, 8), (18, 4)]
    if found != expected:
        print(f"check_sizes self-test: found {found}, expected {expected}", file=sys.stderr)
        return 1
    print("check_sizes self-test: the functions and their lengths found")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2:
        print("usage: check_sizes.py [ROOT] | --self-test", file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print("check_sizes:", p, file=sys.stderr)
    if problems:
        return 1
    print(f"check_sizes: the controller's files within {MAX_FILE_LINES} lines, its functions "
          f"and the fit's and the Ipopt runner's within {MAX_FUNCTION_LINES}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
