#!/usr/bin/env python3
"""4D propagation measured with the simulated user (thesis sec. 4.14, 4.15.2, 6.4).

For each 4D case the simulated user of simulated_user.py segments item 0 (40 drags, the simple
method, Sticky Edges on) while the logic records; then every other item gets
  - copy:       item 0's final mesh (Set Mesh, alg. 4.16),
  - unweighted: the recorded operations propagated (alg. 4.17), each item's drags on its own cut
                and snapping to its own edges,
  - weighted:   the same, scaled by the Gaussian of the item distance (sec. 4.14, sigma = a third
                of the items),
  - tracked:    item 0's final mesh carried along the image motion (Track Mesh; time series only),
and is measured against its own truth: Dice (the mesh's labelmap against the label) and the mean
distance of the mesh's vertices to the true boundary (mm, from the label's distance transform),
both outside the code under test. Then the same simulated user corrects each item from each start
until it reaches item 0's final Dice (at most 20 drags): the number of drags it needed.

Cases: the real MRI structure inia19_98 warped over 10 frames by a smooth non-rigid field (up to
2.5 mm, growing with the frame, labels warped with it), the demo's 3D+T beating ventricle and its
3D+M multimodal phantom.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/propagation_user.py OUT_DIR [DEMO_DATA]
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

import meshseg
from simulated_user import FIXTURE, Truth, drag

RECORDED_DRAGS = 40
CORRECTION_DRAGS = 20
MODES = ("copy", "unweighted", "weighted", "tracked")


def modes(kind):
    """Track Mesh follows motion between time points; a 3D+M set has none."""
    return MODES if kind == "time" else MODES[:-1]


def write_nrrd(path, array, volume):
    """A 3D float NRRD on the geometry of `volume` (array in (z, y, x) order)."""
    spacing, origin, direction = volume.spacing, volume.origin, np.array(volume.direction)
    columns = [direction[:, a] * spacing[a] for a in range(3)]
    header = ("NRRD0004\ntype: float\ndimension: 3\nspace: left-posterior-superior\n"
              f"sizes: {array.shape[2]} {array.shape[1]} {array.shape[0]}\n"
              "space directions: " + " ".join(f"({c[0]!r},{c[1]!r},{c[2]!r})" for c in columns) + "\n"
              f"space origin: ({origin[0]!r},{origin[1]!r},{origin[2]!r})\nendian: little\nencoding: raw\n\n")
    Path(path).write_bytes(header.encode() + np.ascontiguousarray(array, dtype="<f4").tobytes())


def warped_real_case(folder, name="inia19_98", frames=10, amplitude=2.5, seed=11):
    """The real MRI crop and its label warped by u_t = amplitude * t/(frames-1) * f, f a smooth
    random unit-peak field (Gaussian-filtered noise, 6 mm); returns the T1 and label paths."""
    scene = meshseg.Scene()
    t1 = scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    label = scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd"))
    image, mask = t1.array.astype(np.float32), (label.array == 1).astype(np.float32)
    spacing_zyx = np.array(t1.spacing)[::-1]
    rng = np.random.default_rng(seed)
    field = np.stack([ndimage.gaussian_filter(rng.standard_normal(image.shape), 6.0 / spacing_zyx) for _ in range(3)])
    field /= np.linalg.norm(field, axis=0).max()
    grid = np.indices(image.shape).astype(np.float64)
    images, labels = [], []
    for t in range(frames):
        displacement = amplitude * t / (frames - 1) * field / spacing_zyx[:, None, None, None]  # voxels
        coords = grid - displacement  # backward map: the frame at x shows the reference at x - u(x)
        warped_image = ndimage.map_coordinates(image, coords, order=1, mode="nearest")
        warped_label = ndimage.map_coordinates(mask, coords, order=1, mode="nearest") >= 0.5
        images.append(folder / f"{name}_t{t}.nrrd")
        labels.append(folder / f"{name}_label_t{t}.nrrd")
        write_nrrd(images[-1], warped_image, t1)
        write_nrrd(labels[-1], warped_label.astype(np.float32), t1)
    return [str(p) for p in images], [str(p) for p in labels]


def phantom_case(folder, demo, stem, label_value, items=None):
    """A demo phantom: its 4D volume files and a binary label file per item."""
    scene = meshseg.Scene()
    # One label file: 4D (a labelmap per item) or 3D (one for every modality of a registered 3D+M).
    label_items = scene.add_volume_sequence_from_file(str(demo / f"{stem}_labels.nrrd"))
    sequence = scene.add_volume_sequence_from_file(str(demo / f"{stem}.nrrd"))
    n = len(sequence) if items is None else items
    images, labels = [], []
    for t in range(n):
        images.append(folder / f"{stem}_t{t}.nrrd")
        labels.append(folder / f"{stem}_label_t{t}.nrrd")
        write_nrrd(images[-1], sequence[t].array, sequence[t])
        source = label_items[t] if len(label_items) > 1 else label_items[0]
        write_nrrd(labels[-1], (source.array == label_value).astype(np.float32), sequence[t])
    return [str(p) for p in images], [str(p) for p in labels]


def surface_distance(mesh, truth):
    """Mean |signed distance| of the mesh's vertices to the true boundary (mm)."""
    inside = truth.inside
    sampling = truth.spacing[::-1]
    sd = ndimage.distance_transform_edt(~inside, sampling=sampling) - ndimage.distance_transform_edt(inside, sampling=sampling)
    ijk = np.array([truth.volume.physical_to_index(tuple(v)) for v in mesh.vertices])
    return float(np.mean(np.abs(ndimage.map_coordinates(sd, ijk[:, ::-1].T, order=1, mode="nearest"))))


def run_case(case, images, labels, kind):
    scene = meshseg.Scene()
    sequence = scene.add_volume_sequence_from_files(images, kind=kind)
    truths = [Truth(scene.add_volume_from_file(p)) for p in labels]
    z, y, x = truths[0].centre_index
    centre = sequence[0].index_to_physical((float(x), float(y), float(z)))
    mesh = scene.add_icosphere(center=tuple(centre), radius=truths[0].best_sphere_radius(), subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, sequence, 0)  # every other item gets a copy of the start sphere
    items = list(range(1, len(sequence)))
    spheres = {i: logic.mesh_of(i).vertices for i in items}
    start = time.time()
    logic.start_recording()
    dice0, _ = drag(logic, sequence[0], mesh, truths[0], RECORDED_DRAGS, "simple", True)
    ops = logic.stop_recording()
    rows = {mode: {} for mode in modes(kind)}
    for mode in modes(kind):
        logic.set_active(mesh, sequence, 0)
        if mode == "copy":
            logic.set_mesh_to(items)
        elif mode == "tracked":
            logic.track_mesh(items)
        else:
            logic.propagate(ops, weighted=(mode == "weighted"))
        for i in items:
            target = logic.mesh_of(i)
            dice = meshseg.metrics.dice(meshseg.labelmap.from_mesh(target, sequence[i]), truths[i].inside.astype(np.uint8))
            rows[mode][i] = {"dice": dice, "distance": surface_distance(target, truths[i]),
                             "self_intersections": meshseg.metrics.self_intersections(target)}
        # Corrections: from this start, drags on the item's own volume until item 0's final Dice.
        for i in items:
            logic.set_active(logic.mesh_of(i), sequence, i)
            curve, _ = drag(logic, sequence[i], logic.mesh_of(i), truths[i], CORRECTION_DRAGS, "simple", True,
                            target_dice=dice0[-1])
            rows[mode][i]["corrections"] = len(curve) - 1 if curve[-1] >= dice0[-1] else None
            rows[mode][i]["corrected_dice"] = curve[-1]
        for i in items:  # every item back to its start sphere for the next mode
            logic.mesh_of(i).set_vertices(spheres[i])
    return {"case": case, "kind": kind, "items": len(sequence), "recorded": len(ops), "item0_dice": dice0[-1],
            "rows": rows, "seconds": time.time() - start}


def report(results, out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "propagation.json").write_text(json.dumps(results, indent=1))
    lines = []
    for r in results:
        case_modes = modes(r["kind"])
        lines += [f"**{r['case']}**: {r['items']} items; item 0 segmented with {r['recorded']} recorded drags to "
                  f"Dice {r['item0_dice']:.3f}.", "",
                  "| item | " + " | ".join(f"Dice {m}" for m in case_modes) + " | " +
                  " | ".join(f"distance {m} (mm)" for m in case_modes) + " | " +
                  " | ".join(f"drags to item 0's Dice, {m}" for m in case_modes) + " |",
                  "|---" * (1 + 3 * len(case_modes)) + "|"]
        for i in sorted(r["rows"]["copy"], key=int):
            cells = [f"{r['rows'][m][i]['dice']:.3f}" for m in case_modes]
            cells += [f"{r['rows'][m][i]['distance']:.2f}" for m in case_modes]
            cells += [str(r["rows"][m][i]["corrections"]) if r["rows"][m][i]["corrections"] is not None
                      else f">{CORRECTION_DRAGS} ({r['rows'][m][i]['corrected_dice']:.3f})" for m in case_modes]
            lines.append(f"| {i} | " + " | ".join(cells) + " |")
        means = []
        for m in case_modes:
            values = [v["dice"] for v in r["rows"][m].values()]
            drags = [v["corrections"] if v["corrections"] is not None else CORRECTION_DRAGS + 1 for v in r["rows"][m].values()]
            means.append(f"{m}: Dice {np.mean(values):.3f}, drags {np.mean(drags):.1f}")
        lines += ["", "Means: " + "; ".join(means) + ".", ""]
    (out / "propagation.md").write_text("\n".join(lines) + "\n")


def cases(folder, demo):
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    real = warped_real_case(folder)
    yield "real MRI inia19_98, warped over 10 frames (3D+T)", real[0], real[1], "time"
    if demo is not None:
        cine = phantom_case(folder, Path(demo), "lv_cine", 1, items=10)
        yield "beating ventricle phantom, first 10 time points (3D+T)", cine[0], cine[1], "time"
        multi = phantom_case(folder, Path(demo), "multimodal", 1)
        yield "multimodal phantom (3D+M)", multi[0], multi[1], "modality"


if __name__ == "__main__":
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "propagation-output")
    demo = sys.argv[2] if len(sys.argv) > 2 else None
    results = [run_case(*case) for case in cases(out / "data", demo)]
    report(results, out)
    print((out / "propagation.md").read_text())
