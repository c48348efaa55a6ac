"""The meshseg Python module: loading, meshes, sequences, scene files, and clear errors."""
import numpy as np
import pytest

import meshseg


def test_volume_loading_and_geometry(demo):
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    assert vol.name == "mr_brain"
    assert vol.shape == (48, 128, 128)
    assert vol.array.shape == (48, 128, 128)
    assert vol.array.dtype == np.float32
    assert vol.spacing == pytest.approx((0.9, 0.9, 2.0))
    assert vol.component_type == "short"
    np.testing.assert_allclose(vol.direction, np.eye(3))
    # physical = origin + direction * (spacing .* index)
    p = vol.index_to_physical((10, 20, 5))
    assert p == pytest.approx(tuple(np.array(vol.origin) + np.array([9.0, 18.0, 10.0])))
    assert vol.physical_to_index(p) == pytest.approx((10, 20, 5))
    # The array is a copy.
    a = vol.array
    a[:] = 0
    assert vol.array.max() > 0


def test_tumour_is_brighter_than_background(demo):
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    labels = scene.add_volume_from_file(str(demo / "mr_brain_labels.nrrd"))
    img, lab = vol.array, labels.array
    assert set(np.unique(lab).astype(int)) == {0, 1, 2, 3}
    means = [img[lab == k].mean() for k in range(4)]
    assert means[0] < means[1] < means[3] < means[2]


def test_sequences_from_a_4d_file_and_from_a_list(demo):
    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"), kind="time")
    assert len(cine) == 25
    assert cine.kind == "time"
    assert cine[0].shape == (10, 96, 96)
    assert cine[-1].spacing == pytest.approx((1.5, 1.5, 11.0))
    with pytest.raises(IndexError):
        cine[25]
    files = [str(demo / f"multimodal_{m}.nrrd") for m in ("PET", "CT", "MR-T2")]
    mm = scene.add_volume_sequence_from_files(files, kind="modality")
    assert mm.kind == "modality"
    assert mm.index_values == ["multimodal_PET", "multimodal_CT", "multimodal_MR-T2"]
    # The user's order is kept: item 0 is the PET volume.
    np.testing.assert_array_equal(mm[0].array, scene.add_volume_from_file(files[0]).array)
    mm.current_item = 2
    assert mm.current_item == 2


def test_mismatched_sequence_is_refused_and_scene_unchanged(demo):
    scene = meshseg.Scene()
    scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    before = len(scene)
    with pytest.raises(ValueError, match="geometry"):
        scene.add_volume_sequence_from_files(
            [str(demo / "mr_brain.nrrd"), str(demo / "multimodal_CT.nrrd")], kind="time")
    assert len(scene) == before
    with pytest.raises(ValueError, match="kind"):
        scene.add_volume_sequence_from_files([str(demo / "mr_brain.nrrd")], kind="space")
    assert len(scene) == before


def test_icosphere_vertices_faces_and_set_vertices():
    scene = meshseg.Scene()
    mesh = scene.add_icosphere(center=(1.0, 2.0, 3.0), radius=10.0, subdivisions=5)
    v, f = mesh.vertices, mesh.faces
    assert v.shape == (10242, 3) and v.dtype == np.float64
    assert f.shape == (20480, 3) and f.dtype == np.int64
    np.testing.assert_allclose(np.linalg.norm(v - (1, 2, 3), axis=1), 10.0, rtol=1e-12)
    assert f.min() == 0 and f.max() == 10241
    check = mesh.check()
    assert check["closed"] and check["manifold"] and check["euler_characteristic"] == 2
    mesh.set_vertices(v * 2.0)
    np.testing.assert_array_equal(mesh.vertices, v * 2.0)
    with pytest.raises(ValueError, match="shape"):
        mesh.set_vertices(v[:10])
    bad = v.copy()
    bad[5, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        mesh.set_vertices(bad)
    np.testing.assert_array_equal(mesh.vertices, v * 2.0)
    with pytest.raises(ValueError):
        scene.add_icosphere(radius=-1.0)
    with pytest.raises(ValueError):
        scene.add_icosphere(subdivisions=9)


@pytest.mark.parametrize("ext", [".obj", ".stl", ".ply", ".off", ".vtk", ".vtp"])
def test_mesh_save_and_load_every_format(tmp_path, ext):
    scene = meshseg.Scene()
    mesh = scene.add_icosphere(radius=7.5, subdivisions=2)
    path = tmp_path / ("sphere" + ext)
    mesh.save(str(path))
    loaded = scene.add_mesh_from_file(str(path))
    assert loaded.name == "sphere"
    if ext == ".stl":  # single precision, vertices merged in the order the triangles use them
        np.testing.assert_allclose(np.sort(loaded.vertices, axis=0), np.sort(mesh.vertices, axis=0), atol=1e-5)
    else:
        np.testing.assert_array_equal(loaded.vertices, mesh.vertices)
    assert loaded.faces.shape == mesh.faces.shape
    assert loaded.display is not None


def test_bad_mesh_files_raise_and_leave_scene_unchanged(tmp_path):
    scene = meshseg.Scene()
    scene.add_icosphere()
    before = len(scene)
    with pytest.raises(FileNotFoundError):
        scene.add_mesh_from_file(str(tmp_path / "absent.obj"))
    (tmp_path / "garbage.obj").write_bytes(b"\x00\x01garbage\nf 1 2\n")
    with pytest.raises(ValueError):
        scene.add_mesh_from_file(str(tmp_path / "garbage.obj"))
    (tmp_path / "range.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(meshseg.DataError, match="refers to vertex"):
        scene.add_mesh_from_file(str(tmp_path / "range.obj"))
    (tmp_path / "nan.obj").write_text("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(ValueError, match="non-finite"):
        scene.add_mesh_from_file(str(tmp_path / "nan.obj"))
    assert len(scene) == before


def test_bad_volume_files_raise_and_leave_scene_unchanged(tmp_path, demo):
    scene = meshseg.Scene()
    with pytest.raises(FileNotFoundError):
        scene.add_volume_from_file(str(tmp_path / "absent.nrrd"))
    raw = (demo / "mr_brain.nrrd").read_bytes()
    (tmp_path / "truncated.nrrd").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(ValueError, match="truncated.nrrd"):
        scene.add_volume_from_file(str(tmp_path / "truncated.nrrd"))
    with pytest.raises(ValueError, match="sequence"):
        scene.add_volume_from_file(str(demo / "lv_cine.nrrd"))
    assert len(scene) == 0


def test_scene_save_and_load(tmp_path, demo):
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"), kind="time")
    mesh = scene.add_mesh_from_file(str(demo / "lv_cine_start_sphere.obj"))
    mesh.display.color = (0.1, 0.2, 0.3)
    scene.set_sequence_mesh(cine, mesh, item=3)
    assert cine.mesh(3).id == mesh.id
    assert all(cine.mesh(i) is not None for i in range(len(cine)))
    assert len({cine.mesh(i).id for i in range(len(cine))}) == 25
    cine.current_item = 3
    scene.save(str(tmp_path / "study.mseg"))

    loaded = meshseg.Scene.load(str(tmp_path / "study.mseg"))
    assert len(loaded) == len(scene)
    v2 = loaded.get_node(vol.id)
    np.testing.assert_array_equal(v2.array, vol.array)
    assert v2.component_type == "short"
    c2 = loaded.get_node(cine.id)
    assert isinstance(c2, meshseg.VolumeSequenceNode)
    assert len(c2) == 25 and c2.current_item == 3
    np.testing.assert_array_equal(c2.mesh(3).vertices, mesh.vertices)
    assert c2.mesh(3).display.color == pytest.approx((0.1, 0.2, 0.3))
    assert [n.id for n in loaded.nodes_by_class("vtkMRMLMeshNode")] == \
        [n.id for n in scene.nodes_by_class("vtkMRMLMeshNode")]


def test_removing_a_referenced_node_is_refused(demo):
    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"))
    with pytest.raises(ValueError, match="referenced"):
        scene.remove_node(cine[0])
    scene.remove_node(cine)
    scene.remove_node(scene.nodes[0])
    assert len(scene) == 24
