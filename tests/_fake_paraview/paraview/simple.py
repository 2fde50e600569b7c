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


def CreateView(kind):
    CALLS.append(("CreateView", kind))
    return _Proxy(kind)


def XMLPartitionedPolydataReader(FileName):
    for name in FileName:
        if not os.path.isfile(name):
            raise FileNotFoundError(name)
    CALLS.append(("reader", FileName))
    return _Proxy("reader", FileName=FileName)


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
