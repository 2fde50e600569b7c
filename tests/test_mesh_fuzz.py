"""No mesh file crashes the process: hypothesis mutates valid files of every format.

PLY (binary and ASCII), STL (binary and ASCII), OBJ, VTP and legacy VTK files of a small
sphere, then: the body after the header replaced by random bytes of the same length (the
issue's case: a valid header, random faces, SIGSEGV in VTK's reader), random bytes
overwritten, the file cut short, bytes inserted. Each file is read by ``read_mesh`` in a
child process that lives across examples, so a signal shows as the child's death (and
hypothesis shrinks to the smallest file that kills it). Every outcome must be a mesh or
one clean ``VislightError``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

READER = r"""
import sys
from vislight.core.errors import VislightError
from vislight.mesh.read import read_mesh

for line in sys.stdin:
    path = line.rstrip("\n")
    try:
        m = read_mesh(path)
        print("ok", m.n_faces, flush=True)
    except VislightError as exc:
        print("error", exc.one_line().replace("\n", " ")[:300], flush=True)
    except Exception as exc:  # an internal error: reported, the test fails on it
        print("internal", type(exc).__name__, str(exc)[:200].replace("\n", " "), flush=True)
"""

FORMATS = ["binary.ply", "ascii.ply", "binary.stl", "ascii.stl", "mesh.obj", "mesh.vtp",
           "mesh.vtk"]


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    import pyvista as pv

    folder = tmp_path_factory.mktemp("seeds")
    mesh = pv.Sphere(theta_resolution=6, phi_resolution=5).triangulate()
    out = {}
    for name in FORMATS:
        path = folder / name
        binary = not name.startswith("ascii")
        if name.endswith(".obj"):
            mesh.save(path)
        else:
            mesh.save(path, binary=binary)
        out[name] = path.read_bytes()
    return out


class Reader:
    """The child process that reads files; started again after it dies."""

    def __init__(self):
        self.proc = None

    def start(self):
        self.proc = subprocess.Popen([sys.executable, "-c", READER], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                     text=True)

    def read(self, path: Path) -> str:
        if self.proc is None or self.proc.poll() is not None:
            self.start()
        self.proc.stdin.write(f"{path}\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            rc = self.proc.wait(timeout=30)
            self.proc = None
            return f"died {rc}"
        return line.strip()

    def close(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.stdin.close()
            self.proc.wait(timeout=30)


@pytest.fixture(scope="module")
def reader():
    r = Reader()
    yield r
    r.close()


def _header_end(data: bytes, name: str) -> int:
    for marker in (b"end_header\n", b"</Piece>", b"POINTS", b"solid", b"v "):
        i = data.find(marker)
        if i >= 0:
            return i + len(marker)
    return 84 if name.endswith(".stl") else 0


@st.composite
def mutated(draw, seeds):
    name = draw(st.sampled_from(FORMATS))
    data = bytearray(seeds[name])
    how = draw(st.sampled_from(["random-body", "overwrite", "truncate", "insert"]))
    rnd = draw(st.randoms(use_true_random=False))
    if how == "random-body":
        start = _header_end(bytes(data), name)
        data[start:] = rnd.randbytes(len(data) - start)
    elif how == "overwrite":
        for _ in range(draw(st.integers(1, 40))):
            data[rnd.randrange(len(data))] = rnd.randrange(256)
    elif how == "truncate":
        del data[draw(st.integers(0, len(data) - 1)):]
    else:
        at = draw(st.integers(0, len(data)))
        data[at:at] = rnd.randbytes(draw(st.integers(1, 64)))
    return name, how, bytes(data)


def test_no_mutated_mesh_file_crashes_the_reader(seeds, reader, tmp_path):
    outcomes = {}

    # the same examples every run (the suite does not depend on luck); VISLIGHT_FUZZ=random
    # draws new ones (and VISLIGHT_FUZZ_EXAMPLES more of them) to look for new crashes
    @settings(max_examples=int(os.environ.get("VISLIGHT_FUZZ_EXAMPLES", "400")), deadline=None,
              database=None, derandomize=os.environ.get("VISLIGHT_FUZZ") != "random",
              suppress_health_check=[HealthCheck.function_scoped_fixture,
                                     HealthCheck.too_slow, HealthCheck.data_too_large,
                                     HealthCheck.large_base_example])
    @given(st.data())
    def one(data):
        name, how, body = data.draw(mutated(seeds))
        path = tmp_path / f"fuzz{Path(name).suffix}"
        path.write_bytes(body)
        got = reader.read(path)
        kind = got.split()[0]
        if kind == "died":  # kept for a look (the last one is the smallest, once shrunk)
            (tmp_path / f"died{Path(name).suffix}").write_bytes(body)
        outcomes[kind] = outcomes.get(kind, 0) + 1
        assert kind in ("ok", "error"), f"{name}, {how}, {len(body)} bytes: {got}"

    one()
    assert outcomes.get("error", 0) > 50, outcomes  # the mutations did break files
    print(f"\nmutated mesh files: {outcomes}", file=sys.stderr)


PLY_HEAD = (b"ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
            b"property float y\nproperty float z\nelement face 100\n"
            b"property list uchar int vertex_indices\nend_header\n")
ASCII_PLY = (b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
             b"property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
             b"end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1\n")


@pytest.mark.parametrize("name, body, words", [
    # the file: a valid header, then random bytes of the right length (was SIGSEGV)
    ("random.ply", PLY_HEAD + bytes(range(256)) * 9 + bytes(2500 - 2304),
     "faces refer to vertices that do not exist"),
    # the last face cut short: refused, not read as a smaller mesh
    ("cut.ply", ASCII_PLY, "face 1 declares 3 items in vertex_indices and gives 2"),
    # a NUL in a property name: VTK's reader aborted
    ("nul.ply", ASCII_PLY.replace(b" vertex_indices", b" \x00vertex_indices"),
     "control character"),
])
def test_broken_files_are_one_line_through_a_real_command(tmp_path, name, body, words):
    (tmp_path / name).write_bytes(body)
    (tmp_path / "s.toml").write_text(f'[[objects]]\nshape = "mesh"\npath = "{name}"\n')
    vislight = Path(sys.executable).parent / "vislight"
    r = subprocess.run([str(vislight), "normals", "s.toml", "--json"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, (r.returncode, r.stderr[-500:])
    assert words in r.stderr and name in r.stderr


def test_unusable_file_normals_and_unknown_users_say_what_is_wrong(tmp_path):
    import numpy as np
    import pyvista as pv

    from vislight.core.errors import VislightError
    from vislight.rendering.preflight import load_checked

    m = pv.Sphere(theta_resolution=8, phi_resolution=8)
    normals = m.point_data["Normals"]
    normals[3] = np.nan
    m.point_data["Normals"] = normals
    m.save(tmp_path / "nan.ply", binary=False)
    (tmp_path / "a.toml").write_text('[[objects]]\nshape = "mesh"\npath = "nan.ply"\n'
                                     'normals = "file"\n')
    with pytest.raises(VislightError, match="the file's normals hold NaN or Inf"):
        load_checked(tmp_path / "a.toml", [], None)
    (tmp_path / "b.toml").write_text('[[objects]]\nshape = "mesh"\npath = "~nosuchuser/m.ply"\n')
    with pytest.raises(VislightError, match="~nosuchuser: no such user"):
        load_checked(tmp_path / "b.toml", [], None)
