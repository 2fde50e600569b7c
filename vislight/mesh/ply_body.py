"""A PLY file's body walked through before VTK reads it: counts, lengths and indices.

VTK's PLY reader trusts the data: a binary file whose header is valid but whose list
counts or vertex indices are garbage made it read past its buffers (SIGSEGV, no message),
and an ASCII file whose last line was cut short read as a smaller mesh. Every element row
is walked here with numpy (whole blocks where the rows have one size, one row at a time
otherwise): every list count must be >= 0 and fit the file, every vertex index must name a
vertex, every row must be complete. Only then does VTK see the file.
"""

from __future__ import annotations

import math
import re
import struct

import numpy as np

from vislight.core.errors import MeshError

#: numpy codes of the PLY scalar types
_CODES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
          "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
          "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}
_INDEX_NAMES = ("vertex_indices", "vertex_index")
#: the struct codes of the numpy ones
_STRUCT = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "f4": "f", "f8": "d"}


def _layout(data: bytes):
    """(format, body offset, [(element, count, [(kind, type(s), name)])]) of a checked header."""
    m = re.search(rb"end_header\r?\n", data)
    fmt, elements = None, []
    for line in data[: m.start()].decode("ascii").splitlines()[1:]:
        w = line.split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            if w[1] == "list":
                elements[-1][2].append(("list", (_CODES[w[2]], _CODES[w[3]]), w[4]))
            else:
                elements[-1][2].append(("scalar", _CODES[w[1]], w[2]))
    return fmt, m.end(), elements


def check_ply_body(data: bytes, file: str) -> None:
    """Raise :class:`MeshError` unless every row of the PLY body is whole and its indices valid.

    ``data`` is the whole file, its header already accepted by
    :func:`vislight.mesh.headers.check_header`.
    """
    fmt, start, elements = _layout(data)
    n_vertices = next((count for name, count, _ in elements if name == "vertex"), 0)
    if fmt == "ascii":
        _check_ascii(data[start:], elements, n_vertices, file)
    else:
        _check_binary(data, start, "<" if fmt == "binary_little_endian" else ">", elements,
                      n_vertices, file)


def _bad_indices(indices: np.ndarray, n_vertices: int) -> np.ndarray:
    return (indices < 0) | (indices >= n_vertices)


def _index_error(bad_rows: int, n_vertices: int, file: str) -> MeshError:
    # the words of vislight.mesh.checks (the same file read by numpy says the same)
    return MeshError(f"{bad_rows} faces refer to vertices that do not exist (the file has "
                     f"{n_vertices})", file)


def _check_binary(data: bytes, off: int, order: str, elements, n_vertices: int, file: str) -> None:
    size = len(data)
    for name, count, props in elements:
        if all(kind == "scalar" for kind, _, _ in props):
            stride = sum(np.dtype(code).itemsize for _, code, _ in props)
            if off + count * stride > size:
                raise MeshError(f"truncated: the {count:,} {name} rows need {count * stride:,} "
                                f"bytes, the file has {max(size - off, 0):,} left", file)
            off += count * stride
            continue
        if count and len(props) == 1 and off < size:  # one list per row (faces): try whole
            (ccode, icode), pname = props[0][1], props[0][2]
            csize, isize = np.dtype(ccode).itemsize, np.dtype(icode).itemsize
            if off + csize <= size:
                first = int(np.frombuffer(data, order + ccode, 1, off)[0])
                row = csize + max(first, 0) * isize
                if first >= 0 and off + count * row <= size:
                    rows = np.frombuffer(data, np.dtype([("n", order + ccode),
                                                         ("i", order + icode, (first,))]),
                                         count, off)
                    if np.all(rows["n"] == first):
                        if pname in _INDEX_NAMES and first:
                            bad = _bad_indices(rows["i"], n_vertices).any(axis=1)
                            if bad.any():
                                raise _index_error(int(bad.sum()), n_vertices, file)
                        off += count * row
                        continue
        off = _walk_rows(data, off, order, name, count, props, n_vertices, file)


def _walk_rows(data: bytes, off: int, order: str, name: str, count: int, props, n_vertices: int,
               file: str) -> int:
    """Walk ``count`` rows of mixed sizes one by one; return the offset after them."""
    size = len(data)
    bad_rows = 0
    for r in range(count):
        for kind, code, pname in props:
            if kind == "scalar":
                off += np.dtype(code).itemsize
                continue
            ccode, icode = code
            csize, isize = np.dtype(ccode).itemsize, np.dtype(icode).itemsize
            if off + csize > size:
                raise MeshError(f"truncated: {name} {r:,} of {count:,} ends past the end of "
                                "the file", file)
            n = struct.unpack_from(order + _STRUCT[ccode], data, off)[0]
            if not math.isfinite(n) or n != int(n) or n < 0:
                raise MeshError(f"{name} {r:,} has {n} items in {pname}: a corrupt file", file)
            n = int(n)
            off += csize
            if off + n * isize > size:
                raise MeshError(f"truncated: {name} {r:,} of {count:,} ({n:,} items) ends past "
                                "the end of the file", file)
            if pname in _INDEX_NAMES and n:
                idx = np.frombuffer(data, order + icode, n, off)
                bad_rows += bool(_bad_indices(idx, n_vertices).any())
            off += n * isize
        if off > size:
            raise MeshError(f"truncated: {name} {r:,} of {count:,} ends past the end of the file",
                            file)
    if bad_rows:
        raise _index_error(bad_rows, n_vertices, file)
    return off


def _check_ascii(body: bytes, elements, n_vertices: int, file: str) -> None:
    lines = (ln for ln in body.split(b"\n") if ln.strip())
    bad_rows = 0
    for name, count, props in elements:
        lists = [k for k, (kind, _, _) in enumerate(props) if kind == "list"]
        for r in range(count):
            line = next(lines, None)
            if line is None:
                raise MeshError(f"truncated: the file ends before {name} {r:,} of {count:,}",
                                file)
            words = line.split()
            if not lists:
                if len(words) != len(props):
                    raise MeshError(f"{name} {r:,} has {len(words)} values, the header "
                                    f"declares {len(props)}: a truncated or corrupt line", file)
                continue
            pos = 0
            for kind, _code, pname in props:
                if kind == "scalar":
                    pos += 1
                    continue
                try:
                    n = int(words[pos])
                except (IndexError, ValueError):
                    raise MeshError(f"{name} {r:,}: no item count for {pname}", file) from None
                if n < 0 or pos + 1 + n > len(words):
                    have = max(len(words) - pos - 1, 0)
                    raise MeshError(f"{name} {r:,} declares {n} items in {pname} and gives "
                                    f"{have}: a truncated or corrupt line", file)
                if pname in _INDEX_NAMES:
                    try:
                        idx = [int(w) for w in words[pos + 1: pos + 1 + n]]
                    except ValueError:
                        raise MeshError(f"{name} {r:,}: a vertex index that is not an integer",
                                        file) from None
                    bad_rows += any(i < 0 or i >= n_vertices for i in idx)
                pos += 1 + n
            if pos != len(words):
                raise MeshError(f"{name} {r:,} has {len(words)} values where its declared "
                                f"lists make {pos}: a corrupt line", file)
    if bad_rows:
        raise _index_error(bad_rows, n_vertices, file)
