#!/usr/bin/env python3
"""Vertex correspondences between items' meshes (thesis sec. 7.2, issue 11's "beyond the thesis"),
measured against the replayed propagation before building them into the logic.

The 4D workflow where each item has a mesh of its own: the simulated user segments item 0 with
FIRST drags; Track Mesh carries that mesh to every item; the user then corrects item 0 with SECOND
recorded drags. The correction is carried to every other item by
  - copy:        item 0's corrected mesh (Set Mesh),
  - replay:      the recorded drags propagated unweighted (each on the item's own cut and edges),
  - nearest, w:  each item vertex takes the displacement of item 0's vertex that minimises
                 |p - q|^2 + w^2 (H_p - H_q)^2 among its 16 nearest (H: mean curvature, 1/mm;
                 w in mm^2): "closeness by position and curvature",
  - closest point: the displacement interpolated (barycentric) at the vertex' closest point on
                 item 0's mesh before the correction,
  - by index:    the displacement of the vertex with the same number (the meshes share their
                 connectivity after Track Mesh: the ideal correspondence),
  - tracked again: Track Mesh of item 0's corrected mesh (the reference),
and measured against each item's truth (Dice, mean vertex distance to the boundary, pairs of
self-intersecting triangles). CTest runs it (evaluation_correspondences, label `evaluation`,
test_correspondence_evaluation.py); docs/evaluation.md ("Vertex correspondences") quotes a run.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/correspondence_experiment.py OUT_DIR DEMO_DATA
"""
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

import meshseg
from propagation_user import phantom_case, surface_distance, warped_real_case
from simulated_user import Truth, drag

FIRST, SECOND = 20, 20
CURVATURE_WEIGHTS = (0.0, 1.0, 3.0)


def vertex_faces(faces, n):
    around = [[] for _ in range(n)]
    for f, triangle in enumerate(faces):
        for v in triangle:
            around[v].append(f)
    return around


def mean_curvature(vertices, faces):
    """Signed mean curvature (positive where convex) from the cotangent Laplacian over a third of
    the area of the vertex' triangles."""
    n = len(vertices)
    laplacian, area, normals = np.zeros((n, 3)), np.zeros(n), np.zeros((n, 3))
    for k in range(3):
        i, j, opposite = faces[:, k], faces[:, (k + 1) % 3], faces[:, (k + 2) % 3]
        u, w = vertices[i] - vertices[opposite], vertices[j] - vertices[opposite]
        cot = np.einsum("ij,ij->i", u, w) / np.maximum(np.linalg.norm(np.cross(u, w), axis=1), 1e-12)
        edge = 0.5 * cot[:, None] * (vertices[j] - vertices[i])
        np.add.at(laplacian, i, edge)
        np.add.at(laplacian, j, -edge)
    face_normals = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
    for k in range(3):
        np.add.at(area, faces[:, k], 0.5 * np.linalg.norm(face_normals, axis=1) / 3)
        np.add.at(normals, faces[:, k], face_normals)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    return -np.einsum("ij,ij->i", laplacian / (2 * area[:, None]), normals)


def nearest_by_position_and_curvature(target, target_faces, source, source_faces, weight, k=16):
    h_target, h_source = mean_curvature(target, target_faces), mean_curvature(source, source_faces)
    distance, candidates = cKDTree(source).query(target, k=k)
    cost = distance ** 2 + weight ** 2 * (h_source[candidates] - h_target[:, None]) ** 2
    return candidates[np.arange(len(target)), np.argmin(cost, axis=1)]


def closest_on_triangles(p, a, b, c):
    """Barycentric coordinates of the points of triangles (a, b, c) nearest to p, and the distances
    (Ericson, Real-Time Collision Detection, 5.1.5), one row per query."""
    ab, ac = b - a, c - a
    dot = lambda x, y: np.einsum("ij,ij->i", x, y)
    d1, d2 = dot(ab, p - a), dot(ac, p - a)
    d3, d4 = dot(ab, p - b), dot(ac, p - b)
    d5, d6 = dot(ab, p - c), dot(ac, p - c)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    total = va + vb + vc
    total = np.where(total == 0, 1e-30, total)
    bary = np.stack([1 - (vb + vc) / total, vb / total, vc / total], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        regions = [  # later regions win: vertices last, as Ericson tests them first
            ((vb <= 0) & (d2 >= 0) & (d6 <= 0), lambda: (d2 / (d2 - d6), 2, 0)),
            ((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0), lambda: ((d4 - d3) / ((d4 - d3) + (d5 - d6)), 2, 1)),
            ((vc <= 0) & (d1 >= 0) & (d3 <= 0), lambda: (d1 / (d1 - d3), 1, 0)),
        ]
        for mask, edge in regions:
            t, towards, away = edge()
            row = np.zeros((len(p), 3))
            row[:, towards], row[:, away] = t, 1 - t
            bary[mask] = row[mask]
    for mask, corner in (((d6 >= 0) & (d5 <= d6), 2), ((d3 >= 0) & (d4 <= d3), 1), ((d1 <= 0) & (d2 <= 0), 0)):
        bary[mask] = np.eye(3)[corner]
    nearest = bary[:, :1] * a + bary[:, 1:2] * b + bary[:, 2:] * c
    return bary, np.linalg.norm(nearest - p, axis=1)


def closest_point_transfer(target, source, source_faces, displacement, k=8):
    """The displacement interpolated at each target vertex' closest point on the source surface
    (candidates: the faces around its k nearest source vertices)."""
    _, near = cKDTree(source).query(target, k=k)
    around = vertex_faces(source_faces, len(source))
    candidates = [sorted({f for v in row for f in around[v]}) for row in near]
    result, best = np.zeros_like(target), np.full(len(target), np.inf)
    for j in range(max(len(c) for c in candidates)):
        rows = np.array([i for i, c in enumerate(candidates) if j < len(c)])
        triangles = source_faces[np.array([candidates[i][j] for i in rows])]
        bary, distance = closest_on_triangles(target[rows], *(source[triangles[:, c]] for c in range(3)))
        better = distance < best[rows]
        best[rows[better]] = distance[better]
        result[rows[better]] = np.einsum("ij,ijk->ik", bary[better], displacement[triangles[better]])
    return result


def run_case(case, images, labels):
    scene = meshseg.Scene()
    sequence = scene.add_volume_sequence_from_files(images, kind="time")
    truths = [Truth(scene.add_volume_from_file(p)) for p in labels]
    z, y, x = truths[0].centre_index
    centre = sequence[0].index_to_physical((float(x), float(y), float(z)))
    mesh = scene.add_icosphere(center=tuple(centre), radius=truths[0].best_sphere_radius(), subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, sequence, 0)
    items = list(range(1, len(sequence)))
    drag(logic, sequence[0], mesh, truths[0], FIRST, "simple", True)
    logic.track_mesh(items)
    tracked = {i: logic.mesh_of(i).vertices.copy() for i in items}
    before, faces = mesh.vertices.copy(), mesh.faces.copy()
    logic.start_recording()
    dice0, _ = drag(logic, sequence[0], mesh, truths[0], SECOND, "simple", True)
    ops = logic.stop_recording()
    correction = mesh.vertices - before

    rows = {}

    def measure(mode, started):
        seconds = time.time() - started
        rows[mode] = {"seconds": seconds, "items": [
            (meshseg.metrics.dice(meshseg.labelmap.from_mesh(logic.mesh_of(i), sequence[i]), truths[i].inside.astype(np.uint8)),
             surface_distance(logic.mesh_of(i), truths[i]), meshseg.metrics.self_intersections(logic.mesh_of(i)))
            for i in items]}
        for i in items:
            logic.mesh_of(i).set_vertices(tracked[i])

    def carry(mode, displacement_of):
        started = time.time()
        for i in items:
            logic.mesh_of(i).set_vertices(tracked[i] + displacement_of(i))
        measure(mode, started)

    measure("tracked, not corrected", time.time())
    logic.set_active(mesh, sequence, 0)
    started = time.time()
    logic.set_mesh_to(items)
    measure("copy", started)
    started = time.time()
    logic.propagate(ops, weighted=False)
    measure("replay", started)
    for w in CURVATURE_WEIGHTS:
        carry(f"nearest vertex, w = {w:g}", lambda i: correction[nearest_by_position_and_curvature(
            tracked[i], logic.mesh_of(i).faces, before, faces, w)])
    carry("closest point", lambda i: closest_point_transfer(tracked[i], before, faces, correction))
    carry("by index", lambda i: correction)
    started = time.time()
    logic.track_mesh(items)
    measure("tracked again", started)
    return {"case": case, "item0_start": dice0[0], "item0_end": dice0[-1], "rows": rows}


def cases(folder, demo):
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    yield "real MRI inia19_98, warped over 10 frames", *warped_real_case(folder)
    yield "beating ventricle phantom, first 10 time points", *phantom_case(folder, Path(demo), "lv_cine", 1, items=10)


def report(results, out):
    lines = []
    for r in results:
        copy = [d for d, _, _ in r["rows"]["copy"]["items"]]
        lines += [f"**{r['case']}**: item 0 at Dice {r['item0_start']:.3f} after {FIRST} drags, {r['item0_end']:.3f} "
                  f"after the {SECOND} recorded corrections; {len(copy)} other items.", "",
                  "| carried by | mean Dice | lowest Dice | items above the copy | mean distance (mm) | "
                  "self-intersecting pairs (all items) | seconds |",
                  "|---|---|---|---|---|---|---|"]
        for mode, row in r["rows"].items():
            dice = [d for d, _, _ in row["items"]]
            lines.append(f"| {mode} | {np.mean(dice):.4f} | {np.min(dice):.4f} | "
                         f"{sum(d > c for d, c in zip(dice, copy))} | "
                         f"{np.mean([s for _, s, _ in row['items']]):.3f} | {sum(n for _, _, n in row['items'])} | "
                         f"{row['seconds']:.2f} |")
        lines.append("")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "correspondences.md").write_text("\n".join(lines))


if __name__ == "__main__":
    out = Path(sys.argv[1])
    results = [run_case(*case) for case in cases(out / "correspondence-data", sys.argv[2])]
    report(results, out)
    print((out / "correspondences.md").read_text())
