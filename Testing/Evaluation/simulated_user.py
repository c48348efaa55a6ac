#!/usr/bin/env python3
"""A simulated user segmenting real MRI structures through the Python API only.

It starts as the thesis' users did (sec. 6.1.2): a sphere at the centre of the structure, scaled
to fit it. At each step it cuts the mesh with every slice of the three axes that crosses it, takes
the cut point that fits worst (the largest distance to the true boundary in its slice) among those
where the slice crosses the surface steeply, and drags it along the outline's normal in that slice
to the true boundary, with a kernel that suits the drag (twice its length, 1.5 to 6 mm, and not
more than about the mesh's half size; a farther boundary is approached by drags of half a kernel).
A slice where the guard stopped a drag is left alone for the next ten drags. The truth is the
expert label of the fixture in Testing/Data/real; distances come from its signed distance field
(scipy), Dice from the mesh's labelmap (meshseg.labelmap.from_mesh, VTK's rasteriser) against the
label, both measured outside the code under test.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/simulated_user.py OUT_DIR

writes OUT_DIR/evaluation.json, evaluation.md (the table) and dice_over_drags.png.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

import meshseg

FIXTURE = Path(__file__).resolve().parents[1] / "Data" / "real"
DRAGS = 40
# Where the start sphere is put, relative to the structure's centre (mm): a person does not place
# it to the voxel, and one run of a drag sequence is chaotic (a drag that the guard stops sends the
# user elsewhere), so each configuration is run from these three starts and averaged.
STARTS = ((0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.0, 0.5))


def structure_names(large=False, voxel_mm=0.5):
    """The fixture's structures (structures.json) on one grid (0.5 or 1.0 mm), in its order: the five
    small ones (0.5 to 0.9 cm^3; at 0.5 mm those of the drag and the correction evaluations), or
    with large=True the atlas' largest labels (2 to 4.3 cm^3)."""
    index = json.loads((FIXTURE / "structures.json").read_text())
    return [n for n, e in index.items() if (e["shape"] == "large") == large and e["voxel_mm"] == voxel_mm]


def write_runs_json(runs, path):
    """The runs as JSON, without their meshes."""
    keys = [k for k in runs[0] if k not in ("vertices", "faces_array")]
    Path(path).write_text(json.dumps([{k: r[k] for k in keys} for r in runs], indent=1))


class Truth:
    """The expert label, and per slice its signed distance (mm, negative inside) in the slice plane,
    which is what the user sees and drags to."""

    def __init__(self, label_volume):
        self.volume = label_volume
        self.inside = label_volume.array == 1  # (z, y, x)
        self.spacing = np.array(label_volume.spacing)  # (x, y, z)
        inside_distance = ndimage.distance_transform_edt(self.inside, sampling=self.spacing[::-1])
        # The start: the interior voxel nearest to the centroid (a user drags the sphere to the
        # centre of the shape, sec. 6.1.2), where at least half the inscribed radius is inside.
        voxels = np.argwhere(inside_distance >= 0.5 * inside_distance.max())
        centroid = np.argwhere(self.inside).mean(axis=0)
        self.centre_index = tuple(voxels[np.argmin(np.sum(((voxels - centroid) * self.spacing[::-1]) ** 2, axis=1))])
        self.inscribed = inside_distance.max()
        self.slices = {}

    def _plane(self, axis, index):
        """(signed distance, in-plane index axes) of slice `index` along `axis`."""
        key = (axis, index)
        if key not in self.slices:
            zyx_axis = 2 - axis
            mask = np.take(self.inside, index, axis=zyx_axis)
            plane_axes = [a for a in (2, 1, 0) if a != axis]  # index axes of the 2D array's rows, columns
            sampling = self.spacing[plane_axes]
            if not mask.any():
                self.slices[key] = None
            else:
                half = 0.5 * sampling.min()
                sd = np.where(mask, -(ndimage.distance_transform_edt(mask, sampling=sampling) - half),
                              ndimage.distance_transform_edt(~mask, sampling=sampling) - half)
                self.slices[key] = (sd, plane_axes)
        return self.slices[key]

    def distance(self, axis, index, points):
        """The signed distance in the slice of each point (None when the structure is not in it)."""
        plane = self._plane(axis, index)
        if plane is None:
            return None
        sd, plane_axes = plane
        ijk = np.array([self.volume.physical_to_index(tuple(p)) for p in points])
        return ndimage.map_coordinates(sd, ijk[:, plane_axes].T, order=1, mode="nearest")

    def signed_distance(self, axis, index, point):
        sd, plane_axes = self._plane(axis, index)
        ijk = np.array(self.volume.physical_to_index(tuple(point)))
        return float(ndimage.map_coordinates(sd, ijk[plane_axes][:, None], order=1, mode="nearest")[0])

    def boundary_along(self, axis, index, point, direction, reach=15.0, step=0.1):
        """Where the ray from `point` along `direction` (a unit vector in the slice) first crosses
        the true boundary of the slice, or None within `reach` mm."""
        before = self.signed_distance(axis, index, point)
        for t in np.arange(step, reach, step):
            after = self.signed_distance(axis, index, point + t * direction)
            if (after > 0) != (before > 0):
                return point + (t - step * after / (after - before)) * direction
            before = after
        return None

    def best_sphere_radius(self):
        """The radius of the sphere at the deepest interior point that fits the label best (Dice),
        as a user scales the start sphere to the structure (sec. 6.1.2)."""
        grids = np.meshgrid(*[np.arange(n) for n in self.inside.shape], indexing="ij")
        r2 = sum(((g - c) * s) ** 2 for g, c, s in zip(grids, self.centre_index, self.spacing[::-1]))
        radii = np.sqrt(r2[self.inside])
        candidates = np.linspace(0.5 * self.inscribed, 4.0 * self.inscribed, 80)
        total = self.inside.sum()
        dice = [2.0 * (radii <= r).sum() / (total + (r2 <= r * r).sum()) for r in candidates]
        return float(candidates[int(np.argmax(dice))])


def mesh_box_slices(volume, mesh, axis):
    ijk = np.array([volume.physical_to_index(tuple(v)) for v in mesh.vertices[::7]])
    lo = max(int(np.floor(ijk[:, axis].min())), 0)
    hi = min(int(np.ceil(ijk[:, axis].max())), volume.shape[2 - axis] - 1)
    return range(lo, hi + 1)


def vertex_normals(mesh):
    v, f = mesh.vertices, mesh.faces
    face_normals = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    normals = np.zeros_like(v)
    for corner in range(3):
        np.add.at(normals, f[:, corner], face_normals)
    return normals / np.maximum(np.linalg.norm(normals, axis=1), 1e-12)[:, None]


def worst_point(logic, volume, mesh, truth, taboo, steepness=0.7):
    """The cut point farthest from the true boundary in its slice, among those where the slice
    crosses the surface steeply (the in-plane part of the surface normal at least `steepness`: a
    person corrects an outline where the slice cuts through the surface, not where it grazes it),
    and where a person would drag it: along the outline's normal in the slice, outwards when it
    lies inside the structure and inwards when outside, to where that line meets the boundary.
    Returns (error, axis, index, press, release) or None."""
    tree = cKDTree(mesh.vertices)
    normals = vertex_normals(mesh)
    origin = np.array(volume.index_to_physical((0.0, 0.0, 0.0)))
    best = None
    for axis in range(3):
        slice_normal = np.array(volume.index_to_physical(tuple(float(a == axis) for a in range(3)))) - origin
        slice_normal /= np.linalg.norm(slice_normal)
        for index in mesh_box_slices(volume, mesh, axis):
            if (axis, index) in taboo:
                continue
            for polyline in logic.slice_cut(axis, index):
                if len(polyline) < 3:
                    continue
                errors = truth.distance(axis, index, polyline)
                if errors is None:
                    break  # the structure is not in this slice: nothing to drag to
                n = normals[tree.query(polyline)[1]]
                in_plane = n - np.outer(n @ slice_normal, slice_normal)
                steep = np.linalg.norm(in_plane, axis=1) >= steepness
                for i in np.argsort(-np.abs(errors)):
                    if best is not None and abs(errors[i]) <= best[0]:
                        break
                    if not steep[i]:
                        continue
                    outward = in_plane[i] / np.linalg.norm(in_plane[i])
                    release = truth.boundary_along(axis, index, polyline[i],
                                                   outward if errors[i] < 0 else -outward)
                    if release is not None:
                        best = (abs(errors[i]), axis, index, polyline[i], release)
                        break
    return best


def drag(logic, volume, mesh, truth, drags, method, sticky, keep_resolution=False, target_dice=None):
    """Up to `drags` drags of the worst-fitting point to the true boundary (stopping once the Dice
    reaches `target_dice`). Returns (Dice after each drag, the first being the start's; drags the
    guard scaled back)."""
    truth_mask = truth.inside.astype(np.uint8)
    dice = [meshseg.metrics.dice(meshseg.labelmap.from_mesh(mesh, volume), truth_mask)]
    recent, blocked = [], {}  # blocked: (axis, index) -> the drag after which it may be tried again
    prevented = 0
    for step in range(drags):
        if target_dice is not None and dice[-1] >= target_dice:
            break
        taboo = set(recent[-2:]) | {key for key, until in blocked.items() if step < until}
        found = worst_point(logic, volume, mesh, truth, taboo)
        if found is None:
            break
        error, axis, index, press, release = found
        length = float(np.linalg.norm(release - press))
        # A kernel that suits the drag, but not larger than the mesh's half size (a user does not
        # pull the whole mesh by one point).
        half_size = 0.25 * float(np.sum(np.ptp(mesh.vertices, axis=0))) / 1.5
        kernel = float(np.clip(2.0 * length, 1.5, max(1.5, min(6.0, half_size))))
        if length > 0.5 * kernel:  # far away: drag part of the way, as a person does with a fixed kernel
            release = press + (release - press) * (0.5 * kernel / length)
        try:
            result = logic.deform(axis, index, press=tuple(press), release=tuple(release), kernel_size=kernel,
                                  method=method, sticky_edges=sticky, keep_resolution=keep_resolution)
            if result["self_intersections_prevented"]:
                prevented += 1
                # The mesh did not follow all the way: a person leaves that slice for a while.
                blocked[(axis, index)] = step + 10
        except ValueError:
            pass  # e.g. the cut point is no longer within reach of the press
        # A slice just edited is not picked again for the next two drags (a user moves on).
        recent.append((axis, index))
        dice.append(meshseg.metrics.dice(meshseg.labelmap.from_mesh(mesh, volume), truth_mask))
    return dice, prevented


def segment(name, method, sticky, drags=DRAGS, guard=True, keep_resolution=False, keep_mesh=False,
            offset=STARTS[0]):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    label = scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd"))
    truth = Truth(label)
    z, y, x = truth.centre_index
    centre = np.array(volume.index_to_physical((float(x), float(y), float(z)))) + np.array(offset)
    mesh = scene.add_icosphere(center=tuple(centre), radius=truth.best_sphere_radius(), subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    logic.self_intersection_guard = guard
    start = time.time()
    dice, prevented = drag(logic, volume, mesh, truth, drags, method, sticky, keep_resolution)
    check = mesh.check()
    result = {
        "structure": name, "method": method, "sticky_edges": sticky, "guard": guard, "start": list(offset),
        "keep_resolution": keep_resolution,
        "dice": dice, "final_dice": dice[-1],
        "self_intersections": meshseg.metrics.self_intersections(mesh),
        "closed": check["closed"], "manifold": check["manifold"],
        "faces": mesh.n_faces, "guard_interventions": prevented,
        "undo_steps": len(logic.history()), "seconds": time.time() - start,
    }
    if keep_mesh:
        result["vertices"], result["faces_array"] = mesh.vertices, mesh.faces
    return result


def evaluate(structures=None, methods=("simple", "normals"), sticky=(False, True), drags=DRAGS, keep_meshes=False,
             starts=STARTS):
    names = structures or structure_names()
    return [segment(n, m, s, drags, keep_mesh=keep_meshes, offset=offset)
            for n in names for m in methods for s in sticky for offset in starts]


def summarise(runs):
    """{(structure, method, sticky): dict(mean, low, high, guard, ...)} over the starts."""
    groups = {}
    for r in runs:
        groups.setdefault((r["structure"], r["method"], r["sticky_edges"]), []).append(r)
    summary = {}
    for key, group in groups.items():
        finals = [r["final_dice"] for r in group]
        summary[key] = {
            "start": float(np.mean([r["dice"][0] for r in group])), "mean": float(np.mean(finals)),
            "low": min(finals), "high": max(finals), "runs": len(group),
            "guard": float(np.mean([r["guard_interventions"] for r in group])),
            "self_intersections": max(r["self_intersections"] for r in group),
            "faces": max(r["faces"] for r in group), "seconds": float(np.mean([r["seconds"] for r in group])),
            "curve": np.mean([r["dice"] for r in group], axis=0).tolist(),
        }
    return summary


def write_report(runs, out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    write_runs_json(runs, out / "evaluation.json")
    index = json.loads((FIXTURE / "structures.json").read_text())
    summary = summarise(runs)
    lines = ["| structure | shape | method | Sticky Edges | Dice start | Dice end (mean of starts) | range | "
             "self-intersections | guard steps (mean) | faces | s per run |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for (name, method, sticky), v in summary.items():
        lines.append(f"| {name} | {index[name]['shape']} | {method} | {'on' if sticky else 'off'} | {v['start']:.3f} | "
                     f"{v['mean']:.3f} | {v['low']:.3f} to {v['high']:.3f} | {v['self_intersections']} | "
                     f"{v['guard']:.1f} | {v['faces']} | {v['seconds']:.1f} |")
    lines += ["", "| method | Sticky Edges | mean final Dice |", "|---|---|---|"]
    for method in sorted({k[1] for k in summary}):
        for sticky in (False, True):
            values = [v["mean"] for k, v in summary.items() if k[1] == method and k[2] == sticky]
            if values:
                lines.append(f"| {method} | {'on' if sticky else 'off'} | {np.mean(values):.3f} |")
    lines += ["", "| structure | method | Sticky on - off | normals - simple (same Sticky) |", "|---|---|---|---|"]
    for (name, method, sticky), v in summary.items():
        if not sticky and (name, method, True) in summary:
            other = "simple" if method == "normals" else "normals"
            gap = v["mean"] - summary[(name, other, False)]["mean"] if method == "normals" else float("nan")
            lines.append(f"| {name} | {method} | {summary[(name, method, True)]['mean'] - v['mean']:+.3f} | "
                         f"{'' if method == 'simple' else f'{gap:+.3f}'} |")
    (out / "evaluation.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = sorted({k[0] for k in summary}, key=lambda n: list(index).index(n))
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.2), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, names):
        for (structure, method, sticky), v in summary.items():
            if structure != name:
                continue
            style = "-" if sticky else "--"
            colour = "tab:blue" if method == "simple" else "tab:orange"
            ax.plot(v["curve"], style, color=colour, label=f"{method}, Sticky {'on' if sticky else 'off'}")
        ax.set_title(f"{name} ({index[name]['shape']})", fontsize=8)
        ax.set_xlabel("drags")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(f"Dice (mean of {len(STARTS)} starts)")
    axes[-1].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "dice_over_drags.png", dpi=110)


if __name__ == "__main__":
    runs = evaluate()
    write_report(runs, sys.argv[1] if len(sys.argv) > 1 else "evaluation-output")
    print((Path(sys.argv[1] if len(sys.argv) > 1 else "evaluation-output") / "evaluation.md").read_text())
