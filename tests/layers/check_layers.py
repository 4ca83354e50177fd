#!/usr/bin/python3
"""The include graph of lynxstack's sources against its layers.

    tests/layers/check_layers.py [ROOT]      # check the tree (default: the repository)
    tests/layers/check_layers.py --self-test # the check on small trees it must refuse

A unit is a source file and its header, counted as one: `control/x.cc`
and `include/lynxstack/control/x.h` (or a private `control/x.h`) are the
unit control/x. A unit lives in the folder of its source (a public
header's folder is the one its path under include/lynxstack/ names;
`core` is `src`). An include is an edge from the including unit to the
included one. The check refuses, one line each:
  - an edge from a folder to one in a higher layer, or to another folder of
    the same layer (folders of one layer stand side by side, knowing
    nothing of each other): at the top level, and inside the folders that
    have layers of their own (the controller's);
  - a cycle of units, in a folder or across folders;
  - a source folder that is in no layer, and a quoted include it cannot
    find.
Exit 0 when the tree keeps its layers, 1 otherwise, 2 on bad usage.
Standard library only (Debian's python3).
"""
import os
import re
import sys
import tempfile

# The top level, lowest first; the folders of one layer side by side.
LAYERS = [
    ["src"],                        # the ground: kinematics, world, referee, the tick's vocabulary
    ["sim", "estimators", "ocp"],   # Bullet; Ceres; Ipopt
    ["control"],                    # the controller
    ["team"],                       # a team's script as a policy
    ["match"],                      # where the simulator meets the policies
    ["trials"],                     # batches in worker processes
    ["api"],                        # the entry points by name, their results as JSON
    ["app", "python"],              # the command; the Python package
    ["bench"],                      # benchmarks of all of it
]
# Folders with layers of their own inside, lowest first.
INNER_LAYERS = {
    "control": [
        ["control/belief", "control/motion"],  # what it believes; how the arm moves
        ["control/skills"],                    # pick, intercept, place, nudge, move, retreat
        ["control/policies"],                  # who decides
    ],
}

# Top-level folders that are no layer: the tests (above everything), and
# what holds no C++ of the library (build trees and hidden folders too).
NOT_LAYERS = {"tests", "include", "docs", "examples", "scripts", "notebooks_data", "cmake", "viewer"}

SOURCE_SUFFIXES = (".cc", ".h")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def folder_of(path):
    """The folder a file's unit lives in, as a path relative to the root."""
    parts = path.split("/")
    if parts[:2] == ["include", "lynxstack"]:
        module = parts[2]
        return "/".join(["src" if module == "core" else module] + parts[3:-1])
    return "/".join(parts[:-1])


def unit_of(path):
    return folder_of(path) + "/" + os.path.splitext(os.path.basename(path))[0]


def source_files(root):
    """Every C++ file of the source folders and of include/, relative to root."""
    out = []
    tops = sorted(d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d)) and
                  d not in NOT_LAYERS and not d.startswith((".", "build")))
    for top in tops + ["include"]:
        for directory, subdirs, files in os.walk(os.path.join(root, top)):
            subdirs[:] = sorted(d for d in subdirs if d != "node_modules")
            for f in sorted(files):
                if f.endswith(SOURCE_SUFFIXES):
                    out.append(os.path.relpath(os.path.join(directory, f), root))
    return out


def resolve(root, including, name, by_basename):
    """The file a quoted include names: under include/, beside the including
    file, or (a target's private include directory) the one file of that
    name elsewhere in the source folders. None if there is none."""
    candidates = []
    if name.startswith("lynxstack/"):
        candidates.append(os.path.join("include", name))
    candidates.append(os.path.normpath(os.path.join(os.path.dirname(including), name)))
    for c in candidates:
        if os.path.isfile(os.path.join(root, c)):
            return c
    matches = by_basename.get(name, [])
    return matches[0] if len(matches) == 1 else None


def rank(folder, layers):
    for i, layer in enumerate(layers):
        if folder in layer:
            return i
    return None


def layer_violation(a, b):
    """Why unit folder a may not include folder b, or None."""
    top_a, top_b = a.split("/")[0], b.split("/")[0]
    if top_a != top_b:
        ra, rb = rank(top_a, LAYERS), rank(top_b, LAYERS)
        if rb > ra:
            return f"{top_a} may not include {top_b}, a higher layer"
        if rb == ra:
            return f"{top_a} may not include {top_b}, beside it in the same layer"
        return None
    inner = INNER_LAYERS.get(top_a)
    if not inner or a == b:
        return None
    ra, rb = rank(a, inner), rank(b, inner)
    if rb > ra:
        return f"{a} may not include {b}, a higher layer of {top_a}"
    if rb == ra:
        return f"{a} may not include {b}, beside it in the same layer of {top_a}"
    return None


def cycles(edges):
    """The strongly connected components of more than one unit (Tarjan)."""
    index, low, on_stack, stack, out = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def check(root):
    """The violations in the tree at root, one line each."""
    problems = []
    files = source_files(root)
    by_basename = {}
    for f in files:
        by_basename.setdefault(os.path.basename(f), []).append(f)
    for f in files:
        folder = folder_of(f)
        top = folder.split("/")[0]
        if rank(top, LAYERS) is None:
            problems.append(f"{f}: its folder {top} is in no layer (tests/layers/check_layers.py)")
        elif INNER_LAYERS.get(top) and folder != top and rank(folder, INNER_LAYERS[top]) is None:
            problems.append(f"{f}: its folder {folder} is in no layer of {top}")
        elif INNER_LAYERS.get(top) and folder == top:
            problems.append(f"{f}: {top} has layers; the file belongs in one of them")
    edges, where = {}, {}
    for f in files:
        a = unit_of(f)
        edges.setdefault(a, set())
        with open(os.path.join(root, f), errors="replace") as text:
            for number, line in enumerate(text, start=1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = resolve(root, f, m.group(1), by_basename)
                if target is None:
                    if not m.group(1).endswith((".inc", "_files.h")):
                        problems.append(f"{f}:{number}: includes \"{m.group(1)}\", which is no "
                                        f"file of the source folders")
                    continue
                b = unit_of(target)
                if a == b:
                    continue
                edges[a].add(b)
                where.setdefault((a, b), f"{f}:{number}")
                why = layer_violation(folder_of(f), folder_of(target))
                if why:
                    problems.append(f"{f}:{number}: includes \"{m.group(1)}\": {why}")
    for component in cycles(edges):
        steps = [where[(a, b)] for a in component for b in component if (a, b) in where]
        problems.append("a cycle of includes among " + ", ".join(component) + " (" +
                        ", ".join(sorted(steps)) + ")")
    return problems


def self_test():
    """The check refuses each kind of violation on a small tree, and passes
    the same tree without it."""
    def tree(files):
        root = tempfile.mkdtemp(prefix="check_layers.")
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        return root

    good = {
        "include/lynxstack/core/a.h": "",
        "src/a.cc": '#include "lynxstack/core/a.h"\n',
        "include/lynxstack/ocp/p.h": '#include "lynxstack/core/a.h"\n',
        "ocp/p.cc": '#include "lynxstack/ocp/p.h"\n#include "q.h"\n',
        "ocp/q.h": "",
        "include/lynxstack/control/skills/c.h": '#include "lynxstack/ocp/p.h"\n',
        "control/skills/c.cc": '#include "lynxstack/control/skills/c.h"\n',
        "include/lynxstack/control/policies/d.h": '#include "lynxstack/control/skills/c.h"\n',
    }
    cases = {
        "a higher layer": {"src/a.cc": '#include "lynxstack/ocp/p.h"\n'},
        "beside it in the same layer": {"ocp/p.cc": '#include "lynxstack/sim/s.h"\n',
                                        "include/lynxstack/sim/s.h": ""},
        # r.cc includes t.h, t.h includes r.h: no file includes itself, but
        # a .cc and its header are one unit, and r and t include each other.
        "a cycle": {"ocp/r.cc": '#include "lynxstack/ocp/r.h"\n#include "lynxstack/ocp/t.h"\n',
                    "include/lynxstack/ocp/r.h": "",
                    "include/lynxstack/ocp/t.h": '#include "lynxstack/ocp/r.h"\n',
                    "ocp/t.cc": "",
                    "ocp/u.cc": '#include "lynxstack/ocp/t.h"\n',
                    "include/lynxstack/ocp/u.h": ""},
        "in no layer": {"widgets/w.cc": ""},
        "no file of the source folders": {"control/skills/c.cc": '#include "missing.h"\n'},
        # Inside the controller: a skill may not know a policy.
        "a higher layer of control": {
            "control/skills/c.cc": '#include "lynxstack/control/policies/d.h"\n'},
        "belongs in one of them": {"control/e.cc": ""},
    }
    failures = []
    if check(tree(good)):
        failures.append("the good tree: " + "; ".join(check(tree(good))))
    for expected, change in cases.items():
        found = check(tree({**good, **change}))
        if not any(expected in p for p in found):
            failures.append(f"not refused ({expected}): {found}")
    for f in failures:
        print("check_layers self-test:", f, file=sys.stderr)
    if failures:
        return 1
    print(f"check_layers self-test: the good tree passes; {len(cases)} violations refused")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2:
        print("usage: check_layers.py [ROOT] | --self-test", file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print("check_layers:", p, file=sys.stderr)
    if problems:
        print(f"check_layers: {len(problems)} violations of the layers", file=sys.stderr)
        return 1
    units = len({unit_of(f) for f in source_files(os.path.abspath(root))})
    print(f"check_layers: {units} units keep their layers, no cycles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
