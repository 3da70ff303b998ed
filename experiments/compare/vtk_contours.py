#!/usr/bin/env python3
"""VTK's vtkVoxelContoursToSurfaceFilter on voxlab contour stacks: the comparison surface for
chapter 6's reconstruction (contour.field + iso.*).

Setup (once):
    python3 -m venv /tmp/vtkvenv && /tmp/vtkvenv/bin/pip install vtk
Run (from the repository root):
    /tmp/vtkvenv/bin/python experiments/compare/vtk_contours.py IN.contours OUT.ply [--spacing S] [--repeats N]
    /tmp/vtkvenv/bin/python experiments/compare/vtk_contours.py --batch IN_DIR OUT_DIR [--spacing S] [--repeats N]
    /tmp/vtkvenv/bin/python experiments/compare/vtk_contours.py --sphere OUT.contours [--radius 20] [--dz 2.5]

Single file: prints the filter time and the triangle count. --batch: every *.contours in IN_DIR
(sorted by name) -> OUT_DIR/<name>.ply, and OUT_DIR/vtk_contours.csv with columns
name,triangles,ms. --sphere writes a test stack: circles of a sphere (centre 0) on the planes
z = k * dz, |z| < radius, each circle a regular polygon with about 4 points per world unit.

How the filter is driven (it has strict input rules, see vtkVoxelContoursToSurfaceFilter.h):
  * It rasterises every slice onto a fixed grid of step 1 in its input coordinates, with z the
    slice number: input z must be consecutive integers and slice k must have z = zmin + k (it
    matches z exactly). So the slices must be EVENLY SPACED: dz is the smallest gap between
    slices; every slice must lie on zmin + k * dz (within 1e-6 * dz), missing planes become
    empty slices, anything else is an error.
  * In plane, the contours are scaled by 1 / S (--spacing S, world units per grid step; default
    1, the thesis's 1-unit grid of the phantoms), so the grid step is S in world units. Points are
    not rounded to integers (the header asks for integer coordinates only so that vertices fall
    between the grid rows at half-integers; rounding would move every point by up to S/2).
  * The filter's Spacing ivar is left at (1, 1, 1) (it scales grid indices but not the grid
    origin, mixing units), and its output is mapped back to world coordinates here:
    x = S * x', y = S * y', z = zmin + dz * z'.
  * MemoryLimitInBytes is set to the whole distance volume (4 bytes * nx * ny * (slices + 2))
    plus 1 MiB, so the volume is processed in ONE chunk: with several chunks the appended pieces
    are not welded at the chunk boundaries (duplicate vertices, an open mesh). The output is then
    welded anyway with vtkCleanPolyData (tolerance 0: only identical points merge), lines and
    vertices from collapsed triangles are dropped, and the triangles are oriented outward
    (the signed volume is made positive).
  * The filter closes the surface with an empty plane one slice beyond each end, so its caps
    are flat at the outermost contours.
The time (ms) is that of the filter's Update plus the weld, excluding file I/O, the median of
--repeats runs. The .ply is binary little endian (written directly: float x y z, uchar + int indices), readable by voxlab's readMesh
(OpenMesh), e.g. through source.mesh.
"""
import argparse
import csv
import math
import os
import re
import statistics
import sys
import time

import vtk

# The C++ reader's numbers (std::from_chars, general format, optional sign).
NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


class ContourError(Exception):
    pass


def parse_contours(path):
    """The voxlab-contours 1 format (the README; engine/contour/contour_io.cpp). Returns
    (name, [(z, [(closed, label, [(x, y), ...]), ...]), ...]) sorted by z, equal z merged."""
    with open(path, "r", encoding="utf-8") as f:
        lines = f.read().split("\n")

    def fail(line, col, msg):
        raise ContourError(f"{path}:{line}:{col}: {msg}")

    def tokens(s):
        out, i = [], 0
        while i < len(s):
            while i < len(s) and s[i] in " \t\r":
                i += 1
            if i >= len(s):
                break
            j = i
            while j < len(s) and s[j] not in " \t\r":
                j += 1
            out.append((s[i:j], i + 1))
            i = j
        return out

    def number(tok, line, col, what):
        v = float(tok) if NUMBER.fullmatch(tok) else math.nan
        if not math.isfinite(v):
            fail(line, col, f"expected a number ({what}), found '{tok}'")
        return v

    name, slices, magic = "", {}, False
    cur_z, cur = None, None
    start_line = start_col = 0
    for n, raw in enumerate(lines, 1):
        s = raw.split("#", 1)[0]
        t = tokens(s)
        if not t:
            continue
        k, col = t[0]
        if not magic:
            if k != "voxlab-contours":
                fail(n, col, f"expected 'voxlab-contours 1' (the first line of a contour file), found '{k}'")
            if len(t) < 2 or t[1][0] != "1":
                fail(n, col, "expected format version 1")
            magic = True
        elif cur is not None:
            if k == "end":
                closed, label, pts = cur
                if closed and len(pts) >= 2 and pts[0] == pts[-1]:
                    pts.pop()
                need = 3 if closed else 2
                if len(pts) < need:
                    fail(n, col, f"expected at least {need} points, found {len(pts)} (the contour started at line {start_line})")
                slices.setdefault(cur_z, []).append(cur)
                cur = None
            else:
                if k in ("slice", "contour", "name"):
                    fail(n, col, f"expected 'end' before '{k}' (the contour started at line {start_line} is not ended)")
                x = number(k, n, col, "the point's x")
                if len(t) < 2:
                    fail(n, col + len(k), "expected the point's y after its x")
                y = number(t[1][0], n, t[1][1], "the point's y")
                if len(t) > 2:
                    fail(n, t[2][1], "expected end of line after the point's y")
                cur[2].append((x, y))
        elif k == "name":
            name = s[col - 1 + len(k):].strip()
        elif k == "slice":
            if len(t) < 2:
                fail(n, col + len(k), "expected the slice's z after 'slice'")
            cur_z = number(t[1][0], n, t[1][1], "the slice's z")
            slices.setdefault(cur_z, [])
        elif k == "contour":
            if cur_z is None:
                fail(n, col, "expected 'slice <z>' before the first 'contour'")
            rest = s[col - 1 + len(k):].strip()
            closed = True
            if len(t) >= 2 and t[1][0] in ("open", "closed"):
                closed = t[1][0] == "closed"
                rest = s[t[1][1] - 1 + len(t[1][0]):].strip()
            cur = (closed, rest or f"{path}:{n}", [])
            start_line, start_col = n, col
        elif k == "end":
            fail(n, col, "expected 'contour' before 'end' (no contour is open)")
        else:
            fail(n, col, f"expected 'slice', 'contour' or 'name', found '{k}'")
    if not magic:
        fail(1, 1, "expected 'voxlab-contours 1' (the first line of a contour file), found the end of the file")
    if cur is not None:
        fail(start_line, start_col, "expected 'end' closing this contour before the end of the file")
    return name, sorted(slices.items())


def slice_numbers(zs):
    """Evenly spaced slice numbers for the filter: (zmin, dz, [k per slice])."""
    if len(zs) == 1:
        return zs[0], 1.0, [0]
    dz = min(b - a for a, b in zip(zs, zs[1:]))
    ks = []
    for z in zs:
        k = round((z - zs[0]) / dz)
        if abs(zs[0] + k * dz - z) > 1e-6 * dz:
            raise ContourError(
                f"slices not evenly spaced: z = {z} is not on {zs[0]} + k * {dz} "
                "(vtkVoxelContoursToSurfaceFilter needs contours on evenly spaced slices)")
        ks.append(k)
    return zs[0], dz, ks


# The filter's scan conversion loses contours whose vertices lie exactly on its grid rows (points
# cut from a mesh on a grid often do: it then returns no triangles at all). Every point is moved by
# this fraction of a grid step in x and y before the filter and moved back afterwards.
JITTER = 1.0 / 1024


def build_polydata(slices, spacing):
    """Closed polygons in filter coordinates (x / S, y / S, slice number), lowest z first."""
    zmin, dz, ks = slice_numbers([z for z, _ in slices])
    pts, polys = vtk.vtkPoints(), vtk.vtkCellArray()
    for (z, contours), k in zip(slices, ks):
        for closed, label, p in contours:
            if not closed:
                raise ContourError(f"contour '{label}' at z = {z} is open (the filter needs closed contours)")
            polys.InsertNextCell(len(p))
            for x, y in p:
                polys.InsertCellPoint(pts.InsertNextPoint(x / spacing + JITTER, y / spacing + JITTER, float(k)))
    # The filter's grid spans int(xmax - xmin + 2) columns from xmin - 0.5: with non-integer
    # bounds the last column can fall inside the outermost contour and cut the surface open.
    # Two vertex cells (not read as contours, but counted in the bounds) pad the bounds to
    # integers at least one grid step beyond the contours.
    b = pts.GetBounds()
    verts = vtk.vtkCellArray()
    for x, y in ((math.floor(b[0]) - 1, math.floor(b[2]) - 1), (math.ceil(b[1]) + 1, math.ceil(b[3]) + 1)):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(pts.InsertNextPoint(float(x), float(y), 0.0))
    pts.Modified()  # InsertNextPoint does not invalidate the cached bounds
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    pd.SetVerts(verts)
    return pd, zmin, dz, len(ks) and ks[-1] + 1


def reconstruct(pd, zmin, dz, nslices, spacing):
    """Runs the filter in one chunk, welds, maps to world coordinates; returns (polydata, ms)."""
    b = pd.GetBounds()
    nx, ny = int(b[1] - b[0] + 2), int(b[3] - b[2] + 2)
    t0 = time.perf_counter()
    f = vtk.vtkVoxelContoursToSurfaceFilter()
    f.SetInputData(pd)
    f.SetSpacing(1.0, 1.0, 1.0)
    f.SetMemoryLimitInBytes(4 * nx * ny * (nslices + 3) + (1 << 20))
    f.Update()
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(f.GetOutputPort())
    clean.PointMergingOn()
    clean.SetTolerance(0.0)
    clean.ConvertLinesToPointsOff()
    clean.ConvertPolysToLinesOn()
    clean.Update()
    ms = (time.perf_counter() - t0) * 1000.0
    out = vtk.vtkPolyData()
    out.DeepCopy(clean.GetOutput())
    out.SetLines(vtk.vtkCellArray())
    out.SetVerts(vtk.vtkCellArray())
    out.SetStrips(vtk.vtkCellArray())
    out.GetPointData().Initialize()
    # Back to world coordinates.
    p = out.GetPoints()
    for i in range(p.GetNumberOfPoints()):
        x, y, z = p.GetPoint(i)
        p.SetPoint(i, (x - JITTER) * spacing, (y - JITTER) * spacing, zmin + z * dz)
    # Orient outward: positive signed volume.
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(out)
    tri.Update()
    out = tri.GetOutput()
    if out.GetNumberOfPolys() > 0 and signed_volume(out) < 0:
        rev = vtk.vtkReverseSense()
        rev.SetInputData(out)
        rev.Update()
        out = rev.GetOutput()
    return out, ms


def signed_volume(pd):
    pts = pd.GetPoints()
    polys = pd.GetPolys()
    polys.InitTraversal()
    ids = vtk.vtkIdList()
    v = 0.0
    while polys.GetNextCell(ids):
        if ids.GetNumberOfIds() != 3:
            continue
        a, b, c = (pts.GetPoint(ids.GetId(i)) for i in range(3))
        v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]))
    return v / 6.0


def write_ply(pd, path):
    """Binary little-endian PLY (float x y z; uchar count + int32 indices), written directly:
    vtkPLYWriter's obj_info header line makes OpenMesh print a warning on every read."""
    import numpy as np
    from vtk.util import numpy_support

    pts = numpy_support.vtk_to_numpy(pd.GetPoints().GetData()).astype("<f4")
    conn = numpy_support.vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).astype("<i4").reshape(-1, 3)
    faces = np.zeros(len(conn), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    faces["n"] = 3
    faces["v"] = conn
    header = ("ply\nformat binary_little_endian 1.0\ncomment vtkVoxelContoursToSurfaceFilter (experiments/compare/vtk_contours.py)\n"
              f"element vertex {len(pts)}\nproperty float x\nproperty float y\nproperty float z\n"
              f"element face {len(conn)}\nproperty list uchar int vertex_indices\nend_header\n")
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(pts.tobytes())
        f.write(faces.tobytes())
    os.replace(tmp, path)


def run_one(path, out_ply, spacing, repeats):
    _, slices = parse_contours(path)
    if not slices:
        raise ContourError(f"{path}: no slices")
    pd, zmin, dz, nslices = build_polydata(slices, spacing)
    times, surf = [], None
    for _ in range(max(1, repeats)):
        surf, ms = reconstruct(pd, zmin, dz, nslices, spacing)
        times.append(ms)
    write_ply(surf, out_ply)
    return surf.GetNumberOfPolys(), statistics.median(times), surf


def make_sphere(path, radius, dz):
    lines = ["# circles of a sphere of radius %g about the origin, slices every %g" % (radius, dz),
             "voxlab-contours 1", "name sphere r=%g dz=%g" % (radius, dz)]
    kmax = int(math.ceil(radius / dz)) - 1
    for k in range(-kmax, kmax + 1):
        z = k * dz
        r = math.sqrt(radius * radius - z * z)
        n = max(8, int(math.ceil(2 * math.pi * r * 4)))
        lines += [f"slice {z!r}", f"contour z{k}"]
        lines += [f"{r * math.cos(2 * math.pi * i / n)!r} {r * math.sin(2 * math.pi * i / n)!r}" for i in range(n)]
        lines.append("end")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("input", help="IN.contours (or IN_DIR with --batch, OUT.contours with --sphere)")
    ap.add_argument("output", nargs="?", help="OUT.ply (or OUT_DIR with --batch)")
    ap.add_argument("--spacing", type=float, default=1.0, help="in-plane grid step of the filter, world units (default 1)")
    ap.add_argument("--repeats", type=int, default=1, help="timed runs; the median is reported")
    ap.add_argument("--batch", action="store_true", help="every *.contours of the input directory")
    ap.add_argument("--sphere", action="store_true", help="write a sphere test stack to INPUT and exit")
    ap.add_argument("--radius", type=float, default=20.0)
    ap.add_argument("--dz", type=float, default=2.5)
    a = ap.parse_args()
    if a.spacing <= 0:
        ap.error("--spacing must be positive")
    try:
        if a.sphere:
            make_sphere(a.input, a.radius, a.dz)
            print(f"wrote {a.input}")
            return 0
        if a.output is None:
            ap.error("missing OUT")
        if a.batch:
            os.makedirs(a.output, exist_ok=True)
            rows = []
            for fn in sorted(os.listdir(a.input)):
                if not fn.endswith(".contours"):
                    continue
                name = fn[: -len(".contours")]
                tris, ms, _ = run_one(os.path.join(a.input, fn), os.path.join(a.output, name + ".ply"), a.spacing, a.repeats)
                rows.append((name, tris, ms))
                print(f"{name}: {tris} triangles, {ms:.3f} ms")
            csv_path = os.path.join(a.output, "vtk_contours.csv")
            with open(csv_path + ".tmp", "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["name", "triangles", "ms"])
                for name, tris, ms in rows:
                    w.writerow([name, tris, f"{ms:.3f}"])
            os.replace(csv_path + ".tmp", csv_path)
            print(f"wrote {csv_path} ({len(rows)} stacks)")
        else:
            tris, ms, _ = run_one(a.input, a.output, a.spacing, a.repeats)
            print(f"{a.input}: {tris} triangles, {ms:.3f} ms (vtkVoxelContoursToSurfaceFilter, spacing {a.spacing:g}) -> {a.output}")
    except ContourError as e:
        print(f"vtk_contours: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
