#!/usr/bin/env python3
"""A start grown from one click against the best-fitting sphere (issue 27, item 3), per structure.

On each structure of Testing/Data/real the click is at the structure's deepest interior point near
its centroid (simulated_user.Truth). The grown start is logic.grow_from_click there, by
confidence-connected growing and by a geodesic active contour, without a radius (10, 20, 40 mm
until the region stays inside its box) and with the box a person would give it, the structure's
own half extent; the sphere is the best-fitting one of the evaluation. Dice of
each start against the expert label (numpy), or the error when the region leaks.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/grow_starts.py [OUT.md]
"""
import sys

import numpy as np

import meshseg
import simulated_user

FIXTURE = simulated_user.FIXTURE


def dice(mesh, volume, inside):
    mask = meshseg.labelmap.from_mesh(mesh, volume).array.astype(bool)
    return 2.0 * float((mask & inside).sum()) / float(mask.sum() + inside.sum())


def compare(name):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    truth = simulated_user.Truth(scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd")))
    z, y, x = truth.centre_index
    click = volume.index_to_physical((float(x), float(y), float(z)))
    where = np.argwhere(truth.inside)
    half_extent = 0.5 * float(np.max((where.max(0) - where.min(0) + 1) * np.array(volume.spacing)[::-1]))
    logic = meshseg.Logic(scene)
    row = {"structure": name, "sphere": dice(scene.add_icosphere(center=click, radius=truth.best_sphere_radius(),
                                                                   subdivisions=5), volume, truth.inside)}
    for key, radius, method in (("grown", None, "confidence"), ("grown_in_extent", half_extent, "confidence"),
                                ("geodesic", None, "geodesic"), ("geodesic_in_extent", half_extent, "geodesic")):
        logic.set_active_volume(volume)
        try:
            row[key] = dice(logic.grow_from_click(click, radius=radius, method=method), volume, truth.inside)
        except RuntimeError as error:
            row[key] = "leaks" if "leaks" in str(error) else str(error)
    row["half_extent"] = half_extent
    return row


def table(names):
    lines = ["| structure | sphere (best fit) | confidence-connected, automatic box | in the half extent (mm) | "
             "geodesic active contour, automatic box | in the half extent |", "|---|---|---|---|---|---|"]
    for name in names:
        r = compare(name)
        cell = lambda v: f"{v:.3f}" if isinstance(v, float) else v  # noqa: E731
        lines.append(f"| {name} | {r['sphere']:.3f} | {cell(r['grown'])} | {cell(r['grown_in_extent'])} "
                     f"({r['half_extent']:.1f}) | {cell(r['geodesic'])} | {cell(r['geodesic_in_extent'])} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    names = simulated_user.structure_names() + simulated_user.structure_names(large=True)
    text = table(names)
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            f.write(text)
    print(text)
