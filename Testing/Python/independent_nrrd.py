"""A NRRD reader for the tests (numpy, gzip; no code of the project): the header's fields and
key/value pairs, and the voxels as an array of shape (layers, K, J, I) for a list axis first, else
(1, K, J, I). Enough for the segmentation files the project writes and the fixtures it reads."""
import gzip

import numpy as np

TYPES = {"unsigned char": "u1", "uchar": "u1", "uint8": "u1", "signed char": "i1", "char": "i1", "int8": "i1",
         "short": "i2", "int16": "i2", "unsigned short": "u2", "ushort": "u2", "uint16": "u2",
         "int": "i4", "int32": "i4", "unsigned int": "u4", "uint32": "u4", "float": "f4", "double": "f8"}


def unescape(value):
    out, i = [], 0
    while i < len(value):
        if value[i] == "\\" and i + 1 < len(value):
            out.append("\n" if value[i + 1] == "n" else value[i + 1])
            i += 2
        else:
            out.append(value[i])
            i += 1
    return "".join(out)


def read_nrrd(path):
    """(fields, keys, voxels): fields of the NRRD header, its key:=value pairs, the voxels."""
    raw = open(path, "rb").read()
    end = raw.index(b"\n\n")
    lines = raw[:end].decode("utf-8").split("\n")
    assert lines[0].startswith("NRRD000"), lines[0]
    fields, keys = {}, {}
    for line in lines[1:]:
        if line.startswith("#") or not line:
            continue
        if ":=" in line:
            key, value = line.split(":=", 1)
            keys[key] = unescape(value)
        else:
            field, value = line.split(":", 1)
            fields[field.strip()] = value.strip()
    sizes = [int(s) for s in fields["sizes"].split()]
    kinds = fields.get("kinds", "").split()
    dtype = np.dtype(TYPES[fields["type"]])
    if dtype.itemsize > 1:
        dtype = dtype.newbyteorder("<" if fields.get("endian", "little") == "little" else ">")
    body = raw[end + 2:]
    if fields["encoding"] in ("gzip", "gz"):
        body = gzip.decompress(body)
    else:
        assert fields["encoding"] == "raw", fields["encoding"]
    voxels = np.frombuffer(body, dtype=dtype, count=int(np.prod(sizes)))
    if len(sizes) == 4:
        assert kinds[0] == "list", kinds
        voxels = np.moveaxis(voxels.reshape(sizes[::-1]), -1, 0)  # (layers, K, J, I)
    else:
        voxels = voxels.reshape(sizes[::-1])[None]
    return fields, keys, voxels


def segments_of(keys):
    """The per-segment key/value pairs: [{'ID': ..., 'Name': ..., ...}] in segment order."""
    segments = []
    while f"Segment{len(segments)}_ID" in keys:
        prefix = f"Segment{len(segments)}_"
        segments.append({k[len(prefix):]: v for k, v in keys.items() if k.startswith(prefix)})
    return segments


def segment_voxels(keys, voxels, n):
    """The voxels of segment n as a set of (i, j, k) in the reference image's indices (the file's
    plus Segmentation_ReferenceImageExtentOffset), within the segment's extent."""
    s = segments_of(keys)[n]
    offset = [int(v) for v in keys.get("Segmentation_ReferenceImageExtentOffset", "0 0 0").split()]
    e = [int(v) for v in s["Extent"].split()]
    layer = voxels[int(s.get("Layer", n))]
    if e[0] > e[1] or e[2] > e[3] or e[4] > e[5]:
        return set()
    box = layer[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1]
    k, j, i = np.nonzero(box == int(s.get("LabelValue", 1)))
    return {(int(a) + e[0] + offset[0], int(b) + e[2] + offset[1], int(c) + e[4] + offset[2])
            for a, b, c in zip(i, j, k)}
