#!/usr/bin/env python3
"""Correcting an automatic segmentation (issue 26; thesis sec. 1.6, the second aim): the simulated
user of simulated_user.py imports an imperfect labelmap, made from the expert label the way
automatic methods fail, and corrects it by drags through the Python API.

The failures, on each structure of Testing/Data/real (0.5 mm voxels):
- too large: the label dilated by 1.5 mm;
- too small: the label eroded by 1 mm;
- a part missing: the voxels beyond 60 % of the structure's extent along its longest axis removed;
- a leak into a neighbour: the neighbouring tissue (label 2 of the fixture) within 2 mm of the
  structure, on one side of its centre, added.
Each is written as a labelmap file, imported with scene.add_segmentation_from_file onto the T1 and
corrected by up to 20 drags (the same user: the worst-fitting cut point dragged to the true
boundary); the user starting from the sphere (40 drags) is the comparison. Dice and distances are
measured outside the code under test (the mesh's labelmap against the label, scipy's distance
transform); every imported and corrected mesh is checked by the independent triangle oracle.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/correction_user.py OUT_DIR

writes OUT_DIR/correction.json and correction.md.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

import meshseg
import simulated_user

FIXTURE = simulated_user.FIXTURE
CORRECTION_DRAGS = 20
SPHERE_DRAGS = 40
TARGET = 0.9
FAILURES = ("too large", "too small", "part missing", "leak")
USERS = (("simple", False), ("normals", True))


def ball(radius_mm, spacing):
    r = [int(np.ceil(radius_mm / s)) for s in spacing]
    z, y, x = np.mgrid[-r[0]:r[0] + 1, -r[1]:r[1] + 1, -r[2]:r[2] + 1]
    return (z * spacing[0]) ** 2 + (y * spacing[1]) ** 2 + (x * spacing[2]) ** 2 <= radius_mm ** 2


def automatic(label, failure, spacing_zyx):
    """The imperfect labelmap (0/1, (z, y, x)) of one failure."""
    inside = label == 1
    if failure == "too large":
        return ndimage.binary_dilation(inside, ball(1.5, spacing_zyx))
    if failure == "too small":
        return ndimage.binary_erosion(inside, ball(1.0, spacing_zyx))
    points = np.argwhere(inside) * spacing_zyx
    centre = points.mean(axis=0)
    if failure == "part missing":
        # The longest axis of the voxels' spread; the part beyond 60 % of the extent along it goes.
        axis = np.linalg.svd(points - centre, full_matrices=False)[2][0]
        t = (points - centre) @ axis
        cut = t.min() + 0.6 * (t.max() - t.min())
        grid = np.indices(inside.shape).reshape(3, -1).T * spacing_zyx
        keep = ((grid - centre) @ axis <= cut).reshape(inside.shape)
        return inside & keep
    if failure == "leak":
        near = ndimage.binary_dilation(inside, ball(2.0, spacing_zyx))
        side = (np.indices(inside.shape)[2] * spacing_zyx[2]) > centre[2]  # one side along I
        return inside | (near & (label == 2) & side)
    raise ValueError(failure)


def mean_surface_distance(a, b, spacing_zyx):
    """Mean of the symmetric distances between the voxel boundaries of two masks (mm)."""
    def border(m):
        return m & ~ndimage.binary_erosion(m)
    da = ndimage.distance_transform_edt(~border(b), sampling=spacing_zyx)[border(a)]
    db = ndimage.distance_transform_edt(~border(a), sampling=spacing_zyx)[border(b)]
    return float((da.sum() + db.sum()) / (len(da) + len(db)))


def drags_to(dice, target=TARGET):
    """The number of drags after which the Dice first reaches the target (None if never)."""
    for n, d in enumerate(dice):
        if d >= target:
            return n
    return None


def correct(name, failure, method, sticky, out):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    label = scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd"))
    spacing_zyx = np.array(label.spacing)[::-1]
    mask = automatic(label.array, failure, spacing_zyx)
    labelmap = scene.add_volume_from_array(mask.astype(np.float32), spacing=label.spacing, origin=label.origin,
                                           direction=np.array(label.direction), name="automatic")
    path = Path(out) / f"{name}_{failure.replace(' ', '_')}.nrrd"
    labelmap.save(str(path))
    start = time.time()
    (mesh,) = scene.add_segmentation_from_file(str(path), reference=volume)
    seconds_import = time.time() - start
    truth = simulated_user.Truth(label)
    imported = {"vertices": mesh.vertices.copy(), "faces": mesh.faces.copy(), "check": mesh.check(),
                "self_intersections": meshseg.metrics.self_intersections(mesh)}
    import_mask = meshseg.labelmap.from_mesh(mesh, volume).array != 0
    distance_at_import = mean_surface_distance(import_mask, truth.inside, spacing_zyx)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    dice, prevented = simulated_user.drag(logic, volume, mesh, truth, CORRECTION_DRAGS, method, sticky)
    corrected_mask = meshseg.labelmap.from_mesh(mesh, volume).array != 0
    # The corrected result as a .seg.nrrd, and imported again.
    exported = Path(out) / f"{name}_{failure.replace(' ', '_')}_{method}.seg.nrrd"
    scene.save_segmentation(str(exported), [mesh], volume)
    again_scene = meshseg.Scene()
    again_volume = again_scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    (again,) = again_scene.add_segmentation_from_file(str(exported), reference=again_volume)
    again_path = Path(out) / f"{name}_{failure.replace(' ', '_')}_{method}_again.seg.nrrd"
    again_scene.save_segmentation(str(again_path), [again], again_volume)
    return {
        "structure": name, "failure": failure, "method": method, "sticky_edges": sticky,
        "dice": dice, "dice_at_import": dice[0], "final_dice": dice[-1],
        "distance_at_import": distance_at_import,
        "distance_final": mean_surface_distance(corrected_mask, truth.inside, spacing_zyx),
        "drags_to_target": drags_to(dice), "guard_interventions": prevented,
        "imported": imported, "corrected": {"vertices": mesh.vertices.copy(), "faces": mesh.faces.copy(),
                                            "check": mesh.check(),
                                            "self_intersections": meshseg.metrics.self_intersections(mesh)},
        "corrected_mask": corrected_mask, "exported": str(exported), "exported_again": str(again_path),
        "import_faces": int(len(imported["faces"])), "seconds_import": seconds_import,
        "seconds": time.time() - start,
    }


def from_sphere(name, method, sticky):
    run = simulated_user.segment(name, method, sticky, drags=SPHERE_DRAGS)
    return {"structure": name, "method": method, "sticky_edges": sticky, "dice": run["dice"],
            "dice_at_start": run["dice"][0], "final_dice_20": run["dice"][min(CORRECTION_DRAGS, len(run["dice"]) - 1)],
            "final_dice": run["dice"][-1], "drags_to_target": drags_to(run["dice"])}


def evaluate(out, structures=None, users=USERS, failures=FAILURES):
    Path(out).mkdir(parents=True, exist_ok=True)
    names = structures or simulated_user.structure_names()
    corrections = [correct(n, f, m, s, out) for n in names for f in failures for m, s in users]
    spheres = [from_sphere(n, m, s) for n in names for m, s in users]
    return corrections, spheres


def write_report(corrections, spheres, out):
    out = Path(out)
    plain = [{k: v for k, v in r.items() if k not in ("imported", "corrected", "corrected_mask")} for r in corrections]
    (out / "correction.json").write_text(json.dumps({"corrections": plain, "spheres": spheres}, indent=1))
    def drags(n, limit):
        return f"{n}" if n is not None else f"> {limit}"
    lines = [f"| structure | failure | user | Dice at import | mean distance at import (mm) | drags to Dice {TARGET} | "
             f"Dice after {CORRECTION_DRAGS} drags | mean distance after (mm) | from the sphere: drags to {TARGET}, "
             f"Dice after {CORRECTION_DRAGS} |", "|---|---|---|---|---|---|---|---|---|"]
    sphere_of = {(s["structure"], s["method"]): s for s in spheres}
    for r in corrections:
        s = sphere_of[(r["structure"], r["method"])]
        lines.append(f"| {r['structure']} | {r['failure']} | {r['method']}, Sticky {'on' if r['sticky_edges'] else 'off'} | "
                     f"{r['dice_at_import']:.3f} | {r['distance_at_import']:.2f} | "
                     f"{drags(r['drags_to_target'], CORRECTION_DRAGS)} | {r['final_dice']:.3f} | "
                     f"{r['distance_final']:.2f} | {drags(s['drags_to_target'], SPHERE_DRAGS)}, {s['final_dice_20']:.3f} |")
    (out / "correction.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "correction-output"
    corrections, spheres = evaluate(folder)
    write_report(corrections, spheres, folder)
    print((Path(folder) / "correction.md").read_text())
