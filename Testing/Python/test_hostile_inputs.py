"""Hostile and broken inputs (issue: reliability and security): every case gives a clear error of
the documented type, does not crash, and leaves the scene and the files on disk as they were."""
import os
import shutil
import stat
import struct
import subprocess
import sys

import numpy as np
import pytest

import meshseg

CLI = os.environ["MESHSEG_CLI"]


def run_python(code, tmp_path):
    """Run code in a fresh interpreter: a crash shows as a negative return code, not a dead test."""
    return subprocess.run([sys.executable, "-c", "import meshseg\n" + code], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)


@pytest.fixture
def scene_folder(tmp_path, demo):
    """A saved scene (volume, mesh, display) and its text."""
    scene = meshseg.Scene()
    scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    scene.add_mesh_from_file(str(demo / "mr_brain_start_sphere.obj"))
    folder = tmp_path / "scene"
    folder.mkdir()
    scene.save(str(folder / "s.mrml"))
    return folder, (folder / "s.mrml").read_text()


def edited_scene(folder, text, old, new, name="edited.mrml"):
    assert old in text
    (folder / name).write_text(text.replace(old, new))
    return str(folder / name)


def test_deeply_nested_scene_file_is_refused_without_crashing(tmp_path):
    deep = tmp_path / "deep.mrml"
    deep.write_text('<MeshSegScene version="1">' + "<a>" * 150000 + "</a>" * 150000 + "</MeshSegScene>")
    result = run_python(f"meshseg.Scene.load({str(deep)!r})", tmp_path)
    assert result.returncode == 1, result.stderr
    assert "DataError" in result.stderr and "nests its elements more than" in result.stderr


def test_deeply_nested_operations_json_is_refused_by_replay(tmp_path, demo):
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 60000 + "]" * 60000)
    result = subprocess.run([CLI, "replay", str(deep), "--volume", str(demo / "mr_brain.nrrd"), "--mesh",
                             str(demo / "mr_brain_start_sphere.obj"), "--out", str(tmp_path / "out.obj")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1
    assert result.stderr.count("\n") == 1 and "nested more than" in result.stderr
    assert not (tmp_path / "out.obj").exists()


@pytest.mark.parametrize("number", ["1e999", "-1e999"])
def test_operations_json_with_an_infinite_number_is_refused(tmp_path, demo, number):
    ops = tmp_path / "ops.json"
    ops.write_text('[{"type": "translate", "vector": [%s, 0, 0]}]' % number)
    result = subprocess.run([CLI, "replay", str(ops), "--volume", str(demo / "mr_brain.nrrd"), "--mesh",
                             str(demo / "mr_brain_start_sphere.obj"), "--out", str(tmp_path / "out.obj")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1 and result.stderr.startswith("meshseg: error:")
    assert not (tmp_path / "out.obj").exists()


@pytest.mark.parametrize("data_path", ["../outside/x.vtp", "/etc/passwd", "inner/../../outside/x.vtp", "link.vtp"])
def test_scene_data_paths_must_stay_inside_the_scene_folder(scene_folder, data_path):
    folder, text = scene_folder
    outside = folder.parent / "outside"
    outside.mkdir(exist_ok=True)
    shutil.copy(folder / "s.Mesh1.vtp", outside / "x.vtp")
    if data_path == "link.vtp":
        os.symlink(outside / "x.vtp", folder / "link.vtp")
    path = edited_scene(folder, text, 'fileName="s.Mesh1.vtp"', f'fileName="{data_path}"')
    with pytest.raises(meshseg.DataError, match="not inside the scene's folder"):
        meshseg.Scene.load(path)


@pytest.mark.parametrize("old, new, message", [
    ('opacity="1"', 'opacity="abc"', "opacity must be 1 finite number"),
    ('opacity="1"', 'opacity="inf"', "opacity must be 1 finite number"),
    ('color="1 0.3 0.75"', 'color="nan inf -5"', "color must be 3 finite numbers"),
    ('color="1 0.3 0.75"', 'color="1 0.8"', "color must be 3 finite numbers"),
    ('color="1 0.3 0.75"', 'color="1 0.8 7"', "colour components must be in"),
    ('visibility3D="1"', 'visibility3D="0.5"', "must be an integer"),
    ('displayNodeID="MeshDisplay1"', 'displayNodeID="Volume1"', "not a mesh display node"),
])
def test_scene_attributes_are_validated(scene_folder, old, new, message):
    folder, text = scene_folder
    with pytest.raises(meshseg.DataError, match=message):
        meshseg.Scene.load(edited_scene(folder, text, old, new))


def test_sequence_current_item_must_be_an_integer(tmp_path, demo):
    scene = meshseg.Scene()
    scene.add_volume_sequence_from_file(str(demo / "multimodal.nrrd"))
    scene.save(str(tmp_path / "s.mrml"))
    text = (tmp_path / "s.mrml").read_text()
    assert 'currentItem="0"' in text
    (tmp_path / "bad.mrml").write_text(text.replace('currentItem="0"', 'currentItem="abc"'))
    with pytest.raises(meshseg.DataError, match="currentItem must be 1 finite number"):
        meshseg.Scene.load(str(tmp_path / "bad.mrml"))


def nrrd(path, sizes, values=None):
    header = (f"NRRD0004\ntype: float\ndimension: 3\nsizes: {sizes}\nspacings: 1 1 1\nencoding: raw\n"
              "endian: little\n\n").encode()
    path.write_bytes(header + (struct.pack(f"<{len(values)}f", *values) if values is not None else b"\0" * 64))
    return str(path)


def test_a_volume_with_a_nan_voxel_is_refused_and_the_scene_is_unchanged(tmp_path, demo):
    scene = meshseg.Scene()
    scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    before = len(scene.nodes)
    values = [1.0] * 64
    values[21] = float("nan")
    with pytest.raises(meshseg.DataError, match=r"1 voxel is not a finite number .* index \(1, 1, 1\)"):
        scene.add_volume_from_file(nrrd(tmp_path / "nan.nrrd", "4 4 4", values))
    values[22] = float("inf")
    with pytest.raises(meshseg.DataError, match="2 voxels are not a finite number"):
        scene.add_volume_from_file(nrrd(tmp_path / "inf.nrrd", "4 4 4", values))
    assert len(scene.nodes) == before


def test_absurd_declared_sizes_are_refused_before_allocating(tmp_path):
    with pytest.raises(meshseg.DataError, match="more than the allocation limit"):
        meshseg.Scene().add_volume_from_file(nrrd(tmp_path / "huge.nrrd", "100000 100000 100000"))
    legacy = tmp_path / "huge.vtk"
    legacy.write_text("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000 float\n0 0 0\n")
    with pytest.raises(meshseg.DataError, match="declares 1000000000 points, more than the file holds"):
        meshseg.Scene().add_mesh_from_file(str(legacy))


def peak_memory_of(command):
    """Run a command; its return code and its peak resident memory in MB (os.wait4: this child only)."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    process.stderr.close()
    return os.waitstatus_to_exitcode(status), usage.ru_maxrss / 1024.0


def test_a_long_binary_run_without_line_breaks_is_not_read_into_memory(tmp_path):
    # A binary legacy file: one triangle, then 64 MB without a line break. The size check reads
    # the file line by line; a whole-line read held the 64 MB run in memory at once.
    header = b"# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n"
    points = struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    polygons = b"\nPOLYGONS 1 4\n" + struct.pack(">4i", 3, 0, 1, 2) + b"\n"
    clean, padded = tmp_path / "clean.vtk", tmp_path / "padded.vtk"
    clean.write_bytes(header + points + polygons)
    with open(padded, "wb") as out:
        out.write(header + points + polygons)
        for _ in range(64):
            out.write(b"x" * (1 << 20))
    code, clean_peak = peak_memory_of([CLI, "info", str(clean)])
    assert code == 0
    code, padded_peak = peak_memory_of([CLI, "info", str(padded)])
    assert code == 1  # VTK's reader does not know the trailing bytes: a clear error
    assert padded_peak - clean_peak < 16, (clean_peak, padded_peak)


def test_the_allocation_limit_can_be_set_from_python_and_the_command_line(tmp_path, demo):
    volume = str(demo / "mr_brain.nrrd")  # 128 x 128 x 48 voxels: 3 MB as float
    default = meshseg.allocation_limit()
    assert default > 1 << 30
    try:
        meshseg.set_allocation_limit(1 << 20)
        assert meshseg.allocation_limit() == 1 << 20
        scene = meshseg.Scene()
        with pytest.raises(meshseg.DataError, match="would need 3 MB, more than the allocation limit of 1 MB"):
            scene.add_volume_from_file(volume)
        assert scene.nodes == []
        with pytest.raises(ValueError, match="must be positive"):
            meshseg.set_allocation_limit(0)
    finally:
        meshseg.set_allocation_limit(default)
    meshseg.Scene().add_volume_from_file(volume)
    refused = subprocess.run([CLI, "--allocation-limit", "1", "info", volume], capture_output=True, text=True)
    assert refused.returncode == 1 and "more than the allocation limit of 1 MB" in refused.stderr
    assert subprocess.run([CLI, "--allocation-limit", "64", "info", volume], capture_output=True).returncode == 0
    for bad in ("0", "abc", "nan", "-5"):
        result = subprocess.run([CLI, "--allocation-limit", bad, "info", volume], capture_output=True, text=True)
        assert result.returncode == 2 and "--allocation-limit needs" in result.stderr, (bad, result.stderr)


def test_mesh_data_shorter_than_declared_is_an_error_with_one_clean_line(tmp_path):
    legacy = tmp_path / "short.vtk"
    legacy.write_text("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0\n"
                      "POLYGONS 1 4\n3 0 1 2\n")
    with pytest.raises(meshseg.DataError, match="Possible mismatch of datasize"):
        meshseg.Scene().add_mesh_from_file(str(legacy))
    broken = tmp_path / "broken.vtp"
    broken.write_text("<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='3'>")
    for path in (legacy, broken):
        result = subprocess.run([CLI, "info", str(path)], capture_output=True, text=True, timeout=60)
        assert result.returncode == 1
        assert result.stderr.count("\n") == 1 and result.stderr.startswith("meshseg: error:"), result.stderr
        assert "\x1b[" not in result.stderr  # none of VTK's coloured log lines


def test_volume_errors_are_one_clean_line(tmp_path):
    (tmp_path / "bad.nrrd").write_bytes(b"NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4\nspacings: 1 1 1\n\n")
    result = subprocess.run([CLI, "info", str(tmp_path / "bad.nrrd")], capture_output=True, text=True, timeout=60)
    assert result.returncode == 1 and result.stderr.count("\n") == 1
    assert "itk::ERROR" not in result.stderr and "(0x" not in result.stderr
    assert "parsed 2 values, but dimension is 3" in result.stderr


@pytest.fixture
def editing(demo):
    scene = meshseg.Scene()
    volume = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    mesh = scene.add_mesh_from_file(str(demo / "mr_brain_start_sphere.obj"))
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, volume)
    return volume, mesh, logic


def test_a_drag_to_an_absurd_drop_point_is_refused_at_once(editing):
    volume, mesh, logic = editing
    before, steps = mesh.vertices, len(logic.history())
    k = int(round(volume.physical_to_index(tuple(mesh.vertices.mean(axis=0)))[2]))
    press = logic.slice_cut(2, k)[0][0]
    for release in ((1e300, 0.0, 0.0), (press[0] + 5000.0, press[1], press[2])):
        with pytest.raises(ValueError, match="a drag reaches at most"):
            logic.deform(2, k, tuple(press), release, 5.0)
    assert np.array_equal(mesh.vertices, before) and len(logic.history()) == steps


def test_operations_that_would_make_the_mesh_infinite_are_refused(editing):
    _, mesh, logic = editing
    logic.scale(1e300)
    after_first = mesh.vertices
    steps = len(logic.history())
    with pytest.raises(RuntimeError, match="non-finite"):
        logic.scale(1e300)
    logic.translate((1e308, 0.0, 0.0))
    after_translation = mesh.vertices
    with pytest.raises(RuntimeError, match="non-finite"):
        logic.translate((1e308, 0.0, 0.0))
    assert np.array_equal(mesh.vertices, after_translation) and len(logic.history()) == steps + 1
    assert not np.array_equal(after_first, after_translation)


def test_saving_keeps_the_file_mode_and_follows_symbolic_links(tmp_path, demo):
    mesh = meshseg.Scene().add_mesh_from_file(str(demo / "mr_brain_start_sphere.obj"))
    private = tmp_path / "private.vtp"
    private.write_text("old")
    private.chmod(0o600)
    mesh.save(str(private))
    assert stat.S_IMODE(private.stat().st_mode) == 0o600
    target = tmp_path / "real" / "target.obj"
    target.parent.mkdir()
    target.write_text("old")
    os.symlink(target, tmp_path / "link.obj")
    mesh.save(str(tmp_path / "link.obj"))
    assert (tmp_path / "link.obj").is_symlink()
    assert len(meshseg.Scene().add_mesh_from_file(str(target)).vertices) == len(mesh.vertices)
    assert sorted(p.name for p in tmp_path.rglob(".*tmp*")) == []


def run_on_a_small_disk(mount, size, code):
    """Run code in a fresh interpreter with a private tmpfs of `size` mounted at `mount`
    (unshare -m, as root in CI); it must print "ok"."""
    assert os.geteuid() == 0 and shutil.which("unshare"), "the full-disk tests need root and unshare (as in CI)"
    mount.mkdir()
    result = subprocess.run(["unshare", "-m", "sh", "-c",
                             f"mount -t tmpfs -o size={size} tmpfs {mount} && {sys.executable} -c \"$0\"", code],
                            capture_output=True, text=True, timeout=300, env=os.environ)
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr


def test_a_full_disk_leaves_the_previous_file_intact_and_no_temporary_files(tmp_path):
    """A private 200 KB tmpfs (unshare -m, as root in CI): every format's save fails with OSError
    naming the file; the small mesh saved before is still there and loads."""
    mount = tmp_path / "disk"
    code = f"""
import os, meshseg
small = meshseg.Scene().add_icosphere(center=(0, 0, 0), radius=5, subdivisions=3)
big = meshseg.Scene().add_icosphere(center=(0, 0, 0), radius=5, subdivisions=6)
for ext in ("vtp", "vtk", "stl", "obj", "ply", "off"):
    path = {str(mount)!r} + "/mesh." + ext
    small.save(path)
    try:
        big.save(path)
        raise SystemExit("saved " + ext + " onto a full disk")
    except OSError as error:
        assert ("mesh." + ext) in str(error) and ".tmp" not in str(error), error
    assert len(meshseg.Scene().add_mesh_from_file(path).vertices) == len(small.vertices), ext
    os.remove(path)
assert os.listdir({str(mount)!r}) == [], os.listdir({str(mount)!r})
print("ok")
"""
    run_on_a_small_disk(mount, "200k", code)


def test_a_scene_save_that_fails_half_way_leaves_the_previous_scene_complete(tmp_path):
    """On a 600 KB tmpfs: a scene of one small mesh is saved; the mesh is moved and a second mesh
    too big for the disk is added, and the save fails after writing the moved mesh. The scene file
    on disk still loads with its one mesh as it was saved, and nothing of the failed save is left."""
    mount = tmp_path / "disk"
    code = f"""
import os, meshseg
folder = {str(mount)!r}
scene = meshseg.Scene()
small = scene.add_icosphere(center=(0, 0, 0), radius=5, subdivisions=3)
scene.save(folder + "/s.mrml")
saved = small.vertices
before = sorted(os.listdir(folder))
small.set_vertices(saved + 1.0)  # the new save writes this mesh's data first, then fails on the next
scene.add_icosphere(center=(20, 0, 0), radius=5, subdivisions=7)
try:
    scene.save(folder + "/s.mrml")
    raise SystemExit("saved onto a full disk")
except OSError:
    pass
assert sorted(os.listdir(folder)) == before, (before, os.listdir(folder))
meshes = [n for n in meshseg.Scene.load(folder + "/s.mrml").nodes if hasattr(n, "n_faces")]
assert len(meshes) == 1 and (meshes[0].vertices == saved).all(), "the old scene file must see its own data"
print("ok")
"""
    run_on_a_small_disk(mount, "600k", code)


def test_a_scene_save_killed_at_any_moment_leaves_a_loadable_scene(tmp_path):
    """A child saves a 1.3M-triangle scene over and over and is killed with SIGKILL at random
    moments; each time the scene on disk loads, with all its nodes. What killed saves leave (their
    temporary files, data files no scene file names) goes with the next save; the user's own files
    beside the scene stay."""
    code = f"""
import sys, meshseg
scene = meshseg.Scene()
scene.add_icosphere(center=(0, 0, 0), radius=5, subdivisions=3)
scene.add_icosphere(center=(20, 0, 0), radius=5, subdivisions=7)
scene.save({str(tmp_path / 's.mrml')!r})
print("saved", flush=True)
while True:
    scene.save({str(tmp_path / 's.mrml')!r})
"""
    rng = np.random.default_rng(7)
    for attempt in range(4):
        child = subprocess.Popen([sys.executable, "-c", "import meshseg\n" + code], stdout=subprocess.PIPE, text=True)
        assert child.stdout.readline().strip() == "saved"
        try:
            child.wait(timeout=float(rng.uniform(0.05, 1.5)))
        except subprocess.TimeoutExpired:
            child.kill()
        child.wait()
        assert child.returncode == -9
        loaded = meshseg.Scene.load(str(tmp_path / "s.mrml"))
        meshes = [n for n in loaded.nodes if hasattr(n, "n_faces")]
        assert sorted(m.n_faces for m in meshes) == [1280, 327680]
    # Leftovers as a kill leaves them, whatever the moments above hit: the temporary file of a
    # process that is gone and a data file of a generation no scene file names.
    dead = subprocess.Popen(["true"])
    dead.wait()
    (tmp_path / f".s.mrml.tmp{dead.pid}-0.mrml").write_text("<MeshSegScene")
    (tmp_path / f".s.Mesh1.123.vtp.tmp{dead.pid}-3.vtp").write_text("<VTKFile")
    (tmp_path / "s.Mesh1.123456.vtp").write_text("<VTKFile")
    mine = ["s.notes.txt", "s.Mesh1.backup.vtp", "s.Mesh1.vtp.orig", "t.Mesh1.123.vtp"]
    for name in mine:
        (tmp_path / name).write_text("the user's")
    loaded.save(str(tmp_path / "s.mrml"))
    named = {line.split('fileName="')[1].split('"')[0] for line in (tmp_path / "s.mrml").read_text().split("<")
             if 'fileName="' in line}
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["s.mrml", *named, *mine])
