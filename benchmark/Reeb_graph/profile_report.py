#!/usr/bin/env python3
# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-step profile of the Reeb graph builder from `perf script` output.

Each sample's call stack (recorded with --call-graph dwarf, inlined frames included) is
attributed to the step of the data flow whose function is the innermost one on the stack
(setup, order, classify, trace, cut, patches, assemble; on the loop-saddle path also sort,
sweeps, contour_tree, and the graph of the cut pieces); within each step the samples are
counted by the function that was running (the innermost frame that is not inlined, with the
user function that caused it for kernel frames such as page faults). Samples outside the
builder (mesh generation, the benchmark itself) are left out of the percentages.

usage: perf script -F comm,ip,sym | profile_report.py [--top K]
"""
import re
import sys
from collections import Counter, defaultdict

STEPS = [
    ("setup", re.compile(r"Reeb_graph_builder<.*>::(copy_input|Reeb_graph_builder)")),
    ("order", re.compile(r"Vertex_order<.*>::assign")),
    ("classify", re.compile(r"classify_vertices|classify_vertex<|check_mesh")),
    ("trace", re.compile(r"trace_saddle_contours|follow_level|saddles_in_processing_order")),
    ("cut", re.compile(r"Contour_cutter<")),
    ("patches", re.compile(r"label_patches")),
    ("assemble", re.compile(r"Reeb_graph_assembler<|glue_contour_trees|build_loop_saddle_graph")),
    # the loop-saddle path's own steps
    ("sort", re.compile(r"sort_indices_by_value|vertices_in_order")),
    ("sweeps", re.compile(r"make_sweep_graph|sweep_merge_tree|numbered_vertex_adjacency|is_settled|Saddle_sweep_visitor")),
    ("contour_tree", re.compile(r"merge_join_split_trees")),
    ("patches (cut graph)", re.compile(r"Cut_graph_maker<")),
    ("builder (other)", re.compile(r"Reeb_graph_builder<.*>::operator\(\)")),
]
ORDER = [s for s, _ in STEPS]
GENERIC = re.compile(r"^(std::|__gnu|CGAL::Properties::|boost::container::|operator new|operator delete|malloc|free|cfree|_int_|__mem|memcpy|memmove|memset)")


def strip_templates(name):
    """CGAL::Euler::add_face<Mesh, Array> -> CGAL::Euler::add_face."""
    out, depth = [], 0
    for ch in name:
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth = max(0, depth - 1)
        elif depth == 0:
            out.append(ch)
    s = "".join(out)
    s = re.sub(r"\(anonymous namespace\)::", "", s)
    s = re.sub(r"\(.*\)$", "", s) if not s.endswith("(inlined)") else s
    return s.strip()


def parse(lines):
    stack = []
    for line in lines:
        line = line.rstrip("\n")
        if not line.strip():
            if stack:
                yield stack
            stack = []
            continue
        if not line.startswith(("\t", " ")):
            continue  # the comm line that starts a sample
        m = re.match(r"\s*([0-9a-f]+)\s+(.*)$", line)
        if not m:
            continue
        addr, sym = m.group(1), m.group(2)
        inlined = sym.endswith("(inlined)")
        if inlined:
            sym = sym[: -len("(inlined)")].strip()
        stack.append((int(addr, 16) >= 0xFFFF000000000000, inlined, sym))
    if stack:
        yield stack


def main():
    top = 6
    if "--top" in sys.argv:
        top = int(sys.argv[sys.argv.index("--top") + 1])
    per_step = defaultdict(Counter)
    totals = Counter()
    outside = 0
    for stack in parse(sys.stdin):
        step = None
        for _, _, sym in stack:  # innermost first
            for name, rx in STEPS:
                if rx.search(sym):
                    step = name
                    break
            if step:
                break
        if step is None:
            outside += 1
            continue
        kernel_leaf = stack[0][0]
        running = None
        for is_kernel, inlined, sym in stack:
            if not is_kernel and not inlined:
                running = strip_templates(sym)
                break
        if running and GENERIC.match(running):
            # A container or allocator function: name the package / CGAL function that called it.
            caller = next((strip_templates(s) for k, i, s in stack
                           if not k and not GENERIC.match(strip_templates(s))), None)
            if caller:
                running = "%s (in %s)" % (running, caller)
        if kernel_leaf:
            kernel_fn = next((strip_templates(s) for k, i, s in stack if k and not i), "kernel")
            label = "[kernel] %s <- %s" % (kernel_fn, running or "?")
        else:
            label = running or strip_templates(stack[0][2])
        per_step[step][label] += 1
        totals[step] += 1
    inside = sum(totals.values())
    if inside == 0:
        print("no samples inside the builder")
        return
    print("samples inside the builder: %d (outside, e.g. mesh generation: %d)" % (inside, outside))
    for step in ORDER:
        if not totals[step]:
            continue
        print("\n%-16s %5.1f%% of the builder" % (step, 100.0 * totals[step] / inside))
        for label, k in per_step[step].most_common(top):
            print("    %5.1f%%  %s" % (100.0 * k / inside, label[:160]))


if __name__ == "__main__":
    main()
