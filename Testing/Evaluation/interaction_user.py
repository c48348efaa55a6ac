#!/usr/bin/env python3
"""Interactions to a good segmentation (issue 27): a simulated user whose hand is not exact, with
the tool's automatic kernel, an outline drawn on the worst slice, and a start from one click.

Structures: the fixture's five small ones (0.5 to 0.9 cm^3) and the atlas' largest labels (2 to
4.3 cm^3), at 0.5 mm and on the MRI resampled to 1 mm (Testing/Data/real, structures.json).

The user (simulated_user.py's choice of the worst point: the cut point farthest from the true
boundary in its slice, where the slice crosses the surface steeply):
- **start**: "click" is one click at the structure's centre, grown (logic.grow_from_click); when
  the region leaks, the user places a sphere there instead and scales it (two more interactions).
  "sphere" places the sphere and scales it to the best-fitting radius (two interactions).
- **each interaction** on the worst point's slice: where the point is more than OUTLINE_ERROR
  voxels off and the slice has not been outlined yet, the user draws the true outline of that
  slice (the expert label's contour nearest to the point; logic.deform_to_outline, kernel "auto");
  otherwise (a person redraws a slice once, then corrects it) a drag of the point along the
  outline's normal to the true boundary, kernel "auto" (logic.kernel_size for the drag), a drag
  longer than half the kernel going half a kernel. Sticky Edges off. A slice where the guard
  stopped an edit is left alone for the next ten interactions, the last two slices for the next two.
- **hand**: "inexact" presses 0.5 voxel off (seeded Gaussian, in the slice), drops 1 voxel off
  along the drag and 0.5 voxel across it, and draws every outline point 0.5 voxel off across the
  line (Gaussian noise smoothed along the line, so that the line is a person's, not a zig-zag);
  "exact" does what the label says.

Every click, drag and drawn outline counts one interaction. Measured outside the code under test:
Dice (numpy) of the mesh's labelmap (meshseg.labelmap.from_mesh, VTK's rasteriser) against the label, the
normalised surface Dice at 1 mm from the two labelmaps' boundary voxels (scipy), self-intersections
by the independent numpy oracle at the end (Testing/Python/triangle_oracle.py) and by the
project's count after every step.

    PYTHONPATH=build/python /usr/bin/python3 Testing/Evaluation/interaction_user.py OUT_DIR [--full] [--sticky]

writes OUT_DIR/interactions.json and interactions.md (without --full: the CI subset); with
--sticky instead the paired comparison of Sticky Edges (OUT_DIR/sticky_paired.md; three seeds, or
five with --full): every drag of the user from the sphere made with Sticky Edges, measured, undone
and made again without, the Dice changes summed per structure.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from contourpy import contour_generator
from scipy import ndimage

import meshseg
import simulated_user

FIXTURE = simulated_user.FIXTURE
INTERACTIONS = 40
OUTLINE_ERROR = 2.0  # voxels: a larger error is redrawn, a smaller one dragged
SEEDS = (0, 1, 2, 3, 4)
HANDS = {"inexact": {"press": 0.5, "along": 1.0, "across": 0.5, "outline": 0.5}, "exact": None}
TARGETS = (0.85, 0.90)


def structure_set(full):
    """The CI subset covers every kind (small, large, both voxel sizes); --full is every structure."""
    small, large = simulated_user.structure_names(), simulated_user.structure_names(large=True)
    small_1mm = simulated_user.structure_names(voxel_mm=1.0)
    large_1mm = simulated_user.structure_names(large=True, voxel_mm=1.0)
    if full:
        return small + large + small_1mm + large_1mm
    return small + large[:2] + small_1mm[:2] + large_1mm[:2]


def true_outlines(truth, axis, index):
    """The expert label's contours in slice (axis, index), as (K, 3) physical positions."""
    plane = truth._plane(axis, index)
    if plane is None:
        return []
    sd, plane_axes = plane
    outlines = []
    for line in contour_generator(z=sd).lines(0.0):
        ijk = np.zeros((len(line), 3))
        ijk[:, plane_axes[0]], ijk[:, plane_axes[1]], ijk[:, axis] = line[:, 1], line[:, 0], index
        points = np.array([truth.volume.index_to_physical(tuple(p)) for p in ijk])
        if len(points) > 1 and np.allclose(points[0], points[-1]):
            points = points[:-1]
        if len(points) >= 3:
            outlines.append(points)
    return outlines


class Hand:
    """Where a person's press, drop and drawn points land (seeded)."""

    def __init__(self, errors, voxel, slice_normal, seed):
        self.errors, self.voxel, self.normal = errors, voxel, slice_normal
        self.random = np.random.default_rng(seed)

    def _in_plane(self, sigma):
        v = self.random.normal(0.0, sigma * self.voxel, 3)
        return v - (v @ self.normal) * self.normal

    def press(self, point):
        return point if self.errors is None else point + self._in_plane(self.errors["press"])

    def drop(self, press, release):
        if self.errors is None:
            return release
        along = release - press
        length = np.linalg.norm(along)
        along = along / length if length > 0 else np.zeros(3)
        across = np.cross(self.normal, along)
        return (release + along * self.random.normal(0.0, self.errors["along"] * self.voxel)
                + across * self.random.normal(0.0, self.errors["across"] * self.voxel))

    def draw(self, points):
        if self.errors is None:
            return points
        tangent = np.roll(points, -1, axis=0) - np.roll(points, 1, axis=0)
        across = np.cross(self.normal, tangent)
        across /= np.maximum(np.linalg.norm(across, axis=1), 1e-12)[:, None]
        noise = ndimage.uniform_filter1d(self.random.normal(0.0, 1.0, len(points)), 5, mode="wrap")
        noise *= self.errors["outline"] * self.voxel / max(noise.std(), 1e-12)
        return points + across * noise[:, None]


def surface_dice(a, b, spacing, tolerance=1.0):
    """Normalised surface Dice of two masks (z, y, x): the share of both boundaries' voxels within
    `tolerance` mm of the other boundary."""
    if not a.any() or not b.any():
        return 0.0
    border_a, border_b = a & ~ndimage.binary_erosion(a), b & ~ndimage.binary_erosion(b)
    sampling = np.array(spacing)[::-1]
    to_b = ndimage.distance_transform_edt(~border_b, sampling=sampling)
    to_a = ndimage.distance_transform_edt(~border_a, sampling=sampling)
    return float(((to_b[border_a] <= tolerance).sum() + (to_a[border_b] <= tolerance).sum())
                 / (border_a.sum() + border_b.sum()))


def start_mesh(scene, logic, volume, truth, start, hand):
    """The start and the interactions it took, and whether the grown region was used."""
    z, y, x = truth.centre_index
    centre = np.array(volume.index_to_physical((float(x), float(y), float(z))))
    click = hand.press(centre)
    radius = truth.best_sphere_radius()
    if start == "click":
        logic.set_active_volume(volume)
        try:
            return logic.grow_from_click(tuple(click)), 1, True
        except RuntimeError:  # the region leaked: a sphere there, scaled to fit
            mesh = scene.add_icosphere(center=tuple(click), radius=radius, subdivisions=5)
            logic.set_active(mesh, volume)
            return mesh, 3, False
    mesh = scene.add_icosphere(center=tuple(click), radius=radius, subdivisions=5)
    logic.set_active(mesh, volume)
    return mesh, 2, False


class Session:
    """One structure's volume, truth and logic, and the user's hand."""

    def __init__(self, name, hand_name, seed):
        self.scene = meshseg.Scene()
        self.volume = self.scene.add_volume_from_file(str(FIXTURE / f"{name}_t1.nrrd"))
        self.truth = simulated_user.Truth(self.scene.add_volume_from_file(str(FIXTURE / f"{name}_label.nrrd")))
        self.voxel = float(min(self.volume.spacing))
        self.logic = meshseg.Logic(self.scene)
        origin = np.array(self.volume.index_to_physical((0.0, 0.0, 0.0)))
        self.normals = []
        for axis in range(3):
            n = np.array(self.volume.index_to_physical(tuple(float(a == axis) for a in range(3)))) - origin
            self.normals.append(n / np.linalg.norm(n))
        self.hand = Hand(HANDS[hand_name], self.voxel, self.normals[2], seed)

    def measure(self, mesh):
        """(Dice, the mesh's mask) against the truth."""
        mask = meshseg.labelmap.from_mesh(mesh, self.volume).array.astype(bool)
        inside = self.truth.inside
        return 2.0 * float((mask & inside).sum()) / float(mask.sum() + inside.sum()), mask

    def drag(self, axis, press, release):
        """Where the hand presses and drops on slice `axis`, and the automatic kernel of that drag;
        a far boundary is approached by drags of half a kernel."""
        self.hand.normal = self.normals[axis]
        press = self.hand.press(press)
        release = self.hand.drop(press, release)
        length = float(np.linalg.norm(release - press))
        kernel = self.logic.kernel_size(length)
        if length > 0.5 * kernel:
            release = press + (release - press) * (0.5 * kernel / length)
        return press, release, kernel


def segment(name, start, hand_name, seed, interactions=INTERACTIONS):
    session = Session(name, hand_name, seed)
    logic, volume, truth, hand = session.logic, session.volume, session.truth, session.hand
    began = time.time()
    mesh, used, grown = start_mesh(session.scene, logic, volume, truth, start, hand)

    dice = [session.measure(mesh)[0]]
    counts = [used]  # interactions after each step
    tools = ["grow" if grown else "sphere"]
    surface = {}
    intersections = [meshseg.metrics.self_intersections(mesh)]
    recent, blocked, outlined = [], {}, set()
    while counts[-1] < interactions:
        step = len(counts)
        taboo = set(recent[-2:]) | {key for key, until in blocked.items() if step < until}
        found = simulated_user.worst_point(logic, volume, mesh, truth, taboo)
        if found is None:
            break
        error, axis, index, press, release = found
        hand.normal = session.normals[axis]
        guarded = False
        tool = "drag"
        if error > OUTLINE_ERROR * session.voxel and (axis, index) not in outlined:
            outlined.add((axis, index))
            outlines = true_outlines(truth, axis, index)
            if outlines:
                tool = "outline"
                line = min(outlines, key=lambda o: np.min(np.linalg.norm(o - release, axis=1)))
                try:
                    result = logic.deform_to_outline(axis, index, hand.draw(line), kernel_size="auto")
                    guarded = result["self_intersections_prevented"]
                except ValueError:
                    pass
        if tool == "drag":
            press, release, kernel = session.drag(axis, press, release)
            try:
                result = logic.deform(axis, index, press=tuple(press), release=tuple(release), kernel_size=kernel,
                                      sticky_edges=False)
                guarded = result["self_intersections_prevented"]
            except ValueError:
                pass  # the press is no longer within reach of the cut
        if guarded:
            blocked[(axis, index)] = step + 10
        recent.append((axis, index))
        tools.append(tool)
        counts.append(counts[-1] + 1)
        value, mask = session.measure(mesh)
        dice.append(value)
        intersections.append(meshseg.metrics.self_intersections(mesh))
        for at in (20, 40):
            if counts[-1] == at:
                surface[at] = surface_dice(mask, truth.inside, volume.spacing)
    check = mesh.check()
    return {
        "structure": name, "start": start, "hand": hand_name, "seed": seed, "dice": dice, "interactions": counts,
        "tools": tools, "grown": grown, "surface_dice": {str(k): v for k, v in surface.items()},
        "self_intersections": max(intersections), "closed": check["closed"], "manifold": check["manifold"],
        "vertices": mesh.vertices, "faces_array": mesh.faces, "seconds": time.time() - began,
    }


def paired_sticky(name, hand_name, seed, drags=INTERACTIONS):
    """Sticky Edges judged by the paired comparison: from the best-fitting sphere, every drag of the
    user is made with Sticky Edges, measured, undone, and made again without; the mesh goes on from
    the drag without. Returns the per-drag Dice differences (on - off)."""
    session = Session(name, hand_name, seed)
    logic, volume, truth = session.logic, session.volume, session.truth
    mesh, _, _ = start_mesh(session.scene, logic, volume, truth, "sphere", session.hand)
    gains, recent, blocked = [], [], {}
    for step in range(drags):
        taboo = set(recent[-2:]) | {key for key, until in blocked.items() if step < until}
        found = simulated_user.worst_point(logic, volume, mesh, truth, taboo)
        if found is None:
            break
        _, axis, index, press, release = found
        press, release, kernel = session.drag(axis, press, release)
        recent.append((axis, index))
        outcome = {}
        for sticky in (True, False):
            try:
                result = logic.deform(axis, index, press=tuple(press), release=tuple(release), kernel_size=kernel,
                                      sticky_edges=sticky)
            except ValueError:
                break
            outcome[sticky] = session.measure(mesh)[0]
            if result["self_intersections_prevented"]:
                blocked[(axis, index)] = step + 10
            if sticky and result["label"]:
                logic.undo()
        if len(outcome) == 2:
            gains.append(outcome[True] - outcome[False])
    return gains


def sticky_table(structures=None, hands=("inexact", "exact"), seeds=SEEDS[:3]):
    """{(structure, hand): [summed Dice change per 40 drags, per seed]} of paired_sticky."""
    names = structures or simulated_user.structure_names()
    return {(n, h): [float(sum(paired_sticky(n, h, seed))) for seed in (seeds if HANDS[h] else seeds[:1])]
            for n in names for h in hands}


def write_sticky_report(table, out):
    lines = ["| structure | hand | Sticky on - off, summed over 40 drags (mean of seeds) | per seed |", "|---|---|---|---|"]
    for (name, hand), sums in table.items():
        lines.append(f"| {name} | {hand} | {np.mean(sums):+.4f} | {' '.join(f'{s:+.4f}' for s in sums)} |")
    for hand in sorted({k[1] for k in table}):
        means = [np.mean(v) for k, v in table.items() if k[1] == hand]
        lines.append(f"| mean over structures | {hand} | {np.mean(means):+.4f} | worst {min(means):+.4f} |")
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "sticky_paired.md").write_text("\n".join(lines) + "\n")


def dice_at(run, n):
    """The Dice after n interactions (the last before it when the run stopped early)."""
    values = [d for d, c in zip(run["dice"], run["interactions"]) if c <= n]
    return values[-1] if values else 0.0


def interactions_to(run, target):
    reached = [c for d, c in zip(run["dice"], run["interactions"]) if d >= target]
    return reached[0] if reached else None


def area_under_curve(run, n=INTERACTIONS):
    """The mean Dice over interactions 1..n (the Dice at each count, held until the next step)."""
    return float(np.mean([dice_at(run, i) for i in range(1, n + 1)]))


def evaluate(full=False, starts=("click", "sphere"), hands=("inexact", "exact"), seeds=SEEDS, structures=None):
    """Every structure from every start by every hand; the exact hand has no randomness: one seed."""
    names = structures or structure_set(full)
    return [segment(n, s, h, seed) for n in names for s in starts for h in hands
            for seed in (seeds if HANDS[h] else seeds[:1])]


def summarise(runs):
    groups = {}
    for r in runs:
        groups.setdefault((r["structure"], r["start"], r["hand"]), []).append(r)
    summary = {}
    for key, group in groups.items():
        to = {t: [interactions_to(r, t) for r in group] for t in TARGETS}
        summary[key] = {
            "runs": len(group),
            "start_dice": float(np.mean([r["dice"][0] for r in group])),
            "dice_20": float(np.mean([dice_at(r, 20) for r in group])),
            "dice_20_sd": float(np.std([dice_at(r, 20) for r in group])),
            "dice_40": float(np.mean([dice_at(r, 40) for r in group])),
            "dice_40_sd": float(np.std([dice_at(r, 40) for r in group])),
            "nsd_20": float(np.mean([r["surface_dice"].get("20", 0.0) for r in group])),
            "nsd_40": float(np.mean([r["surface_dice"].get("40", 0.0) for r in group])),
            "auc": float(np.mean([area_under_curve(r) for r in group])),
            **{f"to_{t}": to[t] for t in TARGETS},
            "grown": sum(r["grown"] for r in group),
            "outlines": float(np.mean([r["tools"].count("outline") for r in group])),
            "drags": float(np.mean([r["tools"].count("drag") for r in group])),
            "self_intersections": max(r["self_intersections"] for r in group),
            "seconds": float(np.mean([r["seconds"] for r in group])),
        }
    return summary


def reached(values):
    """'12 (5/5)': the mean interactions of the runs that reached the target, and how many did."""
    hit = [v for v in values if v is not None]
    return f"{np.mean(hit):.1f} ({len(hit)}/{len(values)})" if hit else f"- (0/{len(values)})"


def write_report(runs, out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    simulated_user.write_runs_json(runs, out / "interactions.json")
    index = json.loads((FIXTURE / "structures.json").read_text())
    summary = summarise(runs)
    lines = ["| structure | cm^3 | voxel mm | start | hand | Dice start | to 0.85 | to 0.90 | Dice 20 (sd) | Dice 40 (sd) | "
             "NSD 1 mm 20 | NSD 40 | AUC | grown | outlines / drags | self-int. | s per run |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (name, start, hand), v in summary.items():
        e = index[name]
        lines.append(
            f"| {name} | {e['volume_cm3']} | {e['voxel_mm']} | {start} | {hand} | {v['start_dice']:.3f} | "
            f"{reached(v['to_0.85'])} | {reached(v['to_0.9'])} | {v['dice_20']:.3f} ({v['dice_20_sd']:.3f}) | "
            f"{v['dice_40']:.3f} ({v['dice_40_sd']:.3f}) | {v['nsd_20']:.3f} | {v['nsd_40']:.3f} | {v['auc']:.3f} | "
            f"{v['grown']}/{v['runs']} | {v['outlines']:.1f} / {v['drags']:.1f} | {v['self_intersections']} | "
            f"{v['seconds']:.1f} |")
    lines += ["", "| start | hand | structures | mean Dice 20 | mean Dice 40 | reach 0.85 within 15 | mean AUC |",
              "|---|---|---|---|---|---|---|"]
    for start in sorted({k[1] for k in summary}):
        for hand in sorted({k[2] for k in summary}):
            group = [v for k, v in summary.items() if k[1] == start and k[2] == hand]
            if not group:
                continue
            within = sum(1 for v in group if all(t is not None and t <= 15 for t in v["to_0.85"]))
            lines.append(f"| {start} | {hand} | {len(group)} | {np.mean([v['dice_20'] for v in group]):.3f} | "
                         f"{np.mean([v['dice_40'] for v in group]):.3f} | {within}/{len(group)} | "
                         f"{np.mean([v['auc'] for v in group]):.3f} |")
    (out / "interactions.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if not a.startswith("--")]
    out = arguments[0] if arguments else "interaction-output"
    if "--sticky" in sys.argv:
        write_sticky_report(sticky_table(seeds=SEEDS if "--full" in sys.argv else SEEDS[:3]), out)
        print((Path(out) / "sticky_paired.md").read_text())
    else:
        runs = evaluate(full="--full" in sys.argv)
        write_report(runs, out)
        print((Path(out) / "interactions.md").read_text())
