"""The Logic class: cuts, deformations, drags, transformations, undo/redo and recording."""
import json

import numpy as np
import pytest

import meshseg


def test_slice_cut_is_a_closed_circle(setup):
    scene, vol, mesh, logic = setup
    lines = logic.slice_cut(2, 27)
    assert len(lines) == 1
    ring = lines[0]
    assert ring.shape[1] == 3 and len(ring) > 50
    np.testing.assert_allclose(ring[:, 2], 7.0, atol=1e-9)
    r = np.hypot(ring[:, 0], ring[:, 1] - 36.0)
    np.testing.assert_allclose(r, np.sqrt(81.0 - 1.0), atol=0.05)
    assert len(np.unique(ring, axis=0)) == len(ring)
    assert logic.slice_cut(2, 0) == []


def test_deform_undo_redo_and_history(setup):
    scene, vol, mesh, logic = setup
    before = mesh.vertices
    result = logic.deform(2, 27, press=(9.0, 36.0, 7.0), release=(12.0, 36.0, 7.0), kernel_size=6.0)
    assert result["moved"] > 10
    assert result["label"] == "Deform (simple, k=6 mm) at axial slice 27"
    after = mesh.vertices
    assert not np.array_equal(after, before)
    logic.translate((1.0, 0.0, 0.0))
    assert logic.history() == ["Deform (simple, k=6 mm) at axial slice 27", "Translate by (1, 0, 0) mm"]
    logic.undo()
    logic.undo()
    np.testing.assert_array_equal(mesh.vertices, before)
    assert not logic.can_undo() and logic.can_redo()
    logic.redo()
    np.testing.assert_array_equal(mesh.vertices, after)
    logic.redo()
    with pytest.raises(ValueError, match="Nothing to redo"):
        logic.redo()


def test_drag_equals_one_shot(setup, demo):
    scene, vol, mesh, logic = setup
    press, release = (9.0, 36.0, 7.0), (11.0, 39.0, 7.0)
    logic.begin_drag(2, 27, press, kernel_size=8.0, method="normals")
    for t in np.linspace(0, 1, 20)[1:]:
        logic.update_drag(tuple(np.array(press) + t * (np.array(release) - np.array(press))))
    logic.end_drag()
    dragged = mesh.vertices
    other = scene.add_icosphere(center=(0.0, 36.0, 8.0), radius=9.0, subdivisions=4)
    logic2 = meshseg.Logic(scene)
    logic2.set_active(other, vol)
    logic2.deform(2, 27, press, release, kernel_size=8.0, method="normals")
    np.testing.assert_array_equal(other.vertices, dragged)


def test_bad_parameters_raise_and_change_nothing(setup):
    scene, vol, mesh, logic = setup
    before = mesh.vertices
    with pytest.raises(ValueError, match="kernel size"):
        logic.deform(2, 27, (9, 36, 7), (12, 36, 7), kernel_size=0.0)
    with pytest.raises(ValueError, match="out of range"):
        logic.deform(2, 48, (9, 36, 7), (12, 36, 7), kernel_size=5.0)
    with pytest.raises(ValueError, match="outline"):
        logic.deform(2, 27, (40, 0, 7), (45, 0, 7), kernel_size=5.0)
    with pytest.raises(ValueError, match="method"):
        logic.deform(2, 27, (9, 36, 7), (12, 36, 7), kernel_size=5.0, method="magic")
    with pytest.raises(ValueError, match="iterations"):
        logic.smooth(iterations=0)
    with pytest.raises(ValueError, match="smoothing method"):
        logic.smooth(method="taubin")
    with pytest.raises(ValueError, match="out of range"):
        logic.subdivide(faces=[10 ** 6])
    with pytest.raises(ValueError, match="empty"):
        logic.subdivide(faces=[])
    with pytest.raises(ValueError, match="threshold"):
        logic.decimate(threshold=0.0)
    with pytest.raises(ValueError, match="two"):
        logic.interpolate(0, [1])
    with pytest.raises(ValueError):
        logic.scale(-1.0)
    np.testing.assert_array_equal(mesh.vertices, before)
    assert logic.history() == []
    with pytest.raises(RuntimeError, match="No active mesh"):
        meshseg.Logic(scene).translate((1, 0, 0))


def test_recording_gives_json_serialisable_operations(setup):
    scene, vol, mesh, logic = setup
    logic.start_recording()
    logic.deform(2, 27, (9.0, 36.0, 7.0), (12.0, 36.0, 7.0), kernel_size=6.0, attenuation="cubic")
    extent_x = np.ptp(mesh.vertices[:, 0])
    logic.transform_from_mouse("scale", (0, 0, 0), (1.8, 0, 0))
    ops = logic.stop_recording()
    assert [op["type"] for op in ops] == ["deform", "scale"]
    assert ops[0]["slice_axis"] == 2 and ops[0]["slice_index"] == 27
    assert ops[0]["kernel_size"] == 6.0 and ops[0]["attenuation"] == "cubic"
    assert ops[1]["factor"] == pytest.approx(1.0 + 1.8 / extent_x, rel=1e-12)
    assert ops[1]["press"] == [0, 0, 0] and ops[1]["release"] == [1.8, 0, 0]
    assert json.loads(json.dumps(ops)) == ops


def test_set_active_on_a_sequence_item(demo):
    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"))
    mesh = scene.add_mesh_from_file(str(demo / "lv_cine_start_sphere.obj"))
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, cine, item=4)
    assert cine.mesh(4).id == mesh.id
    assert all(cine.mesh(i) is not None for i in range(len(cine)))
    assert logic.active_volume.id == cine[4].id


def test_detect_edges_and_sticky_deform(setup):
    scene, vol, mesh, logic = setup
    with pytest.raises(ValueError, match="sigma"):
        logic.detect_edges(sigma=0.0)
    with pytest.raises(ValueError, match="T2"):
        logic.detect_edges(method="canny", canny_upper=10.0, canny_lower=20.0)
    result = logic.detect_edges()
    assert result["method"] == "log" and result["edge_voxels"] > 500 and result["classes"] >= 1
    i0, i1, j0, j1, k0, k1 = result["bbox"]
    assert 0 <= i0 < i1 <= 127 and 0 <= k0 < k1 <= 47
    auto = logic.detect_edges(method="auto")
    assert auto["method"] in ("log", "canny")
    # The tumour's border is near r = 10 mm; a drop there snaps area vertices to the edge.
    out = logic.deform(2, 27, press=(9.0, 36.0, 7.0), release=(10.5, 36.0, 7.0), kernel_size=6.0)
    assert out["snapped"] > 0
    assert scene.nodes_by_class("vtkMRMLEdgeMapNode")


def test_edge_map_is_saved_with_the_scene(setup, tmp_path):
    scene, vol, mesh, logic = setup
    logic.detect_edges()
    scene.save(str(tmp_path / "s.mseg"))
    assert list(tmp_path.glob("*.edges"))
    again = meshseg.Scene.load(str(tmp_path / "s.mseg"))
    assert again.import_warnings == []
    assert len(again.nodes_by_class("vtkMRMLEdgeMapNode")) == 1


def test_deform_smooths_automatically_and_reports_the_passes(demo):
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    heights = {}
    for auto in (False, True):
        # A fine 10 mm sphere pulled 2 mm out with a 1 mm kernel: a spike.
        mesh = scene.add_icosphere(center=(0.0, 36.0, 8.0), radius=10.0, subdivisions=5)
        logic = meshseg.Logic(scene)
        logic.set_active(mesh, vol)
        result = logic.deform(2, 27, (10.0, 36.0, 7.0), (12.0, 36.0, 7.0), kernel_size=1.0, sticky_edges=False,
                              auto_smooth=auto)
        assert (result["smoothing_passes"] > 0) == auto
        assert result["smoothing_passes"] <= 10
        heights[auto] = np.max(np.linalg.norm(mesh.vertices - (0.0, 36.0, 8.0), axis=1)) - 10.0
        assert len(logic.history()) == 1
    assert heights[True] < 0.5 * heights[False]


def test_optimisation_operations_undo_and_redo(setup):
    scene, vol, mesh, logic = setup
    start_vertices, start_faces = mesh.vertices, mesh.faces
    r = logic.smooth()
    assert r["moved"] == mesh.n_vertices and r["label"] == "Smooth (recursive_umbrella, 1 iteration)"
    smoothed = mesh.vertices
    fan = [int(f) for f in np.flatnonzero((mesh.faces == 7).any(axis=1))]  # the triangles around vertex 7
    r = logic.subdivide(faces=fan)
    assert r["faces_after"] > r["faces_before"] == 5120 and mesh.n_faces == r["faces_after"]
    # Old vertices keep their indices; only vertex 7, all of whose triangles were split, moves (eq. 4.15).
    unchanged = np.all(mesh.vertices[:len(smoothed)] == smoothed, axis=1)
    assert np.flatnonzero(~unchanged).tolist() == [7]
    r = logic.subdivide(uniform=True)
    assert r["faces_after"] == 3 * r["faces_before"]
    r = logic.decimate()
    assert r["vertices_after"] < r["vertices_before"] and r["steps"] > 0
    r = logic.interpolate(0, [1, 2, 3])
    assert r["moved"] >= 1
    assert mesh.check()["closed"] and mesh.check()["manifold"]
    assert len(logic.history()) == 5
    for _ in range(5):
        logic.undo()
    np.testing.assert_array_equal(mesh.vertices, start_vertices)
    np.testing.assert_array_equal(mesh.faces, start_faces)
    logic.redo()
    assert not np.array_equal(mesh.vertices, start_vertices)


def test_quality_metrics_of_a_sphere(setup):
    scene, vol, mesh, logic = setup
    q = meshseg.metrics.quality(mesh)
    assert set(q) == {"smoothness", "gaussian_curvature", "mean_curvature", "min_angle_deg", "self_intersections"}
    assert q.pop("self_intersections") == 0 == meshseg.metrics.self_intersections(mesh)
    for figure in q.values():
        assert set(figure) == {"median", "mean", "p95", "max"}
        assert figure["median"] <= figure["p95"] <= figure["max"]
    assert q["mean_curvature"]["median"] == pytest.approx(1 / 9.0, rel=0.03)
    assert q["gaussian_curvature"]["median"] == pytest.approx(1 / 81.0, rel=0.03)
    assert 40.0 < q["min_angle_deg"]["median"] <= 60.0


def test_the_readme_drag_leaves_a_valid_segmentation_and_reports_the_guard(setup):
    scene, vol, mesh, logic = setup
    result = logic.deform(2, 27, press=(8, 36, 7), release=(11, 37, 7), kernel_size=6, method="normals")
    assert {"self_intersections_prevented", "scaled_to", "refinement_splits"} <= set(result)
    assert 0.0 <= result["scaled_to"] <= 1.0
    assert meshseg.metrics.self_intersections(mesh) == 0
    check = mesh.check()
    assert check["closed"] and check["manifold"]


def test_edits_from_outside_are_refused_during_a_drag(setup):
    scene, vol, mesh, logic = setup
    start = mesh.vertices
    logic.begin_drag(2, 27, (9.0, 36.0, 7.0), kernel_size=6.0)
    logic.update_drag((12.0, 36.0, 7.0))
    with pytest.raises(RuntimeError, match="in use"):
        mesh.set_vertices(start)
    with pytest.raises(RuntimeError, match="in use"):
        scene.remove_node(mesh)
    with pytest.raises(RuntimeError, match="drag is in progress"):
        logic.undo()
    logic.end_drag()
    logic.undo()
    np.testing.assert_array_equal(mesh.vertices, start)


def test_a_failing_stage_changes_nothing(setup):
    scene, vol, mesh, logic = setup
    start, history = mesh.vertices, logic.history()

    def fail(stage):
        if stage == "sticky edges":
            raise KeyError("cancelled")

    logic.set_stage_callback(fail)
    with pytest.raises(KeyError):
        logic.deform(2, 27, press=(9.0, 36.0, 7.0), release=(12.0, 36.0, 7.0), kernel_size=6.0)
    logic.set_stage_callback(None)
    np.testing.assert_array_equal(mesh.vertices, start)
    assert logic.history() == history


def test_labelmap_from_mesh_and_dice(setup):
    scene, vol, mesh, logic = setup
    label = meshseg.labelmap.from_mesh(mesh, vol)
    assert label.shape == vol.shape and label.component_type == "unsigned_char"
    inside = label.array
    assert set(np.unique(inside)) == {0.0, 1.0}
    # The voxel count times the voxel volume is the sphere's (radius 9 mm, level 4) within 5 %.
    voxel = np.prod(vol.spacing)
    assert inside.sum() * voxel == pytest.approx(4.0 / 3.0 * np.pi * 9.0 ** 3, rel=0.05)
    assert meshseg.metrics.dice(label, inside) == 1.0
    assert meshseg.metrics.dice(label, np.zeros_like(inside)) == 0.0
    with pytest.raises(ValueError, match="shape"):
        meshseg.metrics.dice(inside, inside[:-1])
