"""Bad mesh files: each an error or a repair with a warning; valid files still read."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vislight.core.errors import MeshError
from vislight.mesh.checks import check_mesh, is_closed, signed_volume
from vislight.mesh.read import read_mesh

MESHES = Path(__file__).parent / "bad_input" / "meshes"

ERRORS = {
    "empty.ply": "the file is empty",
    "truncated.ply": "truncated",
    "truncated_binary.ply": "truncated",
    "truncated.stl": "truncated or not STL",
    "truncated_ascii.stl": "truncated ASCII STL",
    "noise.stl": "not STL",
    "noise.ply": "not a PLY file",
    "noise.obj": "binary bytes",
    "not_a_mesh.ply": "not a PLY file",
    "nan_vertex.obj": "NaN or Inf",
    "point_cloud.ply": "no faces",
    "lines_only.obj": "no faces",
    "bad_index.obj": "do not exist",
    "all_zero_area.obj": "zero area",
    "unknown_format.xyz": "unknown mesh format",
    "noise.vtp": "not a VTK XML file",
    "truncated.vtp": "truncated",
    "truncated.vtk": "truncated",
}


@pytest.mark.parametrize("name", list(ERRORS))
def test_bad_mesh_is_one_clean_error(name, capfd):
    with pytest.raises(MeshError) as info:
        read_mesh(MESHES / name)
    line = info.value.one_line()
    assert line.startswith(str(MESHES / name)) and ERRORS[name] in line
    assert "\n" not in line
    captured = capfd.readouterr()
    assert captured.err == "" and captured.out == "", "VTK printed something"


def test_quads_are_triangulated():
    mesh = read_mesh(MESHES / "quads.obj")
    assert mesh.n_faces == 12 and mesh.n_points == 8
    assert any("triangulated 6 polygons" in w for w in mesh.info["warnings"])
    assert signed_volume(mesh.points, mesh.faces) == pytest.approx(1.0)


def test_zero_area_faces_are_dropped():
    mesh = read_mesh(MESHES / "zero_area_faces.obj")
    assert mesh.n_faces == 4
    p = mesh.points[mesh.faces]
    assert np.all(np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1) > 0)
    assert any("dropped 1 of 5" in w for w in mesh.info["warnings"])


def test_inward_mesh_is_flipped_outward():
    mesh = read_mesh(MESHES / "inward.obj")
    assert is_closed(mesh.faces)
    assert signed_volume(mesh.points, mesh.faces) == pytest.approx(1 / 6)
    assert any("wound inward" in w for w in mesh.info["warnings"])


def test_inward_file_normals_are_flipped_too():
    tet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    outward = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    inward = outward[:, [0, 2, 1]]
    normals = tet - tet.mean(axis=0)  # roughly outward
    _, faces, n, warnings = check_mesh(tet, inward, -normals, "t.obj", 100)
    assert signed_volume(tet, faces) > 0
    assert np.allclose(n, normals) and len(warnings) == 2
    _, _, n2, _ = check_mesh(tet, inward, normals, "t.obj", 100)  # already outward: kept
    assert np.allclose(n2, normals)


def test_open_mesh_orientation_is_left_alone():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    _, faces, _, warnings = check_mesh(pts, np.array([[0, 2, 1]]), None, "t.obj", 10)
    assert faces.tolist() == [[0, 2, 1]] and warnings == []


def test_bad_file_normals_are_ignored():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    bad = np.full((3, 3), np.nan)
    _, _, n, warnings = check_mesh(pts, np.array([[0, 1, 2]]), bad, "t.obj", 10)
    assert n is None and "NaN" in warnings[0]


def _sphere(tmp_path: Path, name: str, **save):
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=24, phi_resolution=16)
    path = tmp_path / name
    sphere.save(path, **save)
    return path, sphere.n_cells


@pytest.mark.parametrize(
    "name,save",
    [("a.ply", {"binary": True}), ("b.ply", {"binary": False}), ("a.stl", {"binary": True}),
     ("b.stl", {"binary": False}), ("a.obj", {}), ("a.vtp", {}), ("a.vtk", {})],
)
def test_valid_files_still_read(tmp_path, name, save, capfd):
    path, n = _sphere(tmp_path, name, **save)
    mesh = read_mesh(path)
    assert mesh.n_faces == n and mesh.info["warnings"] == []
    assert signed_volume(mesh.points, mesh.faces) > 0
    assert capfd.readouterr().err == ""


def test_binary_stl_whose_header_says_solid(tmp_path):
    """Many exporters start a binary STL's header with "solid": the size decides."""
    path, n = _sphere(tmp_path, "s.stl", binary=True)
    data = bytearray(path.read_bytes())
    data[:5] = b"solid"
    path.write_bytes(bytes(data))
    assert read_mesh(path).n_faces == n


def test_mesh_over_the_limit_from_the_header(tmp_path, monkeypatch):
    path, n = _sphere(tmp_path, "big.ply", binary=True)
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(n // 4))
    with pytest.raises(MeshError, match="more than the limit"):
        read_mesh(path)
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(n))
    assert read_mesh(path).n_faces == n


def test_mesh_over_the_limit_after_triangulation(tmp_path):
    """An OBJ of quads: the header count (faces) passes, the triangle count does not."""
    lines = [f"v {x} {y} 0" for y in range(11) for x in range(11)]
    lines += [f"f {r * 11 + c + 1} {r * 11 + c + 2} {r * 11 + c + 13} {r * 11 + c + 12}"
              for r in range(10) for c in range(10)]
    path = tmp_path / "grid.obj"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(MeshError, match="200 triangles is more than the limit of 150"):
        read_mesh(path, max_triangles=150)
    assert read_mesh(path, max_triangles=200).n_faces == 200


def test_big_mesh_through_the_cli(tmp_path, monkeypatch, capfd):
    from vislight_ui.main import main

    path, n = _sphere(tmp_path, "big.stl", binary=True)
    scene = tmp_path / "s.toml"
    scene.write_text(
        f'[window]\nsize = [200, 150]\n[[objects]]\nshape = "mesh"\npath = "{path.name}"\n'
    )
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", "100")
    rc = main(["render", str(scene), "-o", str(tmp_path / "o.png")])
    err = capfd.readouterr().err.splitlines()
    assert rc == 2 and len(err) == 1
    assert err[0].startswith(f"error: {scene}: [[objects]][0].path: big.stl: ")
    assert f"{n:,} faces, more than the limit of 100" in err[0]
    assert not (tmp_path / "o.png").exists()


def test_reads_are_cached_and_follow_the_file(tmp_path):
    path, n = _sphere(tmp_path, "m.ply", binary=False)
    a = read_mesh(path)
    a.points[:] = 0.0  # a copy: the cache is not touched
    assert np.ptp(read_mesh(path).points) > 0
    path.write_bytes(b"")
    with pytest.raises(MeshError, match="empty"):
        read_mesh(path)


def test_the_cache_is_bounded_in_bytes(tmp_path, monkeypatch):
    from vislight.mesh import read as meshio

    monkeypatch.setattr(meshio, "CACHE_BYTES", 60_000)
    monkeypatch.setattr(meshio, "_CACHE", type(meshio._CACHE)())
    paths = [_sphere(tmp_path, f"m{i}.ply", binary=True)[0] for i in range(4)]
    for p in paths:
        read_mesh(p)
    cached = list(meshio._CACHE.values())
    assert 1 <= len(cached) < 4
    assert sum(meshio._nbytes(m) for m in cached) <= 60_000
    assert cached[-1].info["path"] == str(paths[-1])  # the newest is kept


#: every format's header and size checked before VTK allocates; real causes
ERRORS_ISSUE_11 = {
    "huge_grid.vtk": "108,000,000 triangles, more than the limit",
    "huge_rectilinear.vtk": "more than the limit",
    "huge_points.vtk": "truncated",
    "huge_polygons.vtk": "truncated",
    "huge_point_data.vtk": "is more than the 3 points",
    "truncated_binary.vtk": "truncated",
    "truncated_cells.vtk": "truncated",
    "truncated_grid.vtk": "truncated",
    "unknown_dataset.vtk": "expected DATASET",
    "not_vtk.vtk": "not a legacy VTK file",
    "wrong_type.vtp": 'this one says "UnstructuredGrid"',
    "bad_count.vtp": "is not a count",
    "huge_points.vtp": "truncated",
    "huge_points_compressed.vtp": "1,000,000,000 points, more than the limit",
    "huge_polys.vtp": "900,000,000 faces, more than the limit",
    "index_zero.obj": "line 4: face index 0 is invalid in OBJ",
    "index_zero_slashes.obj": "face index 0 is invalid in OBJ",
    "overflow.obj": "1e39 is beyond float32's range",
    "overflow_ascii.stl": "1e50 is beyond float32's range",
    "overflow_double.ply": "beyond float32's range (|x| > 3.4e38, up to 1e+200)",
    "overflow_double_ascii.ply": "1e200 is beyond float32's range",
    "huge_vertex_count.ply": "truncated",
    "loop_a.ply": "symlink loop",
}


@pytest.mark.parametrize("name", list(ERRORS_ISSUE_11))
def test_bad_mesh_header_is_one_clean_error(name, capfd):
    with pytest.raises(MeshError) as info:
        read_mesh(MESHES / name)
    line = info.value.one_line()
    assert line.startswith(str(MESHES / name)) and ERRORS_ISSUE_11[name] in line, line
    captured = capfd.readouterr()
    assert captured.err == "" and captured.out == "", "VTK printed something"


def test_header_checks_refuse_before_reading_much(monkeypatch):
    """The 96-byte grid of 3000^3 points never reaches VTK's reader."""
    from vislight.mesh import read as meshio

    def no_vtk(*_a, **_k):
        raise AssertionError("VTK's reader was called")

    monkeypatch.setattr(meshio, "_vtk_read", no_vtk)
    for name in ("huge_grid.vtk", "huge_points.vtp", "huge_points_compressed.vtp",
                 "huge_points.vtk", "overflow_double.ply"):
        with pytest.raises(MeshError):
            read_mesh(MESHES / name)


@pytest.mark.parametrize("kind", ["fifo", "dev_zero", "dir", "long", "broken_link", "nul"])
def test_mesh_paths_that_are_not_regular_files(kind, tmp_path):
    import os

    path = {"dev_zero": Path("/dev/zero"), "dir": tmp_path, "long": tmp_path / ("x" * 300 + ".ply"),
            "nul": tmp_path / "a\0b.ply"}.get(kind, tmp_path / "m.ply")
    if kind == "fifo":
        os.mkfifo(path)
    if kind == "broken_link":
        path.symlink_to(tmp_path / "gone.ply")
    want = {"fifo": "is a FIFO (named pipe), not a regular file",
            "dev_zero": "is a character device", "dir": "is a folder",
            "long": "the path is too long", "broken_link": "a broken symlink",
            "nul": "NUL byte"}[kind]
    with pytest.raises(MeshError, match=want.replace("(", r"\(").replace(")", r"\)")):
        read_mesh(path)


def _vtk_datasets(tmp_path: Path):
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=12, phi_resolution=8)
    with_data = sphere.copy()
    with_data.point_data["s"] = np.arange(sphere.n_points, dtype=float)
    with_data.point_data["v"] = np.ones((sphere.n_points, 3))
    with_data.cell_data["c"] = np.arange(sphere.n_cells)
    with_data.field_data["f"] = [1.0, 2.0, 3.0]
    image = pv.ImageData(dimensions=(6, 7, 8))
    image.point_data["v"] = np.arange(image.n_points, dtype=float)
    rect = pv.RectilinearGrid(np.arange(4.0), np.arange(5.0), np.arange(3.0))
    grid = image.cast_to_structured_grid()
    return {"poly": sphere, "poly_data": with_data, "image": image, "rect": rect,
            "structured": grid, "unstructured": sphere.cast_to_unstructured_grid()}


@pytest.mark.parametrize("binary", [True, False], ids=["binary", "ascii"])
def test_every_legacy_vtk_dataset_still_reads(tmp_path, binary, capfd):
    """The header check refuses none of the legacy datasets VTK itself writes."""
    for name, ds in _vtk_datasets(tmp_path).items():
        path = tmp_path / f"{name}.vtk"
        ds.save(path, binary=binary)
        mesh = read_mesh(path)
        assert mesh.n_faces > 0, name
    for name, ds in _vtk_datasets(tmp_path).items():
        if name.startswith("poly"):
            path = tmp_path / f"{name}.vtp"
            ds.save(path, binary=binary)
            assert read_mesh(path).n_faces == ds.n_cells
    assert capfd.readouterr().err == ""


# -- binary PLY read with numpy (the big-mesh path) against VTK's reader ------------------------


def _ply(path: Path, points, faces, *, order="<", coord="float", index="int", count="uchar",
         extra_vertex="", extra_element="", trailing=b"", counts=None) -> Path:
    """A binary PLY of float x, y, z and triangles (variants by the keywords)."""
    points = np.asarray(points, float)
    faces = np.asarray(faces)
    fmt = "binary_little_endian" if order == "<" else "binary_big_endian"
    head = (f"ply\nformat {fmt} 1.0\ncomment made by a test\nelement vertex {len(points)}\n"
            f"property {coord} x\nproperty {coord} y\nproperty {coord} z\n{extra_vertex}"
            f"element face {len(faces)}\nproperty list {count} {index} vertex_indices\n"
            f"{extra_element}end_header\n")
    vdt = [("x", order + ("f4" if coord == "float" else "f8")),
           ("y", order + ("f4" if coord == "float" else "f8")),
           ("z", order + ("f4" if coord == "float" else "f8"))]
    if extra_vertex:
        vdt.append(("nx", order + "f4"))
    rows = np.zeros(len(points), vdt)
    rows["x"], rows["y"], rows["z"] = points.T
    idt = order + ("i4" if index == "int" else "u4")
    frows = np.zeros(len(faces), [("n", "u1"), ("i", idt, (3,))])
    frows["n"] = 3 if counts is None else counts
    frows["i"] = faces
    path.write_bytes(head.encode() + rows.tobytes() + frows.tobytes() + trailing)
    return path


def _octahedron_arrays():
    pts = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    faces = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                      [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return pts, faces


def _read_both(path: Path, monkeypatch):
    """read_mesh's outcome with the numpy path, and with VTK's reader forced."""
    from vislight.mesh import read as meshio

    def outcome():
        meshio._CACHE.clear()
        try:
            m = read_mesh(path)
        except MeshError as exc:
            return ("error", exc.message)
        return ("mesh", m.points, m.faces, m.normals, m.info["warnings"])

    fast = outcome()
    with monkeypatch.context() as mp:
        mp.setattr(meshio, "_binary_ply_triangles", lambda data: None)
        slow = outcome()
    return fast, slow


def _same(a, b) -> bool:
    if a[0] != b[0] or len(a) != len(b):
        return False
    return all(np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y
               for x, y in zip(a[1:], b[1:]))


PLY_CASES = {
    "outward": lambda p, f: (p, f),
    "inward (flipped)": lambda p, f: (p, f[:, [0, 2, 1]]),
    "open, inward (left alone)": lambda p, f: (p, f[1:, [0, 2, 1]]),
    "index past the end": lambda p, f: (p, np.vstack([f, [[0, 1, 6]]])),
    "negative index": lambda p, f: (p, np.vstack([f, [[0, -1, 2]]])),
    "NaN vertex": lambda p, f: (np.vstack([p[:5], [[np.nan, 0, 0]]]), f),
    "Inf vertex": lambda p, f: (np.vstack([p[:5], [[0, np.inf, 0]]]), f),
    "zero-area faces": lambda p, f: (p, np.vstack([f, [[0, 0, 1], [2, 2, 2]]])),
    "all zero area": lambda p, f: (p, np.array([[0, 0, 1], [2, 2, 2]])),
    "unused vertices": lambda p, f: (np.vstack([p, [[5, 5, 5]]]), f),
}


@pytest.mark.parametrize("order", ["<", ">"])
@pytest.mark.parametrize("case", list(PLY_CASES))
def test_binary_ply_read_with_numpy_gives_what_vtks_reader_gives(tmp_path, monkeypatch, case,
                                                                 order):
    """Every defect the checks catch in a binary PLY is caught the same way (the same
    error, or the same arrays and warnings) whether numpy or VTK's reader read it."""
    from vislight.mesh import read as meshio

    pts, faces = PLY_CASES[case](*_octahedron_arrays())
    path = _ply(tmp_path / "m.ply", pts, faces, order=order)
    assert meshio._binary_ply_triangles(path.read_bytes()) is not None  # the fast path ran
    fast, slow = _read_both(path, monkeypatch)
    assert _same(fast, slow), (fast, slow)
    if case.startswith("inward"):
        assert any("wound inward" in w for w in fast[4])
    if case.startswith("open"):
        assert fast[4] == []


def test_a_big_sphere_reads_the_same_both_ways(tmp_path, monkeypatch):
    from vislight.core.geometry import sphere

    s = sphere(0.5, 120)
    fast, slow = _read_both(_ply(tmp_path / "s.ply", s.points, s.faces), monkeypatch)
    assert fast[0] == "mesh" and _same(fast, slow)


@pytest.mark.parametrize("variant", [
    {"coord": "double"}, {"index": "uint"}, {"count": "int"},
    {"extra_vertex": "property float nx\n"}, {"trailing": b"\0"},
    {"extra_element": "element edge 0\nproperty int vertex1\n"}, {"counts": [3] * 7 + [4]},
])
def test_other_ply_layouts_go_to_vtks_reader(tmp_path, variant):
    """The numpy path reads one layout exactly; any other is left to VTK (None)."""
    from vislight.mesh import read as meshio

    pts, faces = _octahedron_arrays()
    path = _ply(tmp_path / "m.ply", pts, faces, **variant)
    assert meshio._binary_ply_triangles(path.read_bytes()) is None
    assert meshio._binary_ply_triangles(_ply(tmp_path / "ok.ply", pts, faces).read_bytes())
