"""Soak test (CTest label `soak`): random drags (half of them correcting towards the start's size;
both methods and attenuations, with or without Sticky Edges and refinement), transforms,
smoothings, subdivisions, decimations and undos, in the mix of an editing session, on the demo
phantom and on a real MRI structure. After every operation the mesh is closed, manifold, finite
and free of self-intersections; memory stays bounded (the undo history's cap holds); and undoing
every step the history keeps gives back the mesh as it was before the oldest of them.
MESHSEG_SOAK_OPERATIONS sets the number of operations per data set (CI: 1000; the long run:
10000)."""
import hashlib
import os
from pathlib import Path

import numpy as np

import meshseg

OPERATIONS = int(os.environ.get("MESHSEG_SOAK_OPERATIONS", "1000"))
REAL = Path(__file__).resolve().parents[1] / "Data" / "real"
HISTORY_LIMIT = 64 << 20  # bytes: small enough that a long run must drop old steps


def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20


def fingerprint(mesh):
    return hashlib.sha1(mesh.vertices.tobytes() + mesh.faces.tobytes()).hexdigest()


def random_operation(rng, logic, volume, mesh, target_size):
    """One random operation; returns its name. Refusals (ValueError, RuntimeError) are answers.
    target_size: the mean distance of the start mesh's vertices from its centre."""
    # A session's mix: mostly drags, some transforms, smoothings and undos, now and then a
    # subdivision or a decimation (each about once in 40 operations).
    kind = rng.choice(["deform"] * 24 + ["translate", "rotate", "scale"] * 2 + ["smooth"] * 4 + ["subdivide", "decimate"] +
                      ["undo"] * 8)
    if kind == "undo":
        if logic.can_undo():
            logic.undo()
        return kind
    if kind == "deform":
        # As a user drags: an outline point pulled in or out, across the outline rather than along
        # it (within 45 degrees of its normal in the slice), by a drag that follows the structure's
        # size, with a kernel 1.5 to 3 times the drag (a drag much longer than its kernel pulls a
        # spike, which thousands of drags turn into a crumpled surface).
        axis = int(rng.integers(3))
        centre = mesh.vertices.mean(axis=0)
        size = float(np.linalg.norm(mesh.vertices - centre, axis=1).mean())
        index = int(round(volume.physical_to_index(tuple(centre))[axis]))
        cuts = logic.slice_cut(axis, index)
        if not cuts:
            return "deform (no cut)"
        polyline = np.asarray(cuts[int(rng.integers(len(cuts)))])
        at = int(rng.integers(len(polyline)))
        press = polyline[at]
        tangent = polyline[(at + 1) % len(polyline)] - polyline[at - 1]
        tangent[axis] = 0.0
        if np.linalg.norm(tangent) == 0.0:
            return "deform (no cut)"
        length = rng.uniform(0.05, 0.5) * size
        if rng.integers(2):
            # Half the drags correct, as a user does: towards the sphere of the start's size about
            # the mesh's centre (a random walk of drags alone would crumple any shape in thousands).
            radial = press - centre
            radial[axis] = 0.0
            height = abs(press[axis] - centre[axis])
            if np.linalg.norm(radial) == 0.0 or height >= target_size:
                return "deform (no correction here)"
            goal = centre + radial / np.linalg.norm(radial) * np.sqrt(target_size**2 - height**2)
            goal[axis] = press[axis]
            step = goal - press
            release = press + step * min(1.0, length / max(float(np.linalg.norm(step)), 1e-9))
        else:
            across = np.cross(tangent, np.eye(3)[axis])
            across /= np.linalg.norm(across)
            angle = rng.uniform(-np.pi / 4, np.pi / 4)
            direction = np.cos(angle) * across + np.sin(angle) * tangent / np.linalg.norm(tangent)
            release = press + rng.choice([-1.0, 1.0]) * direction * length
        if np.linalg.norm(release - press) < 1e-3:
            return "deform (nothing moved)"
        result = logic.deform(axis, index, press=tuple(press), release=tuple(release),
                              kernel_size=float(np.clip(rng.uniform(1.5, 3.0) * length, 0.3 * size, 1.5 * size)),
                              method=str(rng.choice(["simple", "normals"])),
                              attenuation=str(rng.choice(["gauss", "cubic"])), sticky_edges=bool(rng.integers(2)),
                              keep_resolution=bool(rng.integers(2)) and mesh.n_faces < 60000)
        if result["moved"] > 0:
            return "deform"
        return "deform (taken back by the guard)" if result["self_intersections_prevented"] else "deform (nothing moved)"
    elif kind == "translate":
        logic.translate(tuple(rng.normal(scale=1.0, size=3)))
    elif kind == "rotate":
        logic.rotate(tuple(rng.normal(size=3)), float(rng.uniform(-15, 15)))
    elif kind == "scale":
        logic.scale(float(rng.uniform(0.95, 1.05)))
    elif kind == "smooth":
        logic.smooth(method=str(rng.choice(["umbrella", "recursive_umbrella", "barycentre"])),
                     iterations=int(rng.integers(1, 4)))
    elif kind == "subdivide":
        if mesh.n_faces < 60000:
            logic.subdivide(faces=[int(f) for f in rng.integers(mesh.n_faces, size=int(rng.integers(1, 40)))])
    elif kind == "decimate":
        logic.decimate(threshold=float(rng.uniform(0.0002, 0.002)))
    return kind


def soak(volume, mesh, logic, seed):
    rng = np.random.default_rng(seed)
    logic.set_history_memory_limit(HISTORY_LIMIT)
    fingerprints = [fingerprint(mesh)]  # the mesh before each kept step: fingerprints[-k-1] before step -k
    memory, refused, counts = [], 0, {}
    target_size = float(np.linalg.norm(mesh.vertices - mesh.vertices.mean(axis=0), axis=1).mean())
    for step in range(OPERATIONS):
        steps_before, before = len(logic.history()), fingerprint(mesh)
        try:
            kind = random_operation(rng, logic, volume, mesh, target_size)
        except (ValueError, RuntimeError):
            kind = "refused"
            refused += 1
            assert fingerprint(mesh) == before and len(logic.history()) == steps_before, (step, "refused but changed")
        counts[kind] = counts.get(kind, 0) + 1
        check = mesh.check()
        assert check["closed"] and check["manifold"], (step, kind, check)
        assert np.isfinite(mesh.vertices).all(), (step, kind)
        assert meshseg.metrics.self_intersections(mesh) == 0, (step, kind)
        steps_after = len(logic.history())
        if kind == "undo":
            fingerprints = fingerprints[:-1] if len(fingerprints) > 1 else fingerprints
            assert fingerprint(mesh) == fingerprints[-1], step
        elif kind != "refused" and fingerprint(mesh) != before:
            fingerprints.append(fingerprint(mesh))  # one new step (the cap may have dropped old ones)
        else:  # an operation that changed nothing adds no undo step
            assert fingerprint(mesh) == before and steps_after <= steps_before, (step, kind, "a step changing nothing")
        # The history may have dropped its oldest steps (the cap): keep as many "before" states.
        fingerprints = fingerprints[-(len(logic.history()) + 1):]
        if step % 25 == 0:
            memory.append(rss_mb())
    print(f"soak: {OPERATIONS} operations {counts}, {refused} refused, history kept {len(fingerprints) - 1} steps, "
          f"memory {memory[0]:.0f} -> {max(memory):.0f} MB, {mesh.n_faces} faces at the end")
    # Memory: after the first quarter the process may not keep growing beyond the history's cap.
    settled = memory[len(memory) // 4]
    assert max(memory) - settled < HISTORY_LIMIT / 2**20 + 150, memory
    # Undo every kept step: the mesh is as it was before the oldest of them.
    while logic.can_undo():
        logic.undo()
    assert fingerprint(mesh) == fingerprints[0]
    # The soak edited the mesh: at least a quarter of the operations were drags that moved it.
    assert counts.get("deform", 0) > OPERATIONS // 4, counts


def test_soak_on_the_demo_phantom(demo):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    mesh = scene.add_icosphere(center=(0, 36, 8), radius=8, subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    soak(volume, mesh, logic, seed=12)


def test_soak_on_the_real_mri():
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(REAL / "inia19_98_t1.nrrd"))
    label = scene.add_volume_from_file(str(REAL / "inia19_98_label.nrrd"))
    inside = np.argwhere(label.array == 1).mean(axis=0)  # (z, y, x)
    centre = volume.index_to_physical((float(inside[2]), float(inside[1]), float(inside[0])))
    mesh = scene.add_icosphere(center=tuple(centre), radius=3.0, subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    soak(volume, mesh, logic, seed=13)
