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

from vislight.core.errors import MeshError, show

#: bytes of each PLY scalar type
PLY_SIZES = {
    "char": 1, "uchar": 1, "int8": 1, "uint8": 1,
    "short": 2, "ushort": 2, "int16": 2, "uint16": 2,
    "int": 4, "uint": 4, "int32": 4, "uint32": 4,
    "float": 4, "float32": 4, "double": 8, "float64": 8,
}
#: a PLY header longer than this is not a header
MAX_HEADER = 65536
#: bytes of each legacy VTK data type
VTK_SIZES = {
    "bit": 1, "char": 1, "signed_char": 1, "unsigned_char": 1, "short": 2, "unsigned_short": 2,
    "int": 4, "unsigned_int": 4, "long": 8, "unsigned_long": 8, "float": 4, "double": 8,
    "vtktypeint64": 8, "vtktypeuint64": 8, "vtkidtype": 8, "string": 1,
}
#: the surface datasets a legacy VTK file may hold
VTK_DATASETS = ("POLYDATA", "UNSTRUCTURED_GRID", "STRUCTURED_GRID", "STRUCTURED_POINTS",
                "RECTILINEAR_GRID")
_VTK_SECTION = re.compile(
    rb"(?m)^[ \t]*(POINTS|CELLS|CELL_TYPES|POLYGONS|TRIANGLE_STRIPS|LINES|VERTICES|OFFSETS|"
    rb"CONNECTIVITY|DIMENSIONS|X_COORDINATES|Y_COORDINATES|Z_COORDINATES|POINT_DATA|"
    rb"CELL_DATA|SCALARS|COLOR_SCALARS|VECTORS|NORMALS|TEXTURE_COORDINATES|TENSORS|"
    rb"LOOKUP_TABLE|FIELD|METADATA)\b([^\n]*)\n"
)
_VTK_FIELD_ARRAY = re.compile(rb"(?m)^[ \t]*(\S+)[ \t]+(\d+)[ \t]+(\d+)[ \t]+(\w+)[ \t]*\r?\n")


def max_points(max_triangles: int) -> int:
    """The most points a mesh file may declare: 3 per allowed triangle (no sharing at all)."""
    return 3 * max_triangles


@dataclass
class HeaderInfo:
    """What a header promises: the face (or facet) count, when the format states one."""

    format: str
    faces: int | None = None
    points: int | None = None
    #: the PLY vertex coordinates' type (``"float"``, ``"double"``...), where known
    coord_type: str | None = None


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
    elif suffix == ".vtk":
        info = _check_legacy_vtk(data, file, max_triangles)
    elif suffix == ".vtp":
        info = _check_vtp(data, file, max_triangles)
    else:
        info = HeaderInfo(suffix.lstrip("."))
    if info.points is not None and info.points > max_points(max_triangles):
        raise MeshError(
            f"the header promises {info.points:,} points, more than the limit of "
            f"{max_points(max_triangles):,} (3 x VISLIGHT_MAX_TRIANGLES)",
            file,
        )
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
    bad = re.search(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]", "\n".join(lines))
    if bad:  # a NUL in a name cut it short inside VTK's reader, which then aborted
        line_no = "\n".join(lines)[: bad.start()].count("\n") + 1
        raise MeshError(f"PLY header line {line_no}: a control character "
                        f"({ascii(bad.group())}): a corrupt header", file)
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
                elements[-1][2].append(("list", PLY_SIZES[words[2]], PLY_SIZES[words[3]],
                                        words[4]))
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
    face = next((e for e in elements if e[0] == "face"), None)
    if face is not None and face[1] and not any(
            p[0] == "list" and p[3] in ("vertex_indices", "vertex_index") for p in face[2]):
        raise MeshError("the PLY face element has no vertex_indices list", file)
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
    coord = next((p[1] for p in vertex[2] if p[0] == "scalar" and p[2] == "x"), None)
    coord_type = {4: "float", 8: "double"}.get(coord)
    return HeaderInfo("ply", faces=counts.get("face"), points=counts["vertex"],
                      coord_type=coord_type)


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
    zero = re.search(r"(?m)^[ \t]*f[ \t](?:[^\n]*?[ \t])?0(?=[/ \t\r\n]|$)", text)
    if zero:
        line = text.count("\n", 0, zero.start()) + 1
        raise MeshError(f"line {line}: face index 0 is invalid in OBJ (vertices count from 1; "
                        "negative indices count back from the last)", file)
    return HeaderInfo("obj", faces=faces, points=points)


def _ints(words: list[bytes], n: int, line: str, file: str) -> list[int]:
    try:
        values = [int(w) for w in words[:n]]
    except ValueError:
        values = []
    if len(values) < n or any(v < 0 for v in values):
        raise MeshError(f"legacy VTK: cannot read the counts in {show(line, 80)!r}", file)
    return values


def _check_legacy_vtk(data: bytes, file: str, max_triangles: int) -> HeaderInfo:
    """The sizes a legacy ``.vtk`` file declares, against the bytes it holds.

    Each section (``POINTS n type``, ``POLYGONS n size``, ``DIMENSIONS nx ny nz``, the
    point and cell data) promises a number of values; ASCII needs at least 2 bytes a value
    (a digit and a separator), binary the type's size. A count the file cannot hold is
    "truncated" before VTK allocates for it.
    """
    if not data.startswith(b"# vtk DataFile"):
        raise MeshError('not a legacy VTK file (it does not start with "# vtk DataFile")', file)
    head = data[:4096].split(b"\n", 4)
    if len(head) < 5:
        raise MeshError("truncated: the legacy VTK header is shorter than its 4 lines", file)
    if not re.fullmatch(rb"# vtk DataFile Version \d{1,3}\.\d{1,3}\r?", head[0]):
        # VTK reads the version from this line and the cell layout from the version: a
        # damaged one made it read a 5.x file as 4.x, past its buffers
        raise MeshError("legacy VTK line 1: expected '# vtk DataFile Version N.M', got "
                        f"{show(head[0].decode('latin-1'), 40)!r}", file)
    if re.search(rb"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]", b"".join(head[1:4])):
        raise MeshError("legacy VTK header: a control character in lines 2-4: a corrupt "
                        "header", file)
    mode = head[2].strip().upper()
    if mode not in (b"ASCII", b"BINARY"):
        raise MeshError(f"legacy VTK line 3: expected ASCII or BINARY, got "
                        f"{show(head[2].decode('latin-1').strip(), 40)!r}", file)
    binary = mode == b"BINARY"
    m = re.match(rb"\s*DATASET\s+(\w+)", head[3])
    kind = m.group(1).decode("ascii").upper() if m else None
    if kind not in VTK_DATASETS:
        got = kind or head[3].decode("latin-1").strip()
        raise MeshError(f"legacy VTK line 4: expected DATASET {' | '.join(VTK_DATASETS)}, got "
                        f"{show(got, 40)!r}", file)
    sections = list(_VTK_SECTION.finditer(data))
    points = 0
    faces = 0
    cells = 0
    grid_points = None
    current = 0  # the tuple count of the POINT_DATA / CELL_DATA section being read
    cells_pending: tuple[int, int] | None = None  # (offsets, connectivity) of a 5.x cell block
    field_arrays = 0
    todo: list[tuple[int, int, int, str]] = []  # (data start, values, bytes a value, line)
    for sec in sections:
        key = sec.group(1).decode("ascii")
        words = sec.group(2).split()
        line = (key + " " + sec.group(2).decode("latin-1").strip()).strip()
        start = sec.end()
        values, size = 0, 4
        if key == "POINTS":
            (n,) = _ints(words, 1, line, file)
            points = n
            size = VTK_SIZES.get(words[1].decode('latin-1').lower(), 4) if len(words) > 1 else 4
            values = 3 * n
        elif key in ("POLYGONS", "TRIANGLE_STRIPS", "LINES", "VERTICES", "CELLS"):
            n, total = _ints(words, 2, line, file)
            if key in ("POLYGONS", "TRIANGLE_STRIPS", "CELLS"):
                faces += n
            cells += n
            cells_pending = (n, total)  # 5.x: counts of OFFSETS and CONNECTIVITY follow
            values = total  # 4.x and older: the cell arrays follow, `total` ints
        elif key in ("OFFSETS", "CONNECTIVITY") and cells_pending is not None:
            values = cells_pending[0] if key == "OFFSETS" else cells_pending[1]
            size = VTK_SIZES.get(words[0].decode('latin-1').lower(), 8) if words else 8
            # in 5.x the header line above held these counts, not data: take it back
            if todo and todo[-1][3].split()[0] in ("POLYGONS", "TRIANGLE_STRIPS", "LINES",
                                                   "VERTICES", "CELLS"):
                todo.pop()
        elif key == "CELL_TYPES":
            (values,) = _ints(words, 1, line, file)
        elif key == "DIMENSIONS":
            nx, ny, nz = _ints(words, 3, line, file)
            grid_points = nx * ny * nz
            surface = 4 * (nx * ny + ny * nz + nz * nx)
            if surface > max_triangles:
                raise MeshError(
                    f"the surface of a {nx}x{ny}x{nz} grid has about {surface:,} triangles, "
                    f"more than the limit of {max_triangles:,} (VISLIGHT_MAX_TRIANGLES)", file)
        elif key in ("X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"):
            (values,) = _ints(words, 1, line, file)
            size = VTK_SIZES.get(words[1].decode('latin-1').lower(), 4) if len(words) > 1 else 4
        elif key in ("POINT_DATA", "CELL_DATA"):
            (current,) = _ints(words, 1, line, file)
            if key == "POINT_DATA":
                most = grid_points if grid_points is not None else points
            else:
                most = grid_points if grid_points is not None else cells
            if current > most:
                raise MeshError(f"legacy VTK: {show(line, 60)} is more than the {most:,} "
                                f"{'points' if key == 'POINT_DATA' else 'cells'} the file has",
                                file)
        elif key in ("SCALARS", "VECTORS", "NORMALS", "TENSORS", "TEXTURE_COORDINATES",
                     "COLOR_SCALARS"):
            comps = {"VECTORS": 3, "NORMALS": 3, "TENSORS": 9}.get(key, 1)
            tname = words[1].decode('latin-1').lower() if len(words) > 1 else "float"
            if key == "SCALARS" and len(words) > 2:
                (comps,) = _ints(words[2:], 1, line, file)
            elif key == "TEXTURE_COORDINATES" and len(words) > 1:
                (comps,) = _ints(words[1:], 1, line, file)
                tname = words[2].decode('latin-1').lower() if len(words) > 2 else "float"
            elif key == "COLOR_SCALARS" and len(words) > 1:
                (comps,) = _ints(words[1:], 1, line, file)
                tname = "unsigned_char"
            values = current * comps
            size = VTK_SIZES.get(tname, 4)
            if key == "SCALARS" and re.match(rb"[ \t]*LOOKUP_TABLE\b", data[start:start + 64]):
                start = data.find(b"\n", start) + 1 or len(data)  # the LOOKUP_TABLE line
        elif key == "LOOKUP_TABLE" and len(words) > 1:
            (n,) = _ints(words[1:], 1, line, file)
            values, size = 4 * n, 1
        elif key == "FIELD":
            (field_arrays,) = _ints(words[1:], 1, line, file) if len(words) > 1 else (0,)
            start = sec.end()
            for _ in range(field_arrays):  # each array: "name components tuples type"
                am = _VTK_FIELD_ARRAY.search(data, start)
                if am is None:
                    raise MeshError(f"truncated: the legacy VTK {line} section ends early", file)
                comps, tuples = int(am.group(2)), int(am.group(3))
                n = comps * tuples
                tsize = VTK_SIZES.get(am.group(4).decode("latin-1").lower(), 4)
                todo.append((am.end(), n, tsize, f"FIELD array {am.group(1).decode('latin-1')}"))
                start = am.end() + (n * tsize if binary else max(0, 2 * n - 1))
            continue
        if values:
            todo.append((start, values, size, line))
    if kind in ("POLYDATA", "UNSTRUCTURED_GRID", "STRUCTURED_GRID") and points == 0:
        if not any(s.group(1) == b"POINTS" for s in sections):
            raise MeshError(f"truncated or empty: the legacy VTK {kind} has no POINTS section",
                            file)
    # each section's values must fit between its start and the next section (or the end)
    starts = sorted({t[0] for t in todo} | {s.start() for s in sections})
    for start, values, size, line in todo:
        nxt = next((p for p in starts if p > start), len(data))
        room = nxt - start
        need = values * size if binary else 2 * values - 1
        if not binary and room < (1 << 20):
            have = len(data[start:nxt].split())
            short = have < values
        else:
            have = room
            short = room < need
        if short:
            unit = "values" if not binary and room < (1 << 20) else "bytes"
            want = values if unit == "values" else need
            raise MeshError(
                f"truncated: the legacy VTK section {show(line, 60)!r} promises {want:,} "
                f"{unit}, the file has {have:,}", file)
    n_points = grid_points if grid_points is not None else points
    return HeaderInfo("vtk", faces=faces or None, points=n_points)


def _xml_int(attrs: bytes, name: str, file: str) -> int:
    m = re.search(rb"\b" + name.encode() + rb'\s*=\s*"([^"]*)"', attrs)
    if m is None:
        return 0
    text = m.group(1).strip()
    if not text.isdigit():
        raise MeshError(f"VTK XML: {name}=\"{show(text.decode('latin-1'), 40)}\" is not a "
                        "count", file)
    return int(text)


def _check_vtp(data: bytes, file: str, max_triangles: int) -> HeaderInfo:
    """The counts a ``.vtp`` file's pieces declare, before VTK's reader allocates for them."""
    head = data[:MAX_HEADER]
    m = re.search(rb"<VTKFile\b([^>]*)>", head)
    if m is None:
        raise MeshError("not a VTK XML file (no <VTKFile> element at the start)", file)
    t = re.search(rb'\btype\s*=\s*"([^"]*)"', m.group(1))
    kind = t.group(1).decode("latin-1") if t else ""
    if kind != "PolyData":
        raise MeshError(f'a .vtp file holds type="PolyData"; this one says '
                        f'"{show(kind, 40)}"', file)
    if not re.search(rb"</VTKFile>\s*$", data[-4096:]):
        raise MeshError("truncated: the VTK XML file does not end with </VTKFile>", file)
    appended = data.find(b"<AppendedData")
    xml = data if appended < 0 else data[:appended]
    points = polys = 0
    for piece in re.finditer(rb"<Piece\b([^>]*)>", xml):
        points += _xml_int(piece.group(1), "NumberOfPoints", file)
        polys += _xml_int(piece.group(1), "NumberOfPolys", file)
        polys += _xml_int(piece.group(1), "NumberOfStrips", file)
    if points == 0:
        raise MeshError("the VTK XML file declares no points (NumberOfPoints)", file)
    compressed = b"compressor" in m.group(1)
    # uncompressed, every coordinate and face index takes at least 2 bytes (ASCII "0 ")
    need = 2 * (3 * points + 3 * polys) - 1
    if not compressed and len(data) < need:
        raise MeshError(
            f"truncated: the VTK XML file declares {points:,} points and {polys:,} faces, "
            f"at least {need:,} bytes uncompressed; the file has {len(data):,}", file)
    return HeaderInfo("vtp", faces=polys or None, points=points)
