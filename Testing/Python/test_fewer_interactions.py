"""The tools that cut the interactions (issue 27) through the Python API: kernel_size="auto",
logic.grow_from_click and logic.deform_to_outline, each checked against numbers computed here."""
import json

import numpy as np
import pytest
from scipy import ndimage

import meshseg


def circle(radius, z=7.0, points=40, centre=(0.0, 36.0)):
    a = np.linspace(0.0, 2.0 * np.pi, points, endpoint=False)
    return np.stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a), np.full(points, z)], axis=1)


def distance_to_polyline(points, line):
    """Each point's distance to the closed polyline's segments (numpy)."""
    a, b = line, np.roll(line, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("pij,ij->pi", points[:, None, :] - a[None], ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    return np.min(np.linalg.norm(points[:, None, :] - closest, axis=2), axis=1)


def test_the_automatic_kernel_follows_the_sphere_and_the_drag(setup):
    scene, vol, mesh, logic = setup
    # The sphere's thickness scale 3V/A is its radius (a level-4 icosphere: a little less).
    assert logic.kernel_size() == pytest.approx(0.5 * 9.0, rel=0.02)
    assert logic.kernel_size(1.0) == pytest.approx(0.35 * 9.0, rel=0.02)  # 2.5 mm is below 0.35 R
    assert logic.kernel_size(2.0) == pytest.approx(5.0)
    assert logic.kernel_size(100.0) == pytest.approx(9.0, rel=0.02)
    ring = logic.slice_cut(2, 27)[0]
    press = ring[np.argmax(ring[:, 0])]
    result = logic.deform(2, 27, press=tuple(press), release=tuple(press + [2.0, 0.0, 0.0]), kernel_size="auto",
                          sticky_edges=False)
    assert result["moved"] > 0
    assert result["kernel_size"] == pytest.approx(5.0, abs=0.05)  # from the drag of 2 mm
    assert "k=5" in logic.history()[-1]
    with pytest.raises(ValueError, match="kernel_size"):
        logic.deform(2, 27, press=tuple(press), release=tuple(press + [1.0, 0.0, 0.0]), kernel_size="large")
    with pytest.raises(ValueError, match="kernel_size"):
        logic.begin_drag(2, 27, press=tuple(press), kernel_size=[3.0])
    assert len(logic.history()) == 1


def test_a_closed_outline_moves_the_cut_onto_it_as_one_undo_step(setup):
    scene, vol, mesh, logic = setup
    before = mesh.vertices.copy()
    drawn = circle(11.0)
    logic.start_recording()
    result = logic.deform_to_outline(2, 27, drawn)
    assert result["moved"] > 0 and result["matched"] == len(logic.slice_cut(2, 27)[0])
    assert result["largest_move"] == pytest.approx(11.0 - np.sqrt(80.0), abs=0.1)
    assert result["kernel_size"] == pytest.approx(2.0 * result["largest_move"], rel=0.01)  # twice the move
    cut = logic.slice_cut(2, 27)
    assert len(cut) == 1
    assert distance_to_polyline(cut[0], drawn).max() < 0.1
    assert meshseg.metrics.self_intersections(mesh) == 0 and mesh.check()["closed"]
    # Far from the slice (beyond the kernel) the sphere did not move.
    far = np.abs(before[:, 2] - 7.0) > result["kernel_size"] + 1.0
    np.testing.assert_array_equal(mesh.vertices[far], before[far])
    assert logic.history()[-1].startswith("Outline (closed, 40 points")
    recorded = logic.stop_recording()
    assert [op["type"] for op in recorded] == ["deform_to_outline"]
    assert len(recorded[0]["outline"]) == 40 and recorded[0]["closed"] is True
    assert json.loads(json.dumps(recorded)) == recorded  # what `meshseg replay` reads back
    logic.undo()
    np.testing.assert_array_equal(mesh.vertices, before)


def test_an_open_line_moves_only_its_part_of_the_cut(setup):
    scene, vol, mesh, logic = setup
    r = np.sqrt(80.0)
    a = np.linspace(-0.6, 0.6, 13)
    bulge = r + 2.0 * np.sin(np.linspace(0.0, np.pi, 13))
    line = np.stack([bulge * np.cos(a), 36.0 + bulge * np.sin(a), np.full(13, 7.0)], axis=1)
    logic.deform_to_outline(2, 27, line, kernel_size=4.0, closed=False)
    ring = logic.slice_cut(2, 27)[0]
    left = ring[ring[:, 0] < -1.0]
    np.testing.assert_allclose(np.hypot(left[:, 0], left[:, 1] - 36.0), r, atol=0.05)  # the far side stays
    assert np.hypot(ring[:, 0], ring[:, 1] - 36.0).max() == pytest.approx(r + 2.0, abs=0.15)


def test_bad_outlines_are_refused_and_change_nothing(setup):
    scene, vol, mesh, logic = setup
    before = mesh.vertices.copy()
    with pytest.raises(ValueError, match="at least 3 points"):
        logic.deform_to_outline(2, 27, circle(11.0, points=2))
    with pytest.raises(ValueError, match="finite"):
        logic.deform_to_outline(2, 27, np.vstack([circle(11.0), [[np.nan, 0.0, 7.0]]]))
    with pytest.raises(ValueError, match="does not cross"):
        logic.deform_to_outline(2, 0, circle(11.0, z=-47.0))
    with pytest.raises(ValueError):
        logic.deform_to_outline(2, 27, circle(11.0), kernel_size=-1.0)
    with pytest.raises(ValueError, match="out of range"):
        logic.deform_to_outline(2, 480, circle(11.0))
    np.testing.assert_array_equal(mesh.vertices, before)
    assert logic.history() == []


def test_grow_from_click_starts_a_bare_volume_and_replaces_an_active_mesh(demo):
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    truth = scene.add_volume_from_file(str(demo / "mr_brain_labels.nrrd")).array
    logic = meshseg.Logic(scene)
    logic.set_active_volume(vol)
    assert logic.active_mesh is None
    inside = truth == 1
    depth = ndimage.distance_transform_edt(inside)
    z, y, x = np.unravel_index(np.argmax(depth), depth.shape)
    click = vol.index_to_physical((float(x), float(y), float(z)))
    grown = logic.grow_from_click(click)
    assert grown.name == "Grown" and logic.active_mesh.id == grown.id
    assert logic.history() == []  # a new mesh in a bare start, as a placed sphere
    check = grown.check()
    assert check["closed"] and check["manifold"] and meshseg.metrics.self_intersections(grown) == 0
    mask = meshseg.labelmap.from_mesh(grown, vol).array > 0
    assert 2.0 * (mask & inside).sum() / (mask.sum() + inside.sum()) > 0.95  # the phantom's structure a

    # With an active mesh (a sphere placed first) the grow replaces it, one undo step.
    sphere = scene.add_icosphere(center=tuple(click), radius=3.0, subdivisions=3)
    logic.set_active(sphere, vol)
    faces = sphere.n_faces
    assert logic.grow_from_click(click, radius=30.0).id == sphere.id
    assert len(logic.history()) == 1 and logic.history()[0].startswith("Grow from click")
    logic.undo()
    assert sphere.n_faces == faces

    # Outside the volume, in the background noise (a leak), or with a bad radius: an error, nothing changes.
    count = len(scene.nodes)
    with pytest.raises(ValueError, match="outside"):
        logic.grow_from_click((1000.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="radius"):
        logic.grow_from_click(click, radius=0.0)
    assert len(scene.nodes) == count and sphere.n_faces == faces
