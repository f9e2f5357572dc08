# SPDX-License-Identifier: LGPL-2.1-or-later
"""Reading what a run wrote: the PVD/PVTU/VTU files of its solutions and its CSV tables.

Only the Python standard library and numpy: the VTU pieces are deal.II's
(binary, zlib-compressed or raw, base64), read into point coordinates and
point data arrays; nothing of ParaView or VTK is needed.
"""
import base64
import csv
import os
import re
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy

TYPES = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8",
         "UInt8": "<u1", "UInt32": "<u4", "UInt64": "<u8"}


def _decode(text, dtype, compressed, header_type):
    """The values of one binary DataArray: base64 of a header then of the (compressed) data."""
    text = "".join(text.split())
    word = numpy.dtype(header_type).itemsize
    if not compressed:
        # One base64 stream: the byte count, then the data.
        raw = base64.b64decode(text)
        return numpy.frombuffer(raw[word:], dtype=dtype)
    # The header is base64 on its own: its first words give the number of blocks.
    first = base64.b64decode(text[:8 if word == 4 else 16])
    n_blocks = struct.unpack("<I" if word == 4 else "<Q", first[:word])[0]
    header_bytes = (3 + n_blocks) * word
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = numpy.frombuffer(base64.b64decode(text[:header_chars]), dtype=header_type)
    sizes = header[3:3 + n_blocks]
    data = base64.b64decode(text[header_chars:])
    out, offset = [], 0
    for size in sizes:
        out.append(zlib.decompress(data[offset:offset + int(size)]))
        offset += int(size)
    return numpy.frombuffer(b"".join(out), dtype=dtype)


def read_vtu(path):
    """(points (n, 3), {name: values (n,) or (n, k)}) of the point data of one VTU piece."""
    root = ET.parse(path).getroot()
    compressed = root.get("compressor") is not None
    header_type = "<u8" if root.get("header_type") == "UInt64" else "<u4"

    def values(array):
        v = _decode(array.text or "", TYPES[array.get("type")], compressed, header_type)
        k = int(array.get("NumberOfComponents", "1"))
        return v.reshape(-1, k) if k > 1 else v

    piece = root.find("UnstructuredGrid/Piece")
    points = values(piece.find("Points/DataArray")).astype(float)
    data = {a.get("Name"): values(a).astype(float) for a in piece.findall("PointData/DataArray")}
    return points, data


def read_pvtu(path):
    """read_vtu() of every piece of a PVTU file, concatenated."""
    folder = os.path.dirname(path)
    sources = [p.get("Source") for p in ET.parse(path).getroot().iter("Piece")]
    parts = [read_vtu(os.path.join(folder, s)) for s in sources]
    points = numpy.concatenate([p for p, _ in parts])
    data = {name: numpy.concatenate([d[name] for _, d in parts]) for name in parts[0][1]}
    return points, data


def solution_files(directory, name="solution"):
    """{solution id: PVTU path} of the solutions a run wrote (NAME_NNNN.pvtu, NNNN the id)."""
    pattern = re.compile(re.escape(name) + r"_(\d+)\.pvtu$")
    return {int(m.group(1)): os.path.join(directory, f) for f in sorted(os.listdir(directory))
            for m in [pattern.match(f)] if m}


def read_csv(path):
    """The rows of a CSV table the program wrote, as dicts of numbers (strings where not)."""
    def number(x):
        try:
            return float(x)
        except ValueError:
            return x
    with open(path) as f:
        return [{k: number(v) for k, v in row.items()} for row in csv.DictReader(f)]


def save(figure, directory, output, default_name, dpi=110):
    """Save @p figure as @p output, or as DIRECTORY/DEFAULT_NAME; return the path."""
    figure.tight_layout()
    path = output or os.path.join(directory, default_name)
    figure.savefig(path, dpi=dpi)
    return path
