#!/usr/bin/env python3
"""Checks that the include lines of core/ go one way through its layers (core/layers.cmake).

usage: check_layers.py CORE_DIR LAYER=dir,dir,... [LAYER=...]   (layers bottom first)

Fails (exit 1), naming file:line and the include, when
  - a file includes a directory of a higher layer ("wrong-way include");
  - the directories of one layer include each other in a cycle;
  - core includes the applications (app/, ui/, tests/) or Qt;
  - a directory of core/ is in no layer.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def parse_layers(specs):
    layers, layer_of = [], {}
    for spec in specs:
        name, _, dirs = spec.partition("=")
        layers.append(name)
        for d in filter(None, dirs.split(",")):
            layer_of[d] = len(layers) - 1
    return layers, layer_of


def find_cycle(edges, nodes):
    """A cycle of the directed graph `edges` restricted to `nodes`, as a list of nodes, or None."""
    colour = {n: 0 for n in nodes}  # 0 unseen, 1 on the stack, 2 done
    stack = []

    def visit(n):
        colour[n] = 1
        stack.append(n)
        for m in sorted(edges.get(n, ())):
            if m not in colour:
                continue
            if colour[m] == 1:
                return stack[stack.index(m):] + [m]
            if colour[m] == 0:
                c = visit(m)
                if c:
                    return c
        stack.pop()
        colour[n] = 2
        return None

    for n in sorted(nodes):
        if colour[n] == 0:
            c = visit(n)
            if c:
                return c
    return None


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    core_dir = os.path.normpath(argv[1])
    layers, layer_of = parse_layers(argv[2:])
    problems = []
    edges = {}     # directory -> directories it includes
    example = {}   # (from, to) -> "file:line"
    checked = 0
    for top in sorted(os.listdir(core_dir)):
        if not os.path.isdir(os.path.join(core_dir, top)):
            continue
        if top not in layer_of:
            problems.append(f"core/{top}/ is in no layer (core/layers.cmake)")
            continue
        for dirpath, _, files in sorted(os.walk(os.path.join(core_dir, top))):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = "core/" + os.path.relpath(path, core_dir)
                with open(path, encoding="utf-8") as f:
                    for line_no, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        checked += 1
                        where, target = f"{rel}:{line_no}", m.group(2)
                        first = target.split("/")[0]
                        if first in ("app", "ui", "tests") or re.match(r"Q[A-Z0-9]|Qt", first):
                            problems.append(f"{where}: includes {target}: core includes neither "
                                            "the applications nor Qt")
                            continue
                        parts = target.split("/")
                        if m.group(1) != '"' or parts[0] != "core" or len(parts) < 3:
                            continue
                        to = parts[1]
                        if to not in layer_of:
                            problems.append(f"{where}: includes {target}: core/{to}/ is in no layer")
                            continue
                        if layer_of[to] > layer_of[top]:
                            problems.append(
                                f"{where}: wrong-way include of {target}: layer "
                                f"{layers[layer_of[top]]} (core/{top}) includes the higher layer "
                                f"{layers[layer_of[to]]} (core/{to})")
                        elif to != top:
                            edges.setdefault(top, set()).add(to)
                            example.setdefault((top, to), where)
    for index, layer in enumerate(layers):
        cycle = find_cycle(edges, [d for d, i in layer_of.items() if i == index])
        if cycle:
            steps = ", ".join(f"core/{a} -> core/{b} ({example[(a, b)]})"
                              for a, b in zip(cycle, cycle[1:]))
            problems.append(f"include cycle within layer {layer}: {steps}")
    for p in problems:
        print(p)
    order = " < ".join(layers)
    if problems:
        print(f"FAILED: {len(problems)} problem(s) in {checked} include lines; layers {order}")
        return 1
    print(f"OK: {checked} include lines go one way through the layers {order}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
