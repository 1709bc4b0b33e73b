#!/usr/bin/env python3
"""Lists the longest functions of the C++ sources (lines from the opening line to the closing brace).

A function is found as a line that ends with '{' at brace depth 0 (or depth 1 inside a namespace or
class, for members and functions in namespaces) and that holds a '(' ... the heuristic reads text, so
it can miss a function written in an unusual style; it is for a reviewer's overview.
Usage: tools/function_lengths.py [--over N] [DIR...]   (default: sandbox render contact_models, N = 120)
"""
import os
import re
import sys

args = sys.argv[1:]
over = 120
if args[:1] == ['--over']:
    over = int(args[1]); args = args[2:]
roots = args or ['sandbox', 'render', 'contact_models']
HEAD = re.compile(r'^[\w:<>,\s\*&~\[\]"=]*?(?P<name>[\w:~]+(?:<[^()]*>)?)\s*\([^;]*\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+)?\s*\{\s*$')
found = []
for root in roots:
    for dp, _, fs in os.walk(root):
        for f in fs:
            if not f.endswith(('.cpp', '.h')):
                continue
            path = os.path.join(dp, f)
            lines = open(path, encoding='utf-8', errors='replace').read().split('\n')
            clean = [re.sub(r'//.*', '', re.sub(r'"(\\.|[^"\\])*"', '""', l)) for l in lines]
            depth, start, name = 0, None, None
            for i, code in enumerate(clean):
                if start is None:
                    # a signature may span lines: join the lines since the last statement, brace or blank
                    joined = ''
                    if code.rstrip().endswith('{'):
                        k = i
                        while k > 0 and i - k < 5 and clean[k - 1].strip() and not clean[k - 1].rstrip().endswith((';', '}', '{', ':')) \
                                and not clean[k - 1].lstrip().startswith('#'):
                            k -= 1
                        joined = ' '.join(l.strip() for l in clean[k:i + 1])
                    m = HEAD.search(joined.split(';')[-1].split('}')[-1]) if joined else None
                    if m and not re.match(r'\s*(if|for|while|switch|catch|namespace|struct|class|enum)\b', code) \
                            and m.group('name') not in ('if', 'for', 'while', 'switch', 'catch'):
                        start, name, base = i, m.group('name'), depth
                depth += code.count('{') - code.count('}')
                if start is not None and depth <= base:
                    n = i - start + 1
                    found.append((n, f'{path}:{start + 1}', name))
                    start = None
found.sort(reverse=True)
for n, where, name in found:
    if n > over:
        print(f'{n:5d}  {name}  {where}')
print(f'[functions] {sum(1 for n, _, _ in found if n > over)} over {over} lines, longest {found[0][0] if found else 0}')
