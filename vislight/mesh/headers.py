"""Checks of a mesh file's header and size before any reader sees it (pure Python).

VTK's readers accept many broken files silently (a truncated PLY reads as garbage points,
random bytes read as an empty mesh) or print to stderr. These checks read the header
ourselves and compare the sizes it promises with the bytes present, so a broken file gets
one clear :class:`~vislight.core.errors.MeshError` and the reader only sees plausible input.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass

from vislight.core.errors import MeshError

#: bytes of each PLY scalar type
PLY_SIZES = {
    "char": 1, "uchar": 1, "int8": 1, "uint8": 1,
    "short": 2, "ushort": 2, "int16": 2, "uint16": 2,
    "int": 4, "uint": 4, "int32": 4, "uint32": 4,
    "float": 4, "float32": 4, "double": 8, "float64": 8,
}
#: a PLY header longer than this is not a header
MAX_HEADER = 65536


@dataclass
class HeaderInfo:
    """What a header promises: the face (or facet) count, when the format states one."""

    format: str
    faces: int | None = None
    points: int | None = None


def check_header(data: bytes, suffix: str, file: str, max_triangles: int) -> HeaderInfo:
    """Check the header of a mesh file's bytes; return what it promises.

    Parameters
    ----------
    data : bytes
        The whole file.
    suffix : str
        The lower-case suffix (``".ply"``, ``".stl"``, ...).
    file : str
        The file name, for errors.
    max_triangles : int
        The configured limit; a header promising more faces fails before reading.

    Raises
    ------
    MeshError
        For a header that is missing, malformed, or promises more than the file holds.
    """
    if suffix == ".ply":
        info = _check_ply(data, file)
    elif suffix == ".stl":
        info = _check_stl(data, file)
    elif suffix == ".obj":
        info = _check_obj(data, file)
    else:
        info = HeaderInfo(suffix.lstrip("."))
    if info.faces is not None and info.faces > max_triangles:
        raise MeshError(
            f"the header promises {info.faces:,} faces, more than the limit of "
            f"{max_triangles:,} (VISLIGHT_MAX_TRIANGLES)",
            file,
        )
    return info


def _check_ply(data: bytes, file: str) -> HeaderInfo:
    if not data.startswith(b"ply"):
        raise MeshError('not a PLY file (it does not start with "ply")', file)
    m = re.search(rb"end_header\r?\n", data[:MAX_HEADER])
    if m is None:
        raise MeshError("the PLY header has no end_header line (truncated or not PLY)", file)
    try:
        lines = data[: m.start()].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise MeshError("the PLY header holds non-ASCII bytes", file) from None
    fmt = None
    elements: list[list] = []  # [name, count, [(kind, sizes)]]
    for n, line in enumerate(lines[1:], start=2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format" and len(words) >= 2:
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            elements.append([words[1], int(words[2]), []])
        elif words[0] == "property" and elements and len(words) >= 3:
            if words[1] == "list" and len(words) == 5:
                if words[2] not in PLY_SIZES or words[3] not in PLY_SIZES:
                    raise MeshError(f"PLY header line {n}: unknown type in {line.strip()!r}", file)
                elements[-1][2].append(("list", PLY_SIZES[words[2]], PLY_SIZES[words[3]]))
            elif words[1] in PLY_SIZES and len(words) == 3:
                elements[-1][2].append(("scalar", PLY_SIZES[words[1]], words[2]))
            else:
                raise MeshError(f"PLY header line {n}: bad property {line.strip()!r}", file)
        else:
            raise MeshError(f"PLY header line {n}: cannot read {line.strip()!r}", file)
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise MeshError(f"PLY header: unknown format {fmt!r}", file)
    counts = {e[0]: e[1] for e in elements}
    if "vertex" not in counts:
        raise MeshError("the PLY header declares no vertex element", file)
    vertex = next(e for e in elements if e[0] == "vertex")
    names = {p[2] for p in vertex[2] if p[0] == "scalar"}
    if not {"x", "y", "z"} <= names:
        raise MeshError("the PLY vertex element lacks x, y or z", file)
    body = data[m.end():]
    if fmt == "ascii":
        rows = sum(e[1] for e in elements)
        have = len([ln for ln in body.split(b"\n") if ln.strip()])
        if have < rows:
            raise MeshError(
                f"truncated: the PLY header promises {rows:,} data lines, the file has {have:,}",
                file,
            )
    else:
        need = 0
        for _, count, props in elements:
            row = 0
            for p in props:
                # a list holds at least its count; a face list at least 3 indices
                row += p[1] if p[0] == "scalar" else p[1] + 3 * p[2]
            need += count * row
        if len(body) < need:
            raise MeshError(
                f"truncated: the PLY header promises at least {need:,} bytes of data, "
                f"the file has {len(body):,}",
                file,
            )
    return HeaderInfo("ply", faces=counts.get("face"), points=counts["vertex"])


def _check_stl(data: bytes, file: str) -> HeaderInfo:
    n_binary = struct.unpack("<I", data[80:84])[0] if len(data) >= 84 else None
    binary_size_fits = n_binary is not None and len(data) == 84 + 50 * n_binary
    if data[:5].lower() == b"solid" and not binary_size_fits:
        try:
            text = data.decode("ascii")
        except UnicodeDecodeError:
            msg = 'an ASCII STL (it starts with "solid") holds binary bytes'
            raise MeshError(msg, file) from None
        facets = len(re.findall(r"\bfacet\s+normal\b", text))
        ends = len(re.findall(r"\bendfacet\b", text))
        if not re.search(r"\bendsolid\b", text) or ends != facets:
            raise MeshError(
                f"truncated ASCII STL: {facets} facets begun, {ends} ended, "
                f"{'no' if 'endsolid' not in text else 'an'} endsolid line",
                file,
            )
        if facets == 0:
            raise MeshError("the STL file has no facets", file)
        return HeaderInfo("stl-ascii", faces=facets)
    if n_binary is None:
        raise MeshError(f"too short for STL ({len(data)} bytes; a binary STL has >= 84)", file)
    need = 84 + 50 * n_binary
    if len(data) < need:
        raise MeshError(
            f"truncated or not STL: the binary header promises {n_binary:,} triangles "
            f"({need:,} bytes), the file has {len(data):,} bytes",
            file,
        )
    if n_binary == 0:
        raise MeshError("the STL file has no facets", file)
    return HeaderInfo("stl-binary", faces=n_binary)


def _check_obj(data: bytes, file: str) -> HeaderInfo:
    if b"\x00" in data:
        raise MeshError("binary bytes in an OBJ file (OBJ is text)", file)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    bad = 0
    for line in text.splitlines():
        word = line.split(maxsplit=1)[0] if line.strip() else "#"
        if not re.fullmatch(r"#.*|v|vn|vt|vp|f|l|p|o|g|s|mtllib|usemtl|cstype|deg|curv|surf", word):
            bad += 1
    lines = max(1, len(text.splitlines()))
    if bad > 0.5 * lines:
        raise MeshError(f"not an OBJ file: {bad} of {lines} lines are not OBJ statements", file)
    faces = len(re.findall(r"(?m)^\s*f\s", text))
    points = len(re.findall(r"(?m)^\s*v\s", text))
    if points == 0:
        raise MeshError("the OBJ file has no vertices (no v lines)", file)
    if faces == 0:
        raise MeshError("the mesh has no faces (a point cloud cannot be lit)", file)
    return HeaderInfo("obj", faces=faces, points=points)
