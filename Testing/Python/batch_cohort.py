"""A generated cohort for the batch runner's tests and benchmark: phantom studies of varied shapes,
shifts, noise and voxel sizes, each with its reference labelmap, a start mesh, and (3D studies) a
correction recorded on it, and the manifest that runs them.

    python3 batch_cohort.py OUT_DIR [--studies N] [--sequences M] [--items T] [--subdivisions S]
"""

import argparse
import json
import math
import os

import numpy

import meshseg

SPACINGS = [(1.0, 1.0, 1.0), (0.8, 0.8, 1.5), (1.25, 1.25, 1.25)]


def _ellipsoid(shape, spacing, centre, radii):
    """Inside (uint8) of an ellipsoid in physical millimetres (voxel centres, origin 0)."""
    z, y, x = numpy.meshgrid(*(numpy.arange(n) * s for n, s in zip(shape, spacing[::-1])), indexing="ij")
    return (((x - centre[0]) / radii[0]) ** 2 + ((y - centre[1]) / radii[1]) ** 2
            + ((z - centre[2]) / radii[2]) ** 2 <= 1.0).astype(numpy.uint8)


def _image(inside, noise, rng):
    return (20.0 + 80.0 * inside + rng.normal(0.0, noise, inside.shape)).astype(numpy.float32)


def _save_volume(array, spacing, path):
    scene = meshseg.Scene()
    scene.add_volume_from_array(array, spacing=spacing).save(path)


def _recorded_correction(volume_path, mesh_path, centre, radii, spacing):
    """A drag that pulls the start sphere's cut towards the ellipsoid's boundary along x, recorded."""
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(volume_path)
    mesh = scene.add_mesh_from_file(mesh_path)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    index = int(round(centre[2] / spacing[2]))
    cut = max(logic.slice_cut(2, index), key=len)
    press = cut[numpy.argmax(cut[:, 0])]
    release = (centre[0] + radii[0], press[1], press[2])
    logic.start_recording()
    logic.deform(2, index, tuple(press), release, kernel_size=max(radii) * 0.8, method="normals")
    return logic.stop_recording()


def make_cohort(folder, studies=12, sequences=4, items=3, subdivisions=3, seed=7, item_tasks=2, size_mm=56.0,
                four_d_files=None):
    """Write `studies` phantom studies and folder/manifest.json; returns the manifest's path. The 3D
    studies start from a sphere and replay a correction recorded on it; the last `sequences` are time
    series of `items` points that start from the first point's labelmap (a segmentation, as a user's of
    the end-diastolic frame) and track it to the others; every other one (or, four_d_files True / False,
    every one / none) is one 4D file, the others lists of 3D files."""
    rng = numpy.random.default_rng(seed)
    os.makedirs(folder, exist_ok=True)
    entries = []
    for number in range(studies):
        study_id = f"study{number:02d}"
        spacing = SPACINGS[number % len(SPACINGS)]
        shape = tuple(int(round(size_mm / s)) for s in spacing[::-1])  # (nz, ny, nx)
        extent = [n * s for n, s in zip(shape[::-1], spacing)]
        radii = [rng.uniform(9.0, 15.0) for _ in range(3)]
        centre = [e / 2 + rng.uniform(-4.0, 4.0) for e in extent]
        noise = rng.uniform(2.0, 12.0)
        start = os.path.join(folder, f"{study_id}_start.vtk")
        scene = meshseg.Scene()
        scene.add_icosphere(center=centre, radius=min(radii) * 0.9, subdivisions=subdivisions).save(start)
        sequence = number >= studies - sequences
        if not sequence:
            inside = _ellipsoid(shape, spacing, centre, radii)
            volume = os.path.join(folder, f"{study_id}.nrrd")
            reference = os.path.join(folder, f"{study_id}_reference.nrrd")
            _save_volume(_image(inside, noise, rng), spacing, volume)
            _save_volume(inside, spacing, reference)
            operations = os.path.join(folder, f"{study_id}_correction.json")
            with open(operations, "w", encoding="utf-8") as file:
                json.dump(_recorded_correction(volume, start, centre, radii, spacing), file)
            entries.append({"id": study_id, "volume": os.path.basename(volume), "mesh": os.path.basename(start),
                            "reference": os.path.basename(reference),
                            "steps": [{"step": "detect_edges"},
                                      {"step": "replay", "operations": os.path.basename(operations)},
                                      {"step": "export"}, {"step": "compare"}]})
            continue
        volumes, references = [], []
        one_file = number % 2 == 1 if four_d_files is None else four_d_files
        images = meshseg.Scene()
        for t in range(items):
            phase = 0.5 - 0.5 * math.cos(2 * math.pi * t / max(items, 2))  # contracts and relaxes
            inside = _ellipsoid(shape, spacing, [c + 1.5 * phase for c in centre],
                                [r * (1 - 0.15 * phase) for r in radii])
            volumes.append(os.path.join(folder, f"{study_id}_t{t:02d}.nrrd"))
            references.append(os.path.join(folder, f"{study_id}_t{t:02d}_reference.nrrd"))
            images.add_volume_from_array(_image(inside, noise, rng), spacing=spacing).save(volumes[-1])
            _save_volume(inside, spacing, references[-1])
        sequence = [os.path.basename(v) for v in volumes]
        if one_file:
            sequence = f"{study_id}_4d.nrrd"
            images.add_volume_sequence_from_files(volumes).save(os.path.join(folder, sequence))
            for path in volumes:
                os.remove(path)
        entry = {"id": study_id, "sequence": sequence, "segmentation": os.path.basename(references[0]),
                 "reference": [os.path.basename(r) for r in references],
                 "steps": [{"step": "track", "iterations": 20}, {"step": "export", "formats": ["mesh", "labelmap"]},
                           {"step": "compare"}]}
        if number >= studies - item_tasks:
            entry["tasks"] = "items"
        entries.append(entry)
    path = os.path.join(folder, "manifest.json")
    with open(path, "w", encoding="utf-8") as file:
        json.dump({"version": 1, "description": "generated phantom cohort", "studies": entries}, file, indent=1)
    return path


def make_tracking_cohort(folder, studies=24, items=10, subdivisions=5, seed=11):
    """The benchmark's cohort: Track Mesh of a 20480-triangle mesh (subdivisions 5) to every time point of
    `studies` time series of `items` points; each study exports its meshes."""
    path = make_cohort(folder, studies=studies, sequences=studies, items=items, subdivisions=subdivisions, seed=seed,
                       item_tasks=0, four_d_files=True)  # 4D files: `meshseg track` (the baseline) reads those
    with open(path, encoding="utf-8") as file:
        manifest = json.load(file)
    for study in manifest["studies"]:
        study.pop("reference")
        study.pop("segmentation")
        study["mesh"] = f"{study['id']}_start.vtk"  # an icosphere of 20 * 4^subdivisions triangles
        study["steps"] = [{"step": "track"}, {"step": "export", "formats": ["mesh"]}]
    with open(path, "w", encoding="utf-8") as file:
        json.dump(manifest, file, indent=1)
    return path


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--tracking", action="store_true", help="the benchmark's Track Mesh cohort")
    parser.add_argument("--studies", type=int, default=12)
    parser.add_argument("--items", type=int, default=None)
    args = parser.parse_args()
    if args.tracking:
        print(make_tracking_cohort(args.folder, studies=args.studies, items=args.items or 10))
    else:
        print(make_cohort(args.folder, studies=args.studies, items=args.items or 3))
