#!/usr/bin/python3
"""The floors of docs/ARCHITECTURE.md hold: every include of a project header
("X/...", <X/...>, "../X/...") in src/Y/ names a folder X on a lower floor than Y (or Y
itself), no file of src/ includes app/, every folder of src/ is on a floor, and no two
files include each other. The floors are read from the document's diagram line
(app -> calibrate, campaign -> ... -> core), so the document and the code cannot drift
apart. Usage: floors_check.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1]
doc = open(os.path.join(root, "docs", "ARCHITECTURE.md")).read()
line = next(l for l in doc.splitlines() if l.strip().startswith("app ->"))
floors = [[f.strip() for f in floor.split(",")] for floor in line.split("->")][::-1]
level = {f: i for i, floor in enumerate(floors) for f in floor}
include = re.compile(r'^\s*#\s*include\s*[<"]((?:\.\./)*)([A-Za-z_]+)/([^>"]+)[>"]', re.M)
src = os.path.join(root, "src")
problems, graph = [], {}
for dirpath, _, files in os.walk(src):
    rel = os.path.relpath(dirpath, src)
    folder = rel.split(os.sep)[0]
    if rel == ".":
        continue
    if folder not in level:
        problems.append(f"src/{folder}: on no floor of docs/ARCHITECTURE.md")
        continue
    for name in sorted(files):
        path = os.path.join(rel, name).replace(os.sep, "/")
        for up, inc, rest in include.findall(open(os.path.join(dirpath, name)).read()):
            graph.setdefault(path, set()).add(f"{inc}/{rest}")
            if inc == "app":
                problems.append(f"src/{path} includes app/")
            elif inc not in level and (up or os.path.isdir(os.path.join(src, inc))):
                problems.append(f"src/{path} includes {inc}/: on no floor")
            elif inc in level and inc != folder and level[inc] >= level[folder]:
                problems.append(f"src/{path} includes {inc}/: not a lower floor")
for a, targets in sorted(graph.items()):
    for b in sorted(targets):
        if a < b and a in graph.get(b, set()):
            problems.append(f"src/{a} and src/{b} include each other")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"floors hold: {' -> '.join(', '.join(f) for f in floors[::-1])}")
