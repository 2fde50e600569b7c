"""The cells of a legacy ``.vtk`` polydata file checked before VTK reads them.

VTK's legacy reader trusts the cell arrays: an ``OFFSETS`` value past the connectivity, or
a point index past the points, made it read out of bounds (SIGSEGV, found by
``tests/test_mesh_fuzz.py``). The sections are walked in order (``POINTS``, ``METADATA``,
``POLYGONS`` / ``TRIANGLE_STRIPS`` / ``LINES`` / ``VERTICES`` with the 5.x ``OFFSETS`` and
``CONNECTIVITY`` arrays or the 4.x inline counts); each cell array must be whole, its
offsets start at 0, never decrease and end at the connectivity's length, and every point
index must name a point. The walk stops at the first point or cell data section.
"""

from __future__ import annotations

import re

import numpy as np

from vislight.core.errors import MeshError

_TYPES = {"float": "f4", "double": "f8", "int": "i4", "unsigned_int": "u4", "long": "i8",
          "unsigned_long": "u8", "vtktypeint64": "i8", "vtktypeint32": "i4", "short": "i2",
          "unsigned_short": "u2", "char": "i1", "unsigned_char": "u1", "vtkidtype": "i8"}
_CELLS = (b"POLYGONS", b"TRIANGLE_STRIPS", b"LINES", b"VERTICES")
_TOKEN = re.compile(rb"\S+")


class _Cursor:
    def __init__(self, data: bytes, pos: int, binary: bool, file: str):
        self.data, self.pos, self.binary, self.file = data, pos, binary, file

    def line(self) -> list[bytes] | None:
        while self.pos < len(self.data) and self.data[self.pos:self.pos + 1] in b" \t\r\n":
            self.pos += 1
        if self.pos >= len(self.data):
            return None
        end = self.data.find(b"\n", self.pos)
        end = len(self.data) if end < 0 else end
        words = self.data[self.pos:end].split()
        self.pos = end + 1
        return words

    def values(self, n: int, code: str, what: str) -> np.ndarray:
        if n < 0:
            raise MeshError(f"legacy VTK: {what} declares {n} values", self.file)
        if self.binary:
            size = np.dtype(code).itemsize
            if self.pos + n * size > len(self.data):
                raise MeshError(f"truncated: legacy VTK {what} needs {n * size:,} bytes, the "
                                f"file has {max(len(self.data) - self.pos, 0):,} left", self.file)
            out = np.frombuffer(self.data, ">" + code, n, self.pos)
            self.pos += n * size
            return out
        tokens = []
        for m in _TOKEN.finditer(self.data, self.pos):
            if len(tokens) == n:
                break
            tokens.append(m.group())
            self.pos = m.end()
        if len(tokens) < n:
            raise MeshError(f"truncated: legacy VTK {what} declares {n:,} values, the file has "
                            f"{len(tokens):,}", self.file)
        try:
            return np.array(tokens, dtype=float if code.startswith("f") else np.int64)
        except (ValueError, OverflowError):
            raise MeshError(f"legacy VTK {what}: a value that is not a number", self.file) from None


def _check_index(conn: np.ndarray, points: int, what: str, file: str) -> None:
    if len(conn) and (conn.min() < 0 or conn.max() >= points):
        bad = int(conn[(conn < 0) | (conn >= points)][0])
        raise MeshError(f"legacy VTK {what} uses point {bad:,}, but the file has {points:,} "
                        "points: a corrupt file", file)


def check_legacy_cells(data: bytes, file: str) -> None:
    """Raise :class:`MeshError` unless every cell array of a legacy polydata file is sound."""
    head = data.split(b"\n", 4)
    if len(head) < 5 or b"POLYDATA" not in head[3].upper():
        return
    cur = _Cursor(data, len(b"\n".join(head[:4])) + 1, head[2].strip().upper() == b"BINARY", file)
    version = re.match(rb"# vtk DataFile Version (\d+)", head[0])
    new_layout = version is not None and int(version.group(1)) >= 5  # OFFSETS + CONNECTIVITY
    points = 0
    while (words := cur.line()) is not None:
        key = words[0].upper() if words else b""
        if key == b"POINTS" and len(words) >= 3:
            points = _int(words[1], "POINTS", file)
            cur.values(3 * points, _TYPES.get(words[2].decode("latin-1").lower(), "f4"), "POINTS")
        elif key == b"METADATA":
            end = data.find(b"\n\n", cur.pos)
            cur.pos = len(data) if end < 0 else end + 2
        elif key in _CELLS and len(words) >= 3:
            what = key.decode()
            n, size = _int(words[1], what, file), _int(words[2], what, file)
            save = cur.pos
            nxt = cur.line()
            if new_layout != bool(nxt and nxt[0].upper() == b"OFFSETS"):
                raise MeshError(f"legacy VTK {what}: the cell layout does not match the "
                                "file's version (5.x has OFFSETS and CONNECTIVITY)", file)
            if new_layout:  # 5.x: n offsets, then the connectivity
                offsets = cur.values(n, _TYPES.get(nxt[1].decode("latin-1").lower()
                                                   if len(nxt) > 1 else "", "i8"), f"{what} OFFSETS")
                conn_head = cur.line()
                if not conn_head or conn_head[0].upper() != b"CONNECTIVITY":
                    raise MeshError(f"legacy VTK {what}: OFFSETS without CONNECTIVITY", file)
                conn = cur.values(size, _TYPES.get(conn_head[1].decode("latin-1").lower()
                                                   if len(conn_head) > 1 else "", "i8"),
                                  f"{what} CONNECTIVITY")
                if n and (offsets[0] != 0 or np.any(np.diff(offsets) < 0)
                          or offsets[-1] != size):
                    raise MeshError(f"legacy VTK {what} OFFSETS do not run from 0 up to the "
                                    f"{size:,} connectivity values: a corrupt file", file)
                _check_index(conn, points, what, file)
            else:  # 4.x: `size` ints, each cell its count then its point ids
                cur.pos = save
                ints = cur.values(size, "i4", what)
                at, cells = 0, 0
                while at < size and cells < n:
                    k = int(ints[at])
                    if k < 0 or at + 1 + k > size:
                        raise MeshError(f"legacy VTK {what} cell {cells:,} has {k} points, past "
                                        f"the {size:,} values declared: a corrupt file", file)
                    _check_index(ints[at + 1:at + 1 + k], points, what, file)
                    at += 1 + k
                    cells += 1
                if cells != n or at != size:
                    raise MeshError(f"legacy VTK {what}: {n:,} cells declared in {size:,} values, "
                                    "the values hold another number: a corrupt file", file)
        else:  # point or cell data, fields ...: the cells are behind us
            return


def _int(word: bytes, what: str, file: str) -> int:
    if not (word.isascii() and word.isdigit()):
        raise MeshError(f"legacy VTK {what}: expected a count, got {word[:20]!r}", file)
    return int(word)
