"""The Python module's long calls run without the GIL (docs/batch.md): while one runs, another Python
thread keeps running; two threads working on two scenes at once get, bit for bit, what one thread gets
working on them in turn; VTK's messages of a failed read on one thread do not reach a read on another.
"""

import os
import threading
import time

import numpy as np
import pytest

import meshseg


def largest_pause(call):
    """(seconds of the call, the longest stretch in it in which a ticking Python thread did not run)."""
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)

    ticker = threading.Thread(target=tick)
    ticker.start()
    time.sleep(0.02)
    start = time.perf_counter()
    call()
    end = time.perf_counter()
    stop.set()
    ticker.join()
    stamps = [start] + [t for t in ticks if start < t < end] + [end]
    return end - start, max(b - a for a, b in zip(stamps, stamps[1:]))


def in_threads(*calls):
    """The calls' results, each call run on a thread of its own, all at once."""
    results = [None] * len(calls)

    def run(i):
        results[i] = calls[i]()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(calls))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def cine_logic(demo):
    """A logic with the beating ventricle's cavity mesh active on item 0 of the demo cine."""
    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"))
    mesh = scene.add_mesh_from_file(str(demo / "lv_cine_lv_cavity_t00.vtk"))
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, cine, item=0)
    return logic


def ball_volume(scene, size=160, radius=60.0, seed=3):
    z, y, x = np.mgrid[:size, :size, :size].astype(np.float32) - size / 2
    inside = (x * x + y * y + z * z) <= radius * radius
    image = 20 + 80 * inside + np.random.default_rng(seed).normal(0, 5, inside.shape)
    return scene.add_volume_from_array(image.astype(np.float32), spacing=(1, 1, 1), origin=(-80, -80, -80))


@pytest.fixture(scope="module")
def big(tmp_path_factory):
    """A 160^3 volume of a ball (radius 60 mm), a 327680-triangle sphere and an 81920-triangle one on
    it, and their files."""
    folder = tmp_path_factory.mktemp("threads")
    scene = meshseg.Scene()
    volume = ball_volume(scene)
    fine = scene.add_icosphere(center=(0, 0, 0), radius=55, subdivisions=7)
    coarse = scene.add_icosphere(center=(0, 0, 0), radius=57, subdivisions=6)
    paths = {"volume_file": str(folder / "ball.nii.gz"), "mesh_file": str(folder / "fine.vtp"),
             "seg": str(folder / "ball.seg.nrrd")}
    volume.save(paths["volume_file"])
    fine.save(paths["mesh_file"])
    label = meshseg.labelmap.from_mesh(coarse, volume)
    scene.add_node(label)
    return dict(scene=scene, volume=volume, fine=fine, coarse=coarse, label=label, folder=folder, **paths)


def edit_logic(big, subdivisions):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(big["volume_file"])
    mesh = scene.add_icosphere(center=(0, 0, 0), radius=55, subdivisions=subdivisions)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    return scene, volume, mesh, logic


LONG_CALLS = {
    "Scene.add_volume_from_file": lambda b: [meshseg.Scene().add_volume_from_file(b["volume_file"])
                                             for _ in range(3)] and None,
    "VolumeNode.save": lambda b: b["volume"].save(os.path.join(b["folder"], "again.nii.gz")),
    "Scene.add_mesh_from_file": lambda b: meshseg.Scene().add_mesh_from_file(b["mesh_file"]),
    "MeshNode.save": lambda b: b["fine"].save(os.path.join(b["folder"], "again.vtp")),
    "MeshNode.check": lambda b: [b["fine"].check() for _ in range(8)] and None,
    "Scene.save": lambda b: b["scene"].save(b["scene_path"]),
    "Scene.load": lambda b: meshseg.Scene.load(b["scene_path"]),
    "Scene.save_segmentation": lambda b: [b["scene"].save_segmentation(b["seg"], [b["coarse"]], b["volume"])
                                          for _ in range(3)] and None,
    "Scene.add_segmentation_from_file": lambda b: meshseg.Scene().add_segmentation_from_file(b["seg"]),
    "labelmap.from_mesh": lambda b: [meshseg.labelmap.from_mesh(b["fine"], b["volume"]) for _ in range(4)] and None,
    "labelmap.to_mesh": lambda b: meshseg.labelmap.to_mesh(b["label"]),
    "metrics.quality": lambda b: meshseg.metrics.quality(b["fine"]),
    "metrics.self_intersections": lambda b: meshseg.metrics.self_intersections(b["fine"]),
    "metrics.compare": lambda b: meshseg.metrics.compare(b["coarse"], b["fine"], samples_per_mm2=1),
    "Logic.detect_edges": lambda b: b["logic6"].detect_edges(),
    "Logic.deform": lambda b: b["logic7"].deform(2, 80, (55, 0, 0), (59, 0, 0), kernel_size=12, method="normals"),
    "Logic.smooth": lambda b: b["logic7"].smooth(iterations=2),
    "Logic.subdivide": lambda b: b["logic6"].subdivide(uniform=True),
    "Logic.decimate": lambda b: b["logic6"].decimate(),  # after the subdivision: 327680 triangles
    "Logic.rotate": lambda b: b["logic7"].rotate((0, 0, 1), 2.0),
    "Logic.undo": lambda b: [b["logic7"].undo() for _ in range(3)] and None,  # the rotation, smoothing, drag
}


@pytest.fixture(scope="module")
def prepared(big):
    big = dict(big, scene_path=str(big["folder"] / "saved.mrml"))
    big["scene"].save(big["scene_path"])
    for subdivisions in (6, 7):
        big[f"logic{subdivisions}"] = edit_logic(big, subdivisions)[3]
    return big


@pytest.mark.parametrize("name", list(LONG_CALLS))
def test_a_long_call_lets_other_python_threads_run(prepared, name):
    seconds, pause = largest_pause(lambda: LONG_CALLS[name](prepared))
    assert seconds >= 0.04, f"{name} took {seconds:.3f} s: too short to tell"
    assert pause < 0.5 * seconds, f"{name}: another thread was stopped {pause:.3f} s of {seconds:.3f} s"


def test_tracking_and_propagation_let_other_python_threads_run(demo):
    logic = cine_logic(demo)
    seconds, pause = largest_pause(lambda: logic.track_mesh(targets=[4, 8], iterations=10, threads=1))
    assert seconds >= 0.04 and pause < 0.5 * seconds, (seconds, pause)
    logic.start_recording()
    logic.translate((0.5, 0, 0))
    ops = logic.stop_recording()
    seconds, pause = largest_pause(lambda: [logic.propagate(ops, targets=[1, 2, 3], threads=1) for _ in range(3)])
    assert seconds >= 0.04 and pause < 0.5 * seconds, (seconds, pause)


def pipeline(volume_path, radius, shift):
    """Load, detect edges, one drag with Sticky Edges, smoothing, the labelmap: what a batch task does."""
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(volume_path)
    mesh = scene.add_icosphere(center=(shift, 0, 0), radius=radius, subdivisions=5)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    logic.detect_edges()
    logic.deform(2, 80, (shift + radius, 0, 0), (shift + radius + 6, 0, 0), kernel_size=15, method="normals")
    logic.smooth(iterations=2)
    return mesh.vertices, meshseg.labelmap.from_mesh(mesh, volume).array


def test_two_threads_on_two_scenes_give_the_serial_result_bit_for_bit(big):
    arguments = [(big["volume_file"], 50.0, 0.0), (big["volume_file"], 45.0, 3.0)]
    serial = [pipeline(*a) for a in arguments]
    parallel = in_threads(*(lambda a=a: pipeline(*a) for a in arguments))
    for (vertices, label), (vertices2, label2) in zip(serial, parallel):
        assert np.array_equal(vertices, vertices2) and np.array_equal(label, label2)


def test_two_trackings_at_once_give_the_serial_result_bit_for_bit(demo):
    def track(targets):
        logic = cine_logic(demo)
        logic.track_mesh(targets=targets, iterations=10, threads=1)
        return [logic.mesh_of(t).vertices for t in targets]

    jobs = [[3, 6], [9, 12]]
    serial = [track(j) for j in jobs]
    parallel = in_threads(*(lambda j=j: track(j) for j in jobs))
    for a, b in zip(serial, parallel):
        assert all(np.array_equal(x, y) for x, y in zip(a, b))


def test_a_failed_read_on_one_thread_does_not_reach_a_read_on_another(tmp_path, big):
    broken = tmp_path / "broken.vtp"
    data = open(big["mesh_file"], "rb").read()
    broken.write_bytes(data[: len(data) // 3])  # VTK's XML reader reports the cut file
    good = tmp_path / "good.vtp"
    big["coarse"].save(str(good))

    def read(path, rounds=12):
        errors = []
        for _ in range(rounds):
            try:
                meshseg.Scene().add_mesh_from_file(str(path))
                errors.append(None)
            except (OSError, ValueError) as error:
                errors.append(str(error))
        return errors

    broken_errors, good_errors = in_threads(lambda: read(broken), lambda: read(good))
    assert good_errors == [None] * 12
    assert len(broken_errors) == 12 and all(e and "broken.vtp" in e for e in broken_errors)
