#!/usr/bin/python3
"""The floors of docs/ARCHITECTURE.md hold: every #include "X/..." in src/Y/ names a folder
X on a lower floor than Y (or Y itself), and every folder of src/ is on a floor. The floors
are read from the document's diagram line (app -> calibrate, campaign -> ... -> core), so
the document and the code cannot drift apart. Usage: floors_check.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1]
doc = open(os.path.join(root, "docs", "ARCHITECTURE.md")).read()
line = next(l for l in doc.splitlines() if l.strip().startswith("app ->"))
floors = [[f.strip() for f in floor.split(",")] for floor in line.split("->")][::-1]
level = {f: i for i, floor in enumerate(floors) for f in floor}
problems = []
src = os.path.join(root, "src")
for folder in sorted(os.listdir(src)):
    if folder not in level:
        problems.append(f"src/{folder}: on no floor of docs/ARCHITECTURE.md")
        continue
    for name in sorted(os.listdir(os.path.join(src, folder))):
        text = open(os.path.join(src, folder, name)).read()
        for inc in re.findall(r'#include "([a-z_]+)/', text):
            if inc != folder and (inc not in level or level[inc] >= level[folder]):
                problems.append(f"src/{folder}/{name} includes {inc}/: not a lower floor")
# app/ is the top floor: it may include anything, but nothing includes it
for folder in sorted(os.listdir(src)):
    for name in sorted(os.listdir(os.path.join(src, folder))):
        if '#include "app/' in open(os.path.join(src, folder, name)).read():
            problems.append(f"src/{folder}/{name} includes app/")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"floors hold: {' -> '.join(', '.join(f) for f in floors[::-1])}")
