#!/usr/bin/env python3
"""Crops the real MRI fixture of the evaluation from the INIA19 template and its NeuroMaps atlas.

Run once by a developer (the crops are committed, see README.md beside this file):
    PYTHONPATH=build/python /usr/bin/python3 Testing/Data/real/make_fixture.py ../shared/data Testing/Data/real

Each structure gets the T1 and its label crop (the largest connected component of the label as 1,
other labels as 2, background 0) around its bounding box with an 8-voxel margin, as gzip NRRD in
LPS with the template's geometry: at the template's 0.5 mm, and from the template resampled to 1 mm
(`_1mm`: 2 x 2 x 2 blocks, the T1's mean and the labels' majority).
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
# The atlas' 14 largest labels (2 to 4.3 cm^3; left and right differ by 1000): large, sheet-like
# (white matter and cortex, inscribed radius 1.7 to 3.5 mm over 20 to 37 mm). All 14 at 1 mm; at
# 0.5 mm the left seven only (the right ones mirror them; together they would be 11 MB).
LARGE = (55, 1055, 193, 1193, 2, 1002, 54, 1054, 1, 1001, 147, 1147, 196, 1196)
LARGE_AT_HALF_MM = (55, 193, 2, 54, 1, 147, 196)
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


def to_1mm(image, labels):
    """2 x 2 x 2 blocks of the 0.5 mm grid: the T1's mean, the label that most of the block has."""
    nz, ny, nx = (n // 2 * 2 for n in image.shape)
    blocks = image[:nz, :ny, :nx].reshape(nz // 2, 2, ny // 2, 2, nx // 2, 2)
    mean = blocks.mean(axis=(1, 3, 5)).astype(np.float32)
    lab = labels[:nz, :ny, :nx].reshape(nz // 2, 2, ny // 2, 2, nx // 2, 2).transpose(0, 2, 4, 1, 3, 5).reshape(nz // 2, ny // 2, nx // 2, 8)
    sorted_lab = np.sort(lab, axis=-1)
    # the most frequent value of each block (ties: the larger)
    runs = np.concatenate([np.ones(sorted_lab.shape[:-1] + (1,), bool), sorted_lab[..., 1:] != sorted_lab[..., :-1]], axis=-1)
    best, best_count = sorted_lab[..., 0].copy(), np.zeros(sorted_lab.shape[:-1], int)
    count = np.zeros(sorted_lab.shape[:-1], int)
    for i in range(8):
        count = np.where(runs[..., i], 1, count + 1)
        better = count >= best_count
        best = np.where(better, sorted_lab[..., i], best)
        best_count = np.where(better, count, best_count)
    return mean, best


def crop_structure(image, labels, label, shape, origin_of, spacing, direction, out, name):
    mask = labels == label
    components, count = ndimage.label(mask)
    sizes = np.bincount(components.ravel())[1:]
    largest = components == (np.argmax(sizes) + 1)
    where = np.argwhere(largest)
    lo = np.maximum(where.min(0) - MARGIN, 0)
    hi = np.minimum(where.max(0) + MARGIN + 1, labels.shape)
    crop = tuple(slice(a, b) for a, b in zip(lo, hi))
    label_crop = np.where(largest[crop], 1, np.where(labels[crop] != 0, 2, 0)).astype(np.uint8)
    origin = origin_of(lo)
    write_nrrd(out / f"{name}_t1.nrrd", image[crop], "float", origin, spacing, direction)
    write_nrrd(out / f"{name}_label.nrrd", label_crop, "uint8", origin, spacing, direction)
    inscribed = ndimage.distance_transform_edt(largest).max() * min(spacing)
    entry = {"label": label, "shape": shape, "voxels": int(largest.sum()), "voxel_mm": float(min(spacing)),
             "volume_cm3": round(float(largest.sum() * np.prod(spacing)) / 1000.0, 2),
             "inscribed_radius_mm": round(float(inscribed), 2),
             "crop_shape_zyx": [int(b - a) for a, b in zip(lo, hi)]}
    print(name, entry)
    return entry


def main(source, out):
    out = Path(out)
    scene = meshseg.Scene()
    t1 = scene.add_volume_from_file(str(Path(source) / "inia19-t1-brain.nii.gz"))
    atlas = scene.add_volume_from_file(str(Path(source) / "inia19-NeuroMaps.nii.gz"))
    image = t1.array.astype(np.float32)
    labels = atlas.array.astype(np.int32)
    index = {}
    shapes = {**STRUCTURES, **{label: "large" for label in LARGE}}
    half = lambda lo: t1.index_to_physical((float(lo[2]), float(lo[1]), float(lo[0])))
    for label, shape in {**STRUCTURES, **{label: "large" for label in LARGE_AT_HALF_MM}}.items():
        index[f"inia19_{label}"] = crop_structure(image, labels, label, shape, half, t1.spacing, t1.direction, out,
                                                  f"inia19_{label}")
    # The same MRI at 1 mm (2 x 2 x 2 blocks; a block's centre lies half a fine voxel beyond its first).
    coarse, coarse_labels = to_1mm(image, labels)
    spacing = tuple(2.0 * s for s in t1.spacing)
    whole = lambda lo: t1.index_to_physical((2.0 * lo[2] + 0.5, 2.0 * lo[1] + 0.5, 2.0 * lo[0] + 0.5))
    for label, shape in shapes.items():
        index[f"inia19_{label}_1mm"] = crop_structure(coarse, coarse_labels, label, shape, whole, spacing, t1.direction,
                                                      out, f"inia19_{label}_1mm")
    (out / "structures.json").write_text(json.dumps(index, indent=2) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
