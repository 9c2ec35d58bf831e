"""Checks the ParaView snapshots of a `demcrete run`: reads DIR/spheres.pvd and
DIR/interactions.pvd and the last file of each (and DIR/bodies.pvd with the last
snapshot's file of every body, by the XML parse: triangles with a finite force and a unit
normal each), with ParaView when this runs under
pvpython, else with a strict XML parse of the headers and a read of the raw appended
arrays; then checks counts, array names and values against the run's summary.json.
Usage: [pv]python3 vtk_check.py DIR [SLICE_AXIS SLICE_POSITION SLICE_THICKNESS]
(DEMCRETE_VTK_READER=xml skips ParaView even where it is installed)"""
import json
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

READER = "xml"
if os.environ.get("DEMCRETE_VTK_READER", "paraview") == "paraview":
    try:
        from paraview.simple import PVDReader, servermanager  # ParaView's Python
        from vtk.util.numpy_support import vtk_to_numpy
        READER = "paraview"
    except ImportError:
        pass


def fail(message):
    sys.exit(f"FAIL: {message}")


def collection(path):
    root = ET.parse(path).getroot()  # strict: raises on malformed XML
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def read_xml(path):
    """(points, cells, {name: values}) of one of our .vtp files, without VTK."""
    blob = open(path, "rb").read()
    head, _, rest = blob.partition(b"<AppendedData")
    header = ET.fromstring(head.decode() + "</VTKFile>")  # the XML part, strictly
    data = rest[rest.index(b"_") + 1:]
    piece = header.find("PolyData/Piece")
    arrays = {}
    for array in piece.iter("DataArray"):
        offset = int(array.get("offset"))
        (size,) = struct.unpack_from("<Q", data, offset)
        code = {"Float64": "d", "Int32": "i", "Int64": "q"}[array.get("type")]
        count = size // struct.calcsize(code)
        values = struct.unpack_from(f"<{count}{code}", data, offset + 8)
        n = int(array.get("NumberOfComponents"))
        arrays[array.get("Name")] = [values[i:i + n] for i in range(0, count, n)] if n > 1 \
            else list(values)
    cells = sum(int(piece.get(kind, "0"))
                for kind in ("NumberOfVerts", "NumberOfLines", "NumberOfPolys"))
    return int(piece.get("NumberOfPoints")), cells, arrays


def read_paraview(pvd):
    reader = PVDReader(FileName=pvd)
    reader.UpdatePipelineInformation()
    reader.UpdatePipeline(reader.TimestepValues[-1])
    data = servermanager.Fetch(reader)
    arrays = {}
    for fields in (data.GetPointData(), data.GetCellData()):
        for i in range(fields.GetNumberOfArrays()):
            arrays[fields.GetArrayName(i)] = vtk_to_numpy(fields.GetArray(i)).tolist()
    arrays["Points"] = vtk_to_numpy(data.GetPoints().GetData()).tolist()
    return data.GetNumberOfPoints(), data.GetNumberOfCells(), arrays


def main():
    run = sys.argv[1]
    summary = json.load(open(f"{run}/summary.json"))
    sliced = len(sys.argv) == 5
    loaded = {}
    for name in ("spheres", "interactions"):
        series = collection(f"{run}/{name}.pvd")
        if len(series) != summary["snapshots"]:
            fail(f"{name}.pvd lists {len(series)} files, summary says {summary['snapshots']}")
        if [t for t, _ in series] != sorted(t for t, _ in series):
            fail(f"{name}.pvd: times not increasing")
        last = f"{run}/{series[-1][1]}"
        loaded[name] = read_paraview(f"{run}/{name}.pvd") if READER == "paraview" \
            else read_xml(last)
    points, cells, a = loaded["spheres"]
    for key in ("radius", "displacement", "velocity", "broken_links", "sample_index"):
        if key not in a:
            fail(f"spheres: no array {key}")
    if cells != points:
        fail(f"spheres: {cells} vertices for {points} points")
    if not sliced:
        if points != summary["n_particles"]:
            fail(f"spheres: {points} points, {summary['n_particles']} spheres")
        if sum(a["broken_links"]) != 2 * summary["broken_links"]:
            fail(f"broken links per sphere sum to {sum(a['broken_links'])}, "
                 f"2 x {summary['broken_links']} expected")
        if sorted(a["sample_index"]) != list(range(points)):
            fail("sample_index is not a permutation")
    else:
        axis = "xyz".index(sys.argv[2])
        centre, thickness = float(sys.argv[3]), float(sys.argv[4])
        if not 0 < points < summary["n_particles"]:
            fail(f"slice: {points} of {summary['n_particles']} spheres")
        for p in a["Points"]:
            if abs(p[axis] - centre) > thickness / 2 + 1e-12:
                fail(f"slice: a sphere at {p} is outside it")
    if any(not (0 < r < 1) for r in a["radius"]):
        fail("spheres: a radius out of range")
    ipoints, icells, b = loaded["interactions"]
    if ipoints != points:
        fail("interactions: not the spheres' points")
    for key in ("normal_force", "shear_force", "state", "link"):
        if key not in b or len(b[key]) != icells:
            fail(f"interactions: array {key} missing or of the wrong length")
    if icells == 0:
        fail("interactions: no lines")
    if set(b["state"]) - set(range(7)) or set(b["link"]) - {0, 1}:
        fail("interactions: state or link codes out of range")
    if not all(math.isfinite(f) for f in b["normal_force"]) or min(b["shear_force"]) < 0:
        fail("interactions: forces not finite or a negative shear magnitude")
    if not sliced and sum(1 for s in b["state"] if s == 0) == 0:
        fail("interactions: no link in tension at the end of a tension test")
    bodies = check_bodies(run, summary["snapshots"])
    print(f"vtk ({READER}): {points} spheres, {icells} interactions, {len(a)} sphere arrays, "
          f"{bodies} bodies: ok")


def check_bodies(run, snapshots):
    """The bodies' collection: the same parts at every time, each file of the last parses."""
    root = ET.parse(f"{run}/bodies.pvd").getroot()
    entries = [(float(d.get("timestep")), int(d.get("part")), d.get("file"))
               for d in root.iter("DataSet")]
    parts = sorted({p for _, p, _ in entries})
    if not parts or len(entries) != len(parts) * snapshots:
        fail(f"bodies.pvd: {len(entries)} files for {len(parts)} bodies and {snapshots} snapshots")
    last = max(t for t, _, _ in entries)
    for _, part, file in (e for e in entries if e[0] == last):
        points, cells, arrays = read_xml(f"{run}/{file}")
        if points < 3 or cells < 1:
            fail(f"body {part}: {points} points, {cells} triangles")
        for key in ("force", "normal"):
            if len(arrays.get(key, [])) != cells:
                fail(f"body {part}: array {key} missing or of the wrong length")
        if not all(math.isfinite(c) for f in arrays["force"] for c in f):
            fail(f"body {part}: a force is not finite")
        if any(abs(math.sqrt(sum(c * c for c in n)) - 1) > 1e-9 for n in arrays["normal"]):
            fail(f"body {part}: a normal is not a unit vector")
    return len(parts)


if __name__ == "__main__":
    main()
