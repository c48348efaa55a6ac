"""Soak test (CTest label `soak`): random drags, transforms, smoothings, subdivisions, decimations
and undos on the demo phantom and on a real MRI structure. After every operation the mesh is
closed, manifold, finite and free of self-intersections; memory stays bounded (the undo history's
cap holds); and undoing every step the history keeps gives back the mesh as it was before the
oldest of them. MESHSEG_SOAK_OPERATIONS sets the number of operations per data set (CI: 1000;
the long run: 10000)."""
import hashlib
import os
from pathlib import Path

import numpy as np
import pytest

import meshseg

OPERATIONS = int(os.environ.get("MESHSEG_SOAK_OPERATIONS", "1000"))
REAL = Path(__file__).resolve().parents[1] / "Data" / "real"
HISTORY_LIMIT = 64 << 20  # bytes: small enough that a long run must drop old steps


def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20


def fingerprint(mesh):
    return hashlib.sha1(mesh.vertices.tobytes() + mesh.faces.tobytes()).hexdigest()


def random_operation(rng, logic, volume, mesh):
    """One random operation; returns its name. Refusals (ValueError, RuntimeError) are answers."""
    kind = rng.choice(["deform"] * 6 + ["translate", "rotate", "scale", "smooth", "subdivide", "decimate"] +
                      ["undo"] * 2)
    if kind == "undo":
        if logic.can_undo():
            logic.undo()
        return kind
    if kind == "deform":
        axis = int(rng.integers(3))
        centre = mesh.vertices.mean(axis=0)
        index = int(round(volume.physical_to_index(tuple(centre))[axis]))
        cuts = logic.slice_cut(axis, index)
        if not cuts:
            return "deform (no cut)"
        polyline = cuts[int(rng.integers(len(cuts)))]
        press = polyline[int(rng.integers(len(polyline)))]
        direction = rng.normal(size=3)
        direction[axis] = 0.0
        release = press + direction / np.linalg.norm(direction) * rng.uniform(1.0, 8.0)
        result = logic.deform(axis, index, press=tuple(press), release=tuple(release),
                              kernel_size=float(rng.uniform(2.0, 10.0)), method=str(rng.choice(["simple", "normals"])),
                              attenuation=str(rng.choice(["gauss", "cubic"])), sticky_edges=bool(rng.integers(2)))
        return "deform" if result["moved"] > 0 else "deform (nothing moved)"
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
    for step in range(OPERATIONS):
        steps_before, before = len(logic.history()), fingerprint(mesh)
        try:
            kind = random_operation(rng, logic, volume, mesh)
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
    assert counts.get("deform", 0) > OPERATIONS // 4, counts
    # Memory: after the first quarter the process may not keep growing beyond the history's cap.
    settled = memory[len(memory) // 4]
    assert max(memory) - settled < HISTORY_LIMIT / 2**20 + 150, memory
    # Undo every kept step: the mesh is as it was before the oldest of them.
    while logic.can_undo():
        logic.undo()
    assert fingerprint(mesh) == fingerprints[0]
    print(f"soak: {OPERATIONS} operations {counts}, {refused} refused, history kept {len(fingerprints) - 1} steps, "
          f"memory {memory[0]:.0f} -> {max(memory):.0f} MB")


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
