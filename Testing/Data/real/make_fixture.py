#!/usr/bin/env python3
"""Crops the real MRI fixture of the evaluation from the INIA19 template and its NeuroMaps atlas.

Run once by a developer (the crops are committed, see README.md beside this file):
    PYTHONPATH=build/python /usr/bin/python3 Testing/Data/real/make_fixture.py ../shared/data Testing/Data/real

Each structure gets the T1 and its label crop (the largest connected component of the label as 1,
other labels as 2, background 0) around its bounding box with an 8-voxel margin, as gzip NRRD in
LPS with the template's geometry.
"""
import gzip
import json
import sys
from pathlib import Path

import numpy as np
from scipy import ndimage

import meshseg

# Labels of different shape (voxels of 0.5 mm): compact, elongated, flat and thin, small and
# compact, irregular. Chosen from the atlas by size and by the inscribed radius (see README.md).
STRUCTURES = {
    98: "compact",
    82: "elongated",
    180: "flat (thin slab)",
    497: "small compact",
    215: "irregular",
}
MARGIN = 8


def write_nrrd(path, array, kind, origin, spacing, direction):
    """array has shape (nz, ny, nx); direction columns are the I, J, K axes (LPS)."""
    nz, ny, nx = array.shape
    axes = " ".join(
        "(" + ",".join(repr(float(direction[r][c] * spacing[c])) for r in range(3)) + ")" for c in range(3))
    header = (
        "NRRD0004\n"
        f"type: {kind}\n"
        "dimension: 3\n"
        "space: left-posterior-superior\n"
        f"sizes: {nx} {ny} {nz}\n"
        f"space directions: {axes}\n"
        "kinds: domain domain domain\n"
        "endian: little\n"
        "encoding: gzip\n"
        "space origin: (" + ",".join(repr(float(o)) for o in origin) + ")\n\n")
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(gzip.compress(np.ascontiguousarray(array).tobytes(), 9))


def main(source, out):
    out = Path(out)
    scene = meshseg.Scene()
    t1 = scene.add_volume_from_file(str(Path(source) / "inia19-t1-brain.nii.gz"))
    atlas = scene.add_volume_from_file(str(Path(source) / "inia19-NeuroMaps.nii.gz"))
    image = t1.array.astype(np.float32)
    labels = atlas.array.astype(np.int32)
    index = {}
    for label, shape in STRUCTURES.items():
        mask = labels == label
        components, count = ndimage.label(mask)
        sizes = np.bincount(components.ravel())[1:]
        largest = components == (np.argmax(sizes) + 1)
        where = np.argwhere(largest)
        lo = np.maximum(where.min(0) - MARGIN, 0)
        hi = np.minimum(where.max(0) + MARGIN + 1, labels.shape)
        crop = tuple(slice(a, b) for a, b in zip(lo, hi))
        label_crop = np.where(largest[crop], 1, np.where(labels[crop] != 0, 2, 0)).astype(np.uint8)
        origin = t1.index_to_physical((float(lo[2]), float(lo[1]), float(lo[0])))
        name = f"inia19_{label}"
        write_nrrd(out / f"{name}_t1.nrrd", image[crop], "float", origin, t1.spacing, t1.direction)
        write_nrrd(out / f"{name}_label.nrrd", label_crop, "uint8", origin, t1.spacing, t1.direction)
        inscribed = ndimage.distance_transform_edt(largest).max() * min(t1.spacing)
        index[name] = {"label": label, "shape": shape, "voxels": int(largest.sum()),
                       "inscribed_radius_mm": round(float(inscribed), 2),
                       "crop_shape_zyx": [int(b - a) for a, b in zip(lo, hi)]}
        print(name, index[name])
    (out / "structures.json").write_text(json.dumps(index, indent=2) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
