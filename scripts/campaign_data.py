#!/usr/bin/python3
"""What scripts/paper_findings.py reads from a campaign's folders: a test's summary and
curve, our .vtp snapshots (raw appended data), the rows of a stage, tangents and line fits.
Not a command: imported by paper_findings.py and geometry_comparison.py."""
import csv
import glob
import json
import os
import xml.etree.ElementTree as ET

import numpy as np

# src/model/interaction_state.hpp, in the enum's order (the snapshots' `state` array)
STATES = ["tension", "softening", "compression_linear", "compression_hardening", "contact",
          "broken", "none"]
HARDENING, BROKEN = STATES.index("compression_hardening"), STATES.index("broken")
ACTIVE = [f"n_{s}" for s in STATES[:BROKEN]]  # intact links and touching contacts
MPA = 1e6
VTK_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1"}


class Skip(Exception):
    """A finding (or a test's row of one) that cannot be computed from what is there."""


# ---------------------------------------------------------------- reading

def load_run(name, folder, status="done"):
    """A test: name, folder, summary, curve ({column: array}, `stage` text), or None."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(folder, "curve.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise Skip("curve.csv has no rows")
        curve = {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "stage"}
        curve["stage"] = np.array([r["stage"] for r in rows])
    except (OSError, ValueError, KeyError, Skip) as e:
        print(f"skipping test {name} ({folder}): {e}")
        return None
    return {"name": name, "folder": folder, "status": status, "summary": summary,
            "curve": curve, "protocol": summary.get("protocol", "?"),
            "confinement": float(summary.get("confinement") or 0.0)}


def read_vtp(path):
    """One of our .vtp files (raw appended data, UInt64 byte counts, little endian) as
    {"points": (n, 3), "lines": (m, 2) point indices, NAME: each point or cell array}."""
    blob = open(path, "rb").read()
    start = blob.index(b"<AppendedData")
    head = ET.fromstring(blob[:start].decode() + "</VTKFile>")
    data = memoryview(blob)[blob.index(b"_", start) + 1:]  # offsets count from here
    out = {}
    for section in head.find("PolyData/Piece"):
        prefix = f"{section.tag.lower()}_" if section.tag in ("Verts", "Lines") else ""
        for array in section.iter("DataArray"):
            offset = int(array.get("offset"))
            size = int(np.frombuffer(data, "<u8", 1, offset)[0])
            dtype = np.dtype(VTK_TYPES[array.get("type")])
            values = np.frombuffer(data, dtype, size // dtype.itemsize, offset + 8)
            n = int(array.get("NumberOfComponents", "1"))
            out[prefix + array.get("Name")] = values.reshape(-1, n) if n > 1 else values
    out["points"] = out.pop("Points").reshape(-1, 3)
    if "lines_connectivity" in out:  # our lines are all two-point segments
        out["lines"] = out["lines_connectivity"].reshape(-1, 2)
    return out


def snapshot(run, kind, stage):
    """The `kind` (spheres, interactions) snapshot at `stage`'s end, or the latest before."""
    step = int(run["curve"]["step"][stage_rows(run, stage)[0][-1]])  # the stage's last row
    files = glob.glob(os.path.join(run["folder"], "snapshots", f"{kind}_*.vtp"))
    steps = sorted((int(os.path.basename(f)[len(kind) + 1:-4]), f) for f in files)
    before = [f for s, f in steps if s <= step]
    if not before:
        raise Skip(f"{run['name']}: no {kind} snapshot at or before step {step}")
    return before[-1]


# ---------------------------------------------------------------- curve helpers

def loading_stage(run):
    """The name of the stage the summary's results are read off."""
    analysed = run["summary"].get("analysed_stages", {})
    for key in ("loading", "hydrostatic"):
        if key in analysed:
            return analysed[key]["name"]
    return {"triaxial": "deviatoric", "uniaxial-compression": "compression"}.get(
        run["protocol"], "hydrostatic")


def stage_rows(run, stage=None):
    """The rows of a stage (default: the loading stage) and its start row (the row
    before its first: the previous stage's end)."""
    stage = stage or loading_stage(run)
    rows = np.flatnonzero(run["curve"]["stage"] == stage)
    if rows.size == 0:
        raise Skip(f"{run['name']}: no rows of stage '{stage}'")
    return rows, max(rows[0] - 1, 0)


def with_start(run, to_top=False):
    """The loading stage's start row, then its rows (to_top: up to its largest p)."""
    rows, start = stage_rows(run)
    rows = np.concatenate([[start], rows])
    return rows[: int(np.argmax(run["curve"]["p"][rows])) + 1] if to_top else rows


def peak_row(run):
    rows, start = stage_rows(run)
    return rows, start, rows[int(np.argmax(run["curve"]["q"][rows]))]


def tangent(x, y, window):
    """dy/dx by central differences over +-window rows (one-sided at the ends)."""
    i = np.arange(len(x))
    lo, hi = np.clip(i - window, 0, len(x) - 1), np.clip(i + window, 0, len(x) - 1)
    dx = x[hi] - x[lo]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(dx != 0, (y[hi] - y[lo]) / dx, np.nan)


def line_fit(x, y):
    """(intercept, slope, R^2) of the least-squares line through two points or more."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.size < 2 or np.ptp(x) == 0:
        raise Skip("fewer than two distinct points for a line fit")
    b, a = np.polyfit(x, y, 1)
    ss = np.sum((y - y.mean()) ** 2)
    return float(a), float(b), float(1 - np.sum((y - a - b * x) ** 2) / ss if ss else 1.0)


def at_confinement(runs, target, tol=0.05):
    near = [r for r in runs if abs(r["confinement"] - target) <= tol * target]
    return min(near, key=lambda r: abs(r["confinement"] - target)) if near else None


def table(runs, row, what):
    """One row per test (a test that cannot give one is left out with a message)."""
    out = []
    for run in runs:
        try:
            out.append({"test": run["name"], "confinement": run["confinement"], **row(run)})
        except (Skip, KeyError, TypeError) as e:
            print(f"  {run['name']} left out: {e}")
    if not out:
        raise Skip(f"no {what} test")
    return out


