#!/usr/bin/env python3
"""The layering rule of docs/architecture.md, checked on the sources.

Each folder with a CMakeLists.txt that defines a library is a layer. A file of layer L may include
"A/B/file.h" only if that header's folder is L itself or a library L links (directly or through the
libraries it links: the closure of its target_link_libraries). The link graph in the CMake files is
thus the one statement of who may use whom, and an include cannot go around it. Also checked: no
include cycle between files, and none between folders.

Usage: tools/check_layers.py [REPO]   (exit 0 when every rule holds; each breach on its own line)
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..'))
LIB_RE = re.compile(r'add_library\((\w+)\s+(?:STATIC|INTERFACE|SHARED|OBJECT)?')
LINK_RE = re.compile(r'target_link_libraries\((\w+)\s+(?:PUBLIC|PRIVATE|INTERFACE)?\s*([^)]*)\)', re.S)
INC_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layers():
    """folder -> library name, and library -> libraries it links (project libraries only)."""
    folder_lib, links = {}, {}
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if not d.startswith(('.', 'build')) and d not in ('tests', 'bench', 'tools', 'out')]
        if 'CMakeLists.txt' not in filenames or dirpath == ROOT:
            continue
        text = open(os.path.join(dirpath, 'CMakeLists.txt')).read()
        rel = os.path.relpath(dirpath, ROOT)
        for lib in LIB_RE.findall(text):
            folder_lib.setdefault(rel, lib)
            links.setdefault(lib, set())
        for lib, deps in LINK_RE.findall(text):
            links.setdefault(lib, set()).update(d for d in deps.split() if d.startswith('rasp_'))
    return folder_lib, links


def closure(lib, links, seen=None):
    seen = set() if seen is None else seen
    for d in links.get(lib, ()):
        if d not in seen:
            seen.add(d)
            closure(d, links, seen)
    return seen


def find_cycle(graph):
    """One cycle of a directed graph (dict node -> set of nodes), as a list, or None."""
    color, stack = {}, []

    def visit(n):
        color[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if color.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if color.get(m) is None:
                c = visit(m)
                if c:
                    return c
        stack.pop()
        color[n] = 2
        return None

    for n in sorted(graph):
        if color.get(n) is None:
            c = visit(n)
            if c:
                return c
    return None


def main():
    folder_lib, links = layers()
    problems = []
    file_graph, folder_graph = {}, {}
    for folder, lib in sorted(folder_lib.items()):
        allowed = closure(lib, links) | {lib}
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            if not name.endswith(('.h', '.cpp', '.in')):
                continue
            path = os.path.join(folder, name)
            for inc in INC_RE.findall(open(os.path.join(ROOT, path), encoding='utf-8').read()):
                if not os.path.exists(os.path.join(ROOT, inc)):
                    continue  # a system or generated header
                inc_folder = os.path.dirname(inc)
                file_graph.setdefault(path, set()).add(inc)
                if inc_folder != folder:
                    folder_graph.setdefault(folder, set()).add(inc_folder)
                inc_lib = folder_lib.get(inc_folder)
                if inc_lib is None:
                    problems.append(f'{path}: includes {inc}, which belongs to no layer library')
                elif inc_lib not in allowed:
                    problems.append(f'{path}: includes {inc} of {inc_lib}, which {lib} does not link '
                                    f'(it links: {", ".join(sorted(closure(lib, links))) or "nothing"})')
    # A header and its .cpp are one unit: a.cpp -> b.h -> ... -> a.h is a cycle between units.
    unit = lambda p: os.path.splitext(p)[0]
    unit_graph = {}
    for a, bs in file_graph.items():
        for b in bs:
            if unit(a) != unit(b):
                unit_graph.setdefault(unit(a), set()).add(unit(b))
    for what, graph in (('files', unit_graph), ('folders', folder_graph)):
        c = find_cycle(graph)
        if c:
            problems.append(f'include cycle between {what}: ' + ' -> '.join(c))
    cyc = find_cycle({k: v for k, v in links.items()})
    if cyc:
        problems.append('link cycle between libraries: ' + ' -> '.join(cyc))
    for p in problems:
        print(p)
    print(f'[layers] {len(folder_lib)} layer libraries, {sum(len(v) for v in file_graph.values())} project includes checked, '
          f'{len(problems)} problem(s)')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
