"""Loading a big mesh: ours (read, check, compute normals) against VTK's reader + normals.

Writes a binary PLY of about ``--triangles`` triangles (a UV sphere, default 5,000,000, the
documented limit) into a temporary folder, then measures, each in a fresh subprocess so
peak memory (``resource.getrusage(RUSAGE_SELF).ru_maxrss``) is its own:

- ``ours``: ``vislight.mesh.read.read_mesh`` (header check, the file read: with numpy for
  this layout, a binary PLY of float triangles, through VTK's reader for others; the mesh
  checks: finite, indices, zero area, closed/winding) and
  ``vislight.normals.computed.compute_normals`` (welding, feature-angle splitting);
- ``vtk``: ``vtkPLYReader`` + ``vtkPolyDataNormals`` (feature angle 30, splitting on).

Each side runs ``--repeats`` times, alternating; the best time of each is compared, and
each repeat's pair (run back to back) and the CPU times are printed too, since the machine
is shared. Targets: time ratio <= 3, peak memory ratio <= 2.

    .venv/bin/python benchmarks/bench_mesh_load.py [--triangles 5000000] [--repeats 2]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
path, side = sys.argv[1], sys.argv[2]
import numpy as np
from vislight import _vtk as vtk
from vislight.mesh.read import read_mesh
from vislight.normals.computed import compute_normals
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
c0 = time.process_time()
t0 = time.perf_counter()
if side == "ours":
    mesh = read_mesh(path)
    t1 = time.perf_counter()
    out = compute_normals(mesh, "area", 30.0)
    n = out.n_points
else:
    r = vtk.vtkPLYReader()
    r.SetFileName(path)
    r.Update()
    t1 = time.perf_counter()
    f = vtk.vtkPolyDataNormals()
    f.SetInputConnection(r.GetOutputPort())
    f.SetFeatureAngle(30.0)
    f.SplittingOn()
    f.Update()
    n = f.GetOutput().GetNumberOfPoints()
t2 = time.perf_counter()
c2 = time.process_time()
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(json.dumps({"seconds": t2 - t0, "cpu_s": c2 - c0, "read_s": t1 - t0, "normals_s": t2 - t1,
                  "peak_mb": peak / 1024, "import_mb": base / 1024, "points": n}))
"""


def write_ply(path: Path, triangles: int) -> int:
    """A closed UV sphere of about ``triangles`` triangles as binary PLY; return the count."""
    import numpy as np

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    from vislight.core.geometry import sphere

    res = max(8, int(round((triangles + 2 * np.sqrt(triangles)) ** 0.5)))
    mesh = sphere(0.5, res)
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {mesh.n_points}\n"
            "property float x\nproperty float y\nproperty float z\n"
            f"element face {mesh.n_faces}\nproperty list uchar int vertex_indices\nend_header\n")
    faces = np.zeros(mesh.n_faces, dtype=[("n", "u1"), ("i", "<i4", 3)])
    faces["n"] = 3
    faces["i"] = mesh.faces
    with open(path, "wb") as f:
        f.write(head.encode())
        f.write(mesh.points.astype("<f4").tobytes())
        f.write(faces.tobytes())
    return mesh.n_faces


def measure(path: Path, side: str) -> dict:
    proc = subprocess.run([sys.executable, "-c", CHILD, str(path), side], capture_output=True,
                          text=True, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--triangles", type=int, default=5_000_000)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--write", metavar="PATH", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.write:
        print(write_ply(Path(args.write), args.triangles))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "big.ply"
        # written by a child: Linux keeps ru_maxrss across exec, so the parent stays small
        # and each measuring child starts from its own imports
        out = subprocess.run([sys.executable, __file__, "--write", str(path),
                              "--triangles", str(args.triangles)], capture_output=True,
                             text=True, check=True)
        n = int(out.stdout.strip())
        print(f"{path.name}: {n:,} triangles, {path.stat().st_size / 2**20:.0f} MB")
        runs: dict[str, list[dict]] = {"ours": [], "vtk": []}
        for _ in range(args.repeats):
            for side in ("vtk", "ours"):
                r = measure(path, side)
                runs[side].append(r)
                print(f"  {side:4s} {r['seconds']:7.2f} s, cpu {r['cpu_s']:6.2f} s (read "
                      f"{r['read_s']:.2f}, normals "
                      f"{r['normals_s']:.2f}), peak {r['peak_mb']:7.0f} MB "
                      f"(after imports {r['import_mb']:.0f}), {r['points']:,} points out")
    best = {s: min(r["seconds"] for r in rs) for s, rs in runs.items()}
    cpu = {s: min(r["cpu_s"] for r in rs) for s, rs in runs.items()}
    peak = {s: min(r["peak_mb"] for r in rs) for s, rs in runs.items()}
    t_ratio, m_ratio = best["ours"] / best["vtk"], peak["ours"] / peak["vtk"]
    # each repeat's own pair, run back to back: the spread says how much the load moved
    pairs = [o["seconds"] / v["seconds"] for o, v in zip(runs["ours"], runs["vtk"])]
    print(f"time ours/vtk: {t_ratio:.2f} (target <= 3; per repeat "
          f"{', '.join(f'{x:.2f}' for x in pairs)}); cpu time ours/vtk: "
          f"{cpu['ours'] / cpu['vtk']:.2f}; peak memory ours/vtk: {m_ratio:.2f} (target <= 2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
