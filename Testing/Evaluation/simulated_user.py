#!/usr/bin/env python3
"""A simulated user segmenting real MRI structures through the Python API only.

At each step it cuts the mesh with every slice of the three axes that crosses it, finds the cut
point that fits worst (the largest distance to the true boundary), and drags it, in that slice, to
the true boundary, with a kernel that suits the drag (twice its length, 1.5 to 6 mm, and not more
than about the mesh's radius; a target farther than the kernel is approached by a drag of the
kernel's length). The truth is
the expert label of the fixture in Testing/Data/real; distances come from its signed distance
field (scipy), Dice from the mesh's labelmap (meshseg.labelmap.from_mesh, VTK's rasteriser)
against the label, both measured outside the code under test.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/simulated_user.py OUT_DIR

writes OUT_DIR/evaluation.json, evaluation.md (the table) and dice_over_drags.png.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

import meshseg

FIXTURE = Path(__file__).resolve().parents[1] / "Data" / "real"
DRAGS = 40


class Truth:
    """The expert label, and per slice its signed distance (mm, negative inside) in the slice plane,
    which is what the user sees and drags to."""

    def __init__(self, label_volume):
        self.volume = label_volume
        self.inside = label_volume.array == 1  # (z, y, x)
        self.spacing = np.array(label_volume.spacing)  # (x, y, z)
        inside_distance = ndimage.distance_transform_edt(self.inside, sampling=self.spacing[::-1])
        self.centre_index = np.unravel_index(np.argmax(inside_distance), self.inside.shape)  # (z, y, x)
        self.inscribed = inside_distance.max()
        self.slices = {}

    def _plane(self, axis, index):
        """(signed distance, gradient (2, ...), in-plane index axes) of slice `index` along `axis`."""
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
                self.slices[key] = (sd, np.gradient(sd, *sampling), plane_axes)
        return self.slices[key]

    def distance(self, axis, index, points):
        """|signed distance| in the slice of each point (None when the structure is not in it)."""
        plane = self._plane(axis, index)
        if plane is None:
            return None
        sd, _, plane_axes = plane
        ijk = np.array([self.volume.physical_to_index(tuple(p)) for p in points])
        return ndimage.map_coordinates(sd, ijk[:, plane_axes].T, order=1, mode="nearest")

    def boundary_point(self, axis, index, point):
        """The true boundary nearest to `point` in its slice (Newton steps on the 2D distance)."""
        sd, gradient, plane_axes = self._plane(axis, index)
        ijk = np.array(self.volume.physical_to_index(tuple(point)))
        for _ in range(4):
            at = ijk[plane_axes][:, None]
            d = ndimage.map_coordinates(sd, at, order=1, mode="nearest")[0]
            g = np.array([ndimage.map_coordinates(c, at, order=1, mode="nearest")[0] for c in gradient])
            norm2 = g @ g
            if norm2 < 1e-12 or abs(d) < 1e-3:
                break
            ijk[plane_axes] -= d * g / norm2 / self.spacing[plane_axes]  # mm to index steps
        return np.array(self.volume.index_to_physical(tuple(ijk)))


def mesh_box_slices(volume, mesh, axis):
    ijk = np.array([volume.physical_to_index(tuple(v)) for v in mesh.vertices[::7]])
    lo = max(int(np.floor(ijk[:, axis].min())), 0)
    hi = min(int(np.ceil(ijk[:, axis].max())), volume.shape[2 - axis] - 1)
    return range(lo, hi + 1)


def worst_point(logic, volume, mesh, truth, taboo):
    best = None
    for axis in range(3):
        for index in mesh_box_slices(volume, mesh, axis):
            if (axis, index) in taboo:
                continue
            for polyline in logic.slice_cut(axis, index):
                if len(polyline) < 3:
                    continue
                errors = truth.distance(axis, index, polyline)
                if errors is None:
                    break  # the structure is not in this slice: nothing to drag to
                errors = np.abs(errors)
                i = int(np.argmax(errors))
                if best is None or errors[i] > best[0]:
                    best = (errors[i], axis, index, polyline[i])
    return best


def segment(name, method, sticky, drags=DRAGS, guard=True, keep_resolution=False, keep_mesh=False):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
    label = scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd"))
    truth = Truth(label)
    z, y, x = truth.centre_index
    centre = volume.index_to_physical((float(x), float(y), float(z)))
    mesh = scene.add_icosphere(center=centre, radius=0.8 * truth.inscribed, subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    logic.self_intersection_guard = guard
    truth_mask = truth.inside.astype(np.uint8)
    dice = [meshseg.metrics.dice(meshseg.labelmap.from_mesh(mesh, volume), truth_mask)]
    taboo, recent = set(), []
    prevented = 0
    start = time.time()
    for _ in range(drags):
        found = worst_point(logic, volume, mesh, truth, taboo)
        if found is None:
            break
        error, axis, index, press = found
        release = truth.boundary_point(axis, index, press)
        length = float(np.linalg.norm(release - press))
        # A kernel that suits the drag, but not larger than the mesh's half size (a user does not
        # pull the whole mesh by one point).
        half_size = 0.25 * float(np.sum(np.ptp(mesh.vertices, axis=0))) / 1.5
        kernel = float(np.clip(2.0 * length, 1.5, max(1.5, min(6.0, half_size))))
        if length > kernel:  # far away: drag part of the way, as a person does with a fixed kernel
            release = press + (release - press) * (kernel / length)
        try:
            result = logic.deform(axis, index, press=tuple(press), release=tuple(release), kernel_size=kernel,
                                  method=method, sticky_edges=sticky, keep_resolution=keep_resolution)
            prevented += bool(result["self_intersections_prevented"])
        except ValueError:
            pass  # e.g. the cut point is no longer within reach of the press
        # A slice just edited is not picked again for the next two drags (a user moves on).
        recent.append((axis, index))
        taboo = set(recent[-2:])
        dice.append(meshseg.metrics.dice(meshseg.labelmap.from_mesh(mesh, volume), truth_mask))
    check = mesh.check()
    result = {
        "structure": name, "method": method, "sticky_edges": sticky, "guard": guard,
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


def evaluate(structures=None, methods=("simple", "normals"), sticky=(False, True), drags=DRAGS, keep_meshes=False):
    index = json.loads((FIXTURE / "structures.json").read_text())
    names = structures or list(index)
    return [segment(n, m, s, drags, keep_mesh=keep_meshes) for n in names for m in methods for s in sticky]


def write_report(runs, out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    keys = [k for k in runs[0] if k not in ("vertices", "faces_array")]
    (out / "evaluation.json").write_text(json.dumps([{k: r[k] for k in keys} for r in runs], indent=1))
    index = json.loads((FIXTURE / "structures.json").read_text())
    lines = ["| structure | shape | method | Sticky Edges | Dice start | Dice end | self-intersections | "
             "guard steps | faces | s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        lines.append(f"| {r['structure']} | {index[r['structure']]['shape']} | {r['method']} | "
                     f"{'on' if r['sticky_edges'] else 'off'} | {r['dice'][0]:.3f} | {r['final_dice']:.3f} | "
                     f"{r['self_intersections']} | {r['guard_interventions']} | {r['faces']} | {r['seconds']:.1f} |")
    means = {}
    for r in runs:
        means.setdefault((r["method"], r["sticky_edges"]), []).append(r["final_dice"])
    lines.append("")
    lines.append("| method | Sticky Edges | mean final Dice |")
    lines.append("|---|---|---|")
    for (method, sticky), values in sorted(means.items()):
        lines.append(f"| {method} | {'on' if sticky else 'off'} | {np.mean(values):.3f} |")
    (out / "evaluation.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = sorted({r["structure"] for r in runs}, key=lambda n: list(index).index(n))
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.2), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, names):
        for r in runs:
            if r["structure"] != name:
                continue
            style = "-" if r["sticky_edges"] else "--"
            colour = "tab:blue" if r["method"] == "simple" else "tab:orange"
            ax.plot(r["dice"], style, color=colour,
                    label=f"{r['method']}, Sticky {'on' if r['sticky_edges'] else 'off'}")
        ax.set_title(f"{name} ({index[name]['shape']})", fontsize=8)
        ax.set_xlabel("drags")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("Dice")
    axes[-1].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "dice_over_drags.png", dpi=110)


if __name__ == "__main__":
    runs = evaluate()
    write_report(runs, sys.argv[1] if len(sys.argv) > 1 else "evaluation-output")
    print((Path(sys.argv[1] if len(sys.argv) > 1 else "evaluation-output") / "evaluation.md").read_text())
