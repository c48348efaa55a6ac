"""4D from Python (sec. 4.14, 4.15.2): mesh_of, set_mesh_to and propagate on the demo cine MR."""
import json

import numpy as np
import pytest

import meshseg


@pytest.fixture
def cine(demo):
    scene = meshseg.Scene()
    sequence = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"), kind="time")
    sphere = scene.add_mesh_from_file(str(demo / "lv_cine_start_sphere.obj"))
    logic = meshseg.Logic(scene)
    logic.set_active(sphere, sequence, 0)
    return scene, sequence, sphere, logic


def test_every_item_has_a_mesh_of_its_own(cine):
    scene, sequence, sphere, logic = cine
    assert logic.mesh_of(0).id == sphere.id
    ids = {logic.mesh_of(i).id for i in range(len(sequence))}
    assert len(ids) == len(sequence)
    with pytest.raises(ValueError, match="out of range"):
        logic.mesh_of(len(sequence))


def test_set_mesh_to_copies_and_undoes_in_one_step(cine):
    scene, sequence, sphere, logic = cine
    logic.translate((3, 0, 0))
    before = logic.mesh_of(4).vertices
    logic.set_mesh_to([4, 5])
    assert np.array_equal(logic.mesh_of(4).vertices, sphere.vertices)
    assert np.array_equal(logic.mesh_of(5).vertices, sphere.vertices)
    logic.undo()
    assert np.array_equal(logic.mesh_of(4).vertices, before)
    with pytest.raises(ValueError):
        logic.set_mesh_to([0])


def test_recorded_drags_propagate_weighted_with_one_undo_step(cine):
    scene, sequence, sphere, logic = cine
    centre = sphere.vertices.mean(axis=0)
    k = int(round(sequence[0].physical_to_index(centre)[2]))
    logic.start_recording()
    outline = max(logic.slice_cut(2, k), key=len)
    press = outline[np.argmax(outline[:, 0])]
    logic.deform(2, k, press=tuple(press), release=tuple(press + (3, 0, 0)), kernel_size=12)
    logic.translate((0, 1, 0))
    ops = logic.stop_recording()
    ops = json.loads(json.dumps(ops))  # what a script would save and read back
    assert ops[0]["item"] == 0
    before = [logic.mesh_of(i).vertices for i in range(len(sequence))]
    result = logic.propagate(ops, targets=[1, 2, 12], weighted=True, sigma=3, threads=2)
    assert result["items"] == [1, 2, 12]
    assert result["applied"][0] == 2 and result["applied"][1] == 2
    shift1 = np.abs(logic.mesh_of(1).vertices - before[1]).max()
    shift2 = np.abs(logic.mesh_of(2).vertices - before[2]).max()
    assert shift1 > shift2 > 0  # the Gaussian falls off with the item distance
    assert np.array_equal(logic.mesh_of(12).vertices, before[12])  # beyond the tail: left out
    assert result["skipped"][2] == 2
    assert meshseg.metrics.self_intersections(logic.mesh_of(1)) == 0
    assert logic.history()[-1] == result["label"]
    logic.undo()
    for i in (1, 2, 12):
        assert np.array_equal(logic.mesh_of(i).vertices, before[i])


def test_propagate_refuses_bad_operations_and_a_cancel_changes_nothing(cine):
    scene, sequence, sphere, logic = cine
    logic.start_recording()
    logic.translate((1, 0, 0))
    ops = logic.stop_recording()
    with pytest.raises(ValueError, match="unknown operation type"):
        logic.propagate([dict(ops[0], type="explode")])
    with pytest.raises(ValueError):
        logic.propagate([{"type": 5}])
    with pytest.raises(ValueError, match="dict"):
        logic.propagate(["translate"])
    before = logic.mesh_of(1).vertices

    def cancel(stage):
        if stage == "propagation":
            raise KeyboardInterrupt("cancelled")

    logic.set_stage_callback(cancel)
    with pytest.raises(KeyboardInterrupt):
        logic.propagate(ops)
    logic.set_stage_callback(None)
    assert np.array_equal(logic.mesh_of(1).vertices, before)


def test_track_mesh_follows_the_contraction_with_one_undo_step(cine, demo):
    scene, sequence, sphere, logic = cine
    cavity = scene.add_mesh_from_file(str(demo / "lv_cine_lv_cavity_t00.vtk"))
    logic.set_active(cavity, sequence, 0)
    before = [logic.mesh_of(i).vertices for i in (3, 12)]
    steps = len(logic.history())
    result = logic.track_mesh(targets=[3, 12], iterations=30)
    assert result["items"] == [3, 12] and result["label"] == logic.history()[-1]
    assert len(logic.history()) == steps + 1
    assert result["largest_move"][1] > result["largest_move"][0] > 0.5  # end-systole moved most
    # The cavity contracts by a quarter in plane by end-systole: the carried mesh narrows.
    width = lambda v: np.ptp(v[:, 0])
    assert width(logic.mesh_of(12).vertices) < 0.9 * width(cavity.vertices)
    assert meshseg.metrics.self_intersections(logic.mesh_of(12)) == 0
    logic.undo()
    for item, vertices in zip((3, 12), before):
        assert np.array_equal(logic.mesh_of(item).vertices, vertices)
    with pytest.raises(ValueError, match="active item"):
        logic.track_mesh(targets=[0])
    with pytest.raises(ValueError, match="iterations"):
        logic.track_mesh(iterations=0)


def test_track_mesh_refuses_a_multimodal_set(demo):
    scene = meshseg.Scene()
    modalities = scene.add_volume_sequence_from_file(str(demo / "multimodal.nrrd"), kind="modality")
    mesh = scene.add_icosphere(center=tuple(modalities[0].index_to_physical((48, 48, 32))), radius=8, subdivisions=3)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, modalities, 0)
    with pytest.raises(ValueError, match="multimodal"):
        logic.track_mesh()
