"""A stand-in for ``paraview.simple``: records the calls, checks their arguments."""

import json
import os
import struct
import zlib

CALLS = []


class _Proxy:
    def __init__(self, kind, **props):
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "props", dict(props))

    def __setattr__(self, name, value):
        if name == "ShaderReplacements":
            json.loads(value)  # what ParaView parses
        self.props[name] = value


def Connect(host, port):
    """A connection, or None (as ParaView after its 60 s of retries) with FAKE_PARAVIEW_REFUSE."""
    CALLS.append(("Connect", host, int(port)))
    return None if os.environ.get("FAKE_PARAVIEW_REFUSE") else servermanager.ActiveConnection


def ReverseConnect(port):
    CALLS.append(("ReverseConnect", int(port)))
    return None if os.environ.get("FAKE_PARAVIEW_REFUSE") else servermanager.ActiveConnection


def AddLight(view):
    """A light: the script sets numbers on it (a name would be text)."""
    CALLS.append(("AddLight",))
    return _Proxy("light")


def RenameSource(name, source):
    assert isinstance(name, str)
    CALLS.append(("RenameSource", name))


def CreateView(kind):
    CALLS.append(("CreateView", kind))
    return _Proxy(kind)


class _DataInformation:
    def __init__(self, cells):
        self.cells = cells

    def GetNumberOfCells(self):
        return self.cells


class _Reader(_Proxy):
    """A partitioned reader: counts the triangles of the pieces it finds (as ParaView,
    which reads a missing piece as none)."""

    def UpdatePipeline(self):
        CALLS.append(("UpdatePipeline",))

    def GetDataInformation(self):
        import re

        cells = 0
        for name in self.props["FileName"]:
            with open(name, encoding="utf-8") as f:
                sources = re.findall(r'<Piece Source="([^"]+)"', f.read())
            for src in sources:
                piece = os.path.join(os.path.dirname(name), src)
                if os.path.isfile(piece):
                    with open(piece, "rb") as f:
                        head = f.read(4096).decode("latin-1")
                    cells += sum(int(n) for n in re.findall(r'NumberOfPolys="(\d+)"', head))
        return _DataInformation(cells)


def XMLPartitionedPolydataReader(FileName):
    for name in FileName:
        if not os.path.isfile(name):
            raise FileNotFoundError(name)
    CALLS.append(("reader", FileName))
    return _Reader("reader", FileName=FileName)


def Show(source, view):
    CALLS.append(("Show", source.kind))
    return _Proxy("representation")


def Render(view):
    CALLS.append(("Render",))


def _png(width, height):
    raw = b"".join(b"\x00" + b"\x80" * (3 * width) for _ in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(
            ">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def SaveScreenshot(path, view, ImageResolution, TransparentBackground=0):
    CALLS.append(("SaveScreenshot", path))
    with open(path, "wb") as f:
        f.write(_png(*ImageResolution))


class _Connection:
    @staticmethod
    def GetNumberOfDataPartitions():
        return 1


class servermanager:  # noqa: N801 (ParaView's name)
    ActiveConnection = _Connection()
