"""Reading writer.vtk's files without VTK: ParaView collections (.pvd) and PolyData (.vtp) as
plugins/io-vtk writes them (docs/plugins/writer/vtk.md): inline base64 "binary" DataArrays, each
one block with a UInt64 byte count, little-endian Float64 and Int64 (ascii arrays are read too)."""
import base64
import pathlib
import xml.etree.ElementTree as ET

import numpy as np

_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4", "UInt64": "<u8", "UInt32": "<u4",
          "UInt8": "<u1", "Int8": "<i1"}


def read_collection(pvd):
    """[(time_s, path)] of a .pvd, in file order; paths resolved against the .pvd's folder."""
    pvd = pathlib.Path(pvd)
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), pvd.parent / d.get("file")) for d in root.iter("DataSet")]


def _array(element, header):
    dtype = np.dtype(_TYPES[element.get("type")])
    components = int(element.get("NumberOfComponents", "1"))
    fmt = element.get("format", "ascii")
    text = (element.text or "").strip()
    if fmt == "binary":
        raw = base64.b64decode(text)
        size = int(np.frombuffer(raw[:8], dtype="<u8")[0]) if header == "UInt64" else \
            int(np.frombuffer(raw[:4], dtype="<u4")[0])
        start = 8 if header == "UInt64" else 4
        values = np.frombuffer(raw[start:start + size], dtype=dtype)
    elif fmt == "ascii":
        values = np.array(text.split(), dtype=dtype)
    else:
        raise ValueError(f"DataArray {element.get('Name')}: format {fmt} is not read here (appended data?)")
    return values.reshape(-1, components) if components > 1 else values


def read_polydata(path):
    """A .vtp's first piece: {"points": (n, 3), "point_data": {name: array}, "cell_data": {...},
    "verts"/"lines": (connectivity, offsets)}."""
    root = ET.parse(path).getroot()
    header = root.get("header_type", "UInt32")
    piece = root.find("PolyData/Piece")
    if piece is None:
        raise ValueError(f"{path}: no PolyData piece")
    out = {"points": _array(piece.find("Points/DataArray"), header).reshape(-1, 3), "point_data": {},
           "cell_data": {}}
    for section, key in (("PointData", "point_data"), ("CellData", "cell_data")):
        for a in piece.findall(f"{section}/DataArray"):
            out[key][a.get("Name")] = _array(a, header)
    for cells in ("Verts", "Lines"):
        node = piece.find(cells)
        if node is not None:
            arrays = {a.get("Name"): _array(a, header) for a in node.findall("DataArray")}
            out[cells.lower()] = (arrays.get("connectivity"), arrays.get("offsets"))
    return out


def line_segments(polydata):
    """(n, 2, 3) end points of a PolyData's lines of two points each (writer.vtk's contacts)."""
    connectivity, offsets = polydata.get("lines", (None, None))
    if connectivity is None or len(offsets) == 0:
        return np.zeros((0, 2, 3))
    starts = np.concatenate([[0], offsets[:-1]])
    pts = polydata["points"]
    return np.stack([pts[connectivity[starts]], pts[connectivity[starts + 1]]], axis=1)
