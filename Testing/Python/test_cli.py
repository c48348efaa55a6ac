"""The meshseg command: info, demo-data, convert, --help, and one clear error line on bad input."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

CLI = os.environ["MESHSEG_CLI"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)


def test_help_for_every_subcommand():
    top = run("--help")
    assert top.returncode == 0
    for sub in ("info", "demo-data", "convert", "replay", "track", "edges", "metrics", "labelmap",
                "mesh-from-labelmap"):
        assert sub in top.stdout
        r = run(sub, "--help")
        assert r.returncode == 0 and r.stdout.startswith("usage: meshseg " + sub)
    assert run().returncode == 2
    assert run("frobnicate").returncode == 2


def test_info_volume_and_mesh(demo):
    r = run("info", str(demo / "lv_cine.nrrd"), "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["volumes"] == 25 and info["size"] == [96, 96, 10]
    assert info["spacing"] == pytest.approx([1.5, 1.5, 11.0])
    r = run("info", str(demo / "mr_brain_structure_a.vtk"), "--json")
    info = json.loads(r.stdout)
    assert info["vertices"] == 10242 and info["faces"] == 20480
    assert info["closed"] and info["manifold"] and info["self_intersections"] == 0
    text = run("info", str(demo / "mr_brain.nrrd")).stdout
    assert "128 x 128 x 48" in text and "short" in text


def test_info_counts_self_intersections(tmp_path):
    # Two interpenetrating tetrahedra in one file.
    tet = "v 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 4\nv 1 1 1\nv 5 1 1\nv 1 5 1\nv 1 1 5\n"
    faces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\nf 5 7 6\nf 5 6 8\nf 6 7 8\nf 5 8 7\n"
    (tmp_path / "two.obj").write_text(tet + faces)
    info = json.loads(run("info", str(tmp_path / "two.obj"), "--json").stdout)
    assert info["self_intersections"] > 0


def test_convert_between_formats(tmp_path, demo):
    out = tmp_path / "sphere.stl"
    r = run("convert", str(demo / "mr_brain_start_sphere.obj"), str(out))
    assert r.returncode == 0, r.stderr
    info = json.loads(run("info", str(out), "--json").stdout)
    assert info["vertices"] == 10242 and info["closed"]


def test_demo_data_is_deterministic(tmp_path, demo):
    r = run("demo-data", str(tmp_path / "again"))
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in demo.iterdir())
    assert names == sorted(p.name for p in (tmp_path / "again").iterdir())
    for name in names:
        assert (demo / name).read_bytes() == (tmp_path / "again" / name).read_bytes(), name


@pytest.mark.parametrize("args", [
    ("info", "/nonexistent.nrrd"),
    ("convert", "/nonexistent.obj", "/tmp/x.obj"),
    ("info", "GARBAGE"),
])
def test_bad_input_gives_one_error_line(tmp_path, args):
    args = [a.replace("GARBAGE", str(tmp_path / "g.obj")) for a in args]
    (tmp_path / "g.obj").write_text("v 0 0 0\nf 1 2 3\n")
    r = run(*args)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("meshseg: error: ")


def test_readme_example_script(tmp_path, demo):
    script = pathlib.Path(__file__).parents[2] / "docs" / "examples" / "demo_scene.py"
    r = subprocess.run([sys.executable, str(script), str(demo), str(tmp_path)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "25 time points" in r.stdout
    assert (tmp_path / "lv_cine.mseg").is_file()


def test_replay_propagates_over_a_sequence_as_the_logic_does(tmp_path, demo):
    import numpy as np
    import meshseg

    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"), kind="time")
    sphere = scene.add_mesh_from_file(str(demo / "lv_cine_start_sphere.obj"))
    logic = meshseg.Logic(scene)
    logic.set_active(sphere, cine, 0)
    k = int(round(cine[0].physical_to_index(sphere.vertices.mean(axis=0))[2]))
    logic.start_recording()
    outline = max(logic.slice_cut(2, k), key=len)
    press = outline[np.argmax(outline[:, 0])]
    logic.deform(2, k, press=tuple(press), release=tuple(press + (3, 0, 0)), kernel_size=12)
    logic.translate((0, 1, 0))
    ops = logic.stop_recording()
    (tmp_path / "ops.json").write_text(json.dumps(ops))
    logic.propagate(ops, weighted=True, threads=1)
    r = run("replay", str(tmp_path / "ops.json"), "--sequence", str(demo / "lv_cine.nrrd"),
            "--mesh", str(demo / "lv_cine_start_sphere.obj"), "--out", str(tmp_path / "items"),
            "--weighted", "--threads", "2")
    assert r.returncode == 0, r.stderr
    for item in (0, 1, 5, 24):
        replayed = scene.add_mesh_from_file(str(tmp_path / "items" / f"item_{item}.obj"))
        np.testing.assert_allclose(replayed.vertices, logic.mesh_of(item).vertices, rtol=0, atol=1e-12)
    r = run("replay", str(tmp_path / "ops.json"), "--sequence", str(demo / "lv_cine.nrrd"),
            "--volume", str(demo / "mr_brain.nrrd"), "--mesh", str(demo / "lv_cine_start_sphere.obj"),
            "--out", str(tmp_path / "x"))
    assert r.returncode == 2
    (tmp_path / "bad.json").write_text('[{"type": "explode"}]')
    r = run("replay", str(tmp_path / "bad.json"), "--sequence", str(demo / "lv_cine.nrrd"),
            "--mesh", str(demo / "lv_cine_start_sphere.obj"), "--out", str(tmp_path / "y"))
    assert r.returncode == 1 and "unknown operation type 'explode'" in r.stderr


def test_track_carries_the_mesh_along_the_motion_as_the_logic_does(tmp_path, demo):
    import numpy as np
    import meshseg

    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(demo / "lv_cine.nrrd"), kind="time")
    labels = scene.add_volume_sequence_from_file(str(demo / "lv_cine_labels.nrrd"))
    cavity = scene.add_mesh_from_file(str(demo / "lv_cine_lv_cavity_t00.vtk"))
    logic = meshseg.Logic(scene)
    logic.set_active(cavity, cine, 0)
    result = logic.track_mesh(threads=1)
    assert result["items"] == list(range(1, len(cine))) and max(result["largest_move"]) > 2.0
    r = run("track", "--sequence", str(demo / "lv_cine.nrrd"), "--mesh", str(demo / "lv_cine_lv_cavity_t00.vtk"),
            "--out", str(tmp_path / "items"), "--threads", "2")
    assert r.returncode == 0, r.stderr
    systole = len(cine) // 2
    truth = (labels[systole].array == 1).astype(np.uint8)
    tracked = scene.add_mesh_from_file(str(tmp_path / "items" / f"item_{systole}.obj"))
    np.testing.assert_allclose(tracked.vertices, logic.mesh_of(systole).vertices, rtol=0, atol=1e-9)
    dice_tracked = meshseg.metrics.dice(meshseg.labelmap.from_mesh(tracked, cine[systole]), truth)
    dice_copy = meshseg.metrics.dice(meshseg.labelmap.from_mesh(cavity, cine[systole]), truth)
    assert dice_tracked > dice_copy + 0.05, (dice_tracked, dice_copy)
    r = run("track", "--sequence", str(demo / "lv_cine.nrrd"), "--mesh", str(demo / "lv_cine_lv_cavity_t00.vtk"),
            "--out", str(tmp_path / "y"), "--item", "99")
    assert r.returncode == 1 and "no item 99" in r.stderr


def test_replay_applies_recorded_operations(tmp_path, demo):
    import meshseg

    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    mesh = scene.add_mesh_from_file(str(demo / "mr_brain_start_sphere.obj"))
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, vol)
    logic.start_recording()
    logic.translate((0.5, 0.0, 0.0))
    centre = mesh.vertices.mean(axis=0)
    logic.deform(2, 27, press=(centre[0] + 8.0, centre[1], 7.0), release=(centre[0] + 11.0, centre[1], 7.0),
                 kernel_size=6.0, method="normals")
    ops = logic.stop_recording()
    (tmp_path / "ops.json").write_text(json.dumps(ops))
    r = run("replay", str(tmp_path / "ops.json"), "--volume", str(demo / "mr_brain.nrrd"),
            "--mesh", str(demo / "mr_brain_start_sphere.obj"), "--out", str(tmp_path / "out.obj"))
    assert r.returncode == 0, r.stderr
    assert "Deform (normals, k=6 mm) at axial slice 27" in r.stdout
    replayed = scene.add_mesh_from_file(str(tmp_path / "out.obj"))
    import numpy as np
    np.testing.assert_array_equal(replayed.vertices, mesh.vertices)
    (tmp_path / "bad.json").write_text('[{"type": "deform", "slice_axis": 2, "slice_index": 99}]')
    r = run("replay", str(tmp_path / "bad.json"), "--volume", str(demo / "mr_brain.nrrd"),
            "--mesh", str(demo / "mr_brain_start_sphere.obj"), "--out", str(tmp_path / "bad.obj"))
    assert r.returncode == 1 and r.stderr.startswith("meshseg: error: operation 0")
    assert not (tmp_path / "bad.obj").exists()


def test_edges_writes_an_edge_map(tmp_path, demo):
    out = tmp_path / "tumour.edges"
    r = run("edges", str(demo / "mr_brain.nrrd"), "--mesh", str(demo / "mr_brain_tumour.vtk"), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "edge voxels" in r.stdout and out.stat().st_size > 1000
    r = run("edges", str(demo / "mr_brain.nrrd"), "--mesh", str(demo / "mr_brain_tumour.vtk"), "--sigma", "-1",
            "--out", str(out))
    assert r.returncode == 1 and "sigma" in r.stderr


def test_metrics_prints_the_quality_figures(demo):
    r = run("metrics", str(demo / "mr_brain_start_sphere.obj"), "--json")
    assert r.returncode == 0, r.stderr
    quality = json.loads(r.stdout)["quality"]
    assert set(quality) == {"smoothness", "gaussian_curvature", "mean_curvature", "min_angle_deg"}
    assert quality["min_angle_deg"]["max"] <= 60.0 + 1e-9
    r = run("metrics", str(demo / "mr_brain_start_sphere.obj"))
    assert r.returncode == 0 and "mean_curvature" in r.stdout and "1/mm" in r.stdout
    r = run("metrics", str(demo / "mr_brain_start_sphere.obj"), "--reference", str(demo / "mr_brain_tumour.vtk"),
            "--json")
    assert r.returncode == 0, r.stderr
    figures = json.loads(r.stdout)
    assert 0.0 < figures["dice"] < 1.0 and figures["hausdorff"] >= figures["hd95"] > 0.0


def test_labelmaps_to_meshes_and_back(demo, tmp_path):
    labels = demo / "mr_brain_labels.nrrd"
    r = run("mesh-from-labelmap", str(labels), "--out", str(tmp_path / "one.obj"))
    assert r.returncode == 1 and "3 labels" in r.stderr             # which one, then
    r = run("mesh-from-labelmap", str(labels), "--label", "3", "--out", str(tmp_path / "tumour.obj"))
    assert r.returncode == 0, r.stderr
    info = json.loads(run("info", str(tmp_path / "tumour.obj"), "--json").stdout)
    assert info["closed"] and info["manifold"] and info["self_intersections"] == 0
    r = run("mesh-from-labelmap", str(labels), "--all", "--out", str(tmp_path / "all"))
    assert r.returncode == 0, r.stderr
    meshes = sorted((tmp_path / "all").glob("label_*.obj"))
    assert [m.name for m in meshes] == ["label_1.obj", "label_2.obj", "label_3.obj"]
    r = run("mesh-from-labelmap", str(labels), "--label", "9", "--out", str(tmp_path / "none.obj"))
    assert r.returncode == 1 and "label 9" in r.stderr and not (tmp_path / "none.obj").exists()
    assert run("mesh-from-labelmap", str(labels), "--label", "1", "--all", "--out", "x.obj").returncode == 2

    back = tmp_path / "back.nrrd"
    r = run("labelmap", *map(str, meshes), "--reference", str(demo / "mr_brain.nrrd"), "--out", str(back))
    assert r.returncode == 0 and "unsigned_char" in r.stdout, r.stderr
    r = run("metrics", "--labelmap", str(back), "--reference-labelmap", str(labels), "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["dice"] > 0.95                        # every label together
    r = run("labelmap", str(meshes[0]), "--reference", str(demo / "mr_brain.nrrd"), "--values", "1,2",
            "--out", str(back))
    assert r.returncode == 2
