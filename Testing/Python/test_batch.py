"""The batch runner (meshseg.batch, `meshseg batch`; docs/batch.md) on a generated cohort of 12 phantom
studies (batch_cohort.py: varied shapes, shifts, noise and voxel sizes; 3D corrections replayed, time
series tracked, two of them one task per time point): a 2-worker local cluster against a serial run
byte for byte, a worker killed in the middle, a corrupt study, wrong manifests, Ctrl+C and resume.
The written meshes and segmentations are checked by code independent of the project's."""

import hashlib
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import meshseg
import meshseg.batch
from batch_cohort import make_cohort
from independent_geometry import manifold_report
from independent_nrrd import read_nrrd
from triangle_oracle import intersecting_pairs

STUDIES = 12
# 8 studies in 3D (mesh, labelmap, .seg.nrrd, metrics) and 4 time series of 3 points (mesh, labelmap,
# metrics for each point)
EXPECTED_OUTPUTS = 8 * 4 + 4 * 3 * 3


def outputs_of(folder):
    """{relative path: bytes} of every output file (not the runner's records and reports)."""
    folder = pathlib.Path(folder)
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and ".batch" not in p.parts and not p.name.startswith("report.")}


def leftovers(folder):
    """Partial folders and temporary files, which no finished run may leave."""
    folder = pathlib.Path(folder)
    return [str(p) for p in folder.rglob("*") if ".partial" in p.parts or p.name.endswith((".tmp", ".partial"))
            or ".tmp" in p.name]


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    return make_cohort(str(tmp_path_factory.mktemp("cohort")), studies=STUDIES)


@pytest.fixture(scope="module")
def serial(cohort, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    report = meshseg.batch.run(cohort, out, workers=0, progress=False)
    return out, report


def test_the_serial_run_writes_valid_segmentations_with_their_checksums(serial):
    out, report = serial
    assert report["counts"] == {"complete": STUDIES, "skipped": 0, "failed": 0, "interrupted": 0}
    files = outputs_of(out)
    assert len(files) == EXPECTED_OUTPUTS
    listed = {f"{s['id']}/{name}": digest for s in report["studies"] for name, digest in s["outputs"].items()}
    assert sorted(listed) == sorted(files)
    for name, data in files.items():
        assert hashlib.sha256(data).hexdigest() == listed[name], name
    for name in files:
        path = os.path.join(out, name)
        if name.endswith(".vtk"):  # checked with independent code: closed, manifold, finite, no crossings
            mesh = meshseg.Scene().add_mesh_from_file(path)
            check = manifold_report(mesh.vertices, mesh.faces)
            assert check["closed"] and check["oriented"] and check["manifold_vertices"] and check["finite"], name
            assert len(intersecting_pairs(mesh.vertices, mesh.faces)) == 0, name
        elif name.endswith(".seg.nrrd"):  # a segmentation 3D Slicer reads: one segment with voxels
            _, keys, voxels = read_nrrd(path)
            assert keys["Segment0_ID"] and np.count_nonzero(voxels) > 1000, name
    for study in report["studies"]:
        for item, figures in study["metrics"].items():
            assert figures["self_intersections"] == 0
            assert figures["dice"] > (0.9 if study["id"] >= "study08" else 0.5), (study["id"], item, figures)


def test_a_written_mesh_is_checked_against_the_mesh_in_memory(tmp_path):
    scene = meshseg.Scene()
    mesh = scene.add_icosphere(center=(1.0, 2.0, 3.0), radius=7.3, subdivisions=3)
    for extension in ("vtk", "vtp", "ply", "obj", "off"):  # the formats that keep doubles exactly
        path = str(tmp_path / f"mesh.{extension}")
        mesh.save(path)
        assert mesh.difference_to_file(path) == "", extension
    mesh.save(str(tmp_path / "mesh.stl"))
    assert "single precision" in mesh.difference_to_file(str(tmp_path / "mesh.stl"))
    moved = mesh.vertices
    moved[17, 0] = np.nextafter(moved[17, 0], np.inf)  # one vertex one ulp away
    other = scene.add_icosphere(center=(1.0, 2.0, 3.0), radius=7.3, subdivisions=3)
    other.set_vertices(moved)
    other.save(str(tmp_path / "other.vtk"))
    assert mesh.difference_to_file(str(tmp_path / "other.vtk")) == "vertex 17 differs"
    scene.add_icosphere(subdivisions=2).save(str(tmp_path / "smaller.vtk"))
    assert "vertices instead of" in mesh.difference_to_file(str(tmp_path / "smaller.vtk"))


def test_two_workers_give_the_serial_outputs_byte_for_byte(cohort, serial, tmp_path):
    report = meshseg.batch.run(cohort, tmp_path, workers=2, progress=False)
    assert report["counts"]["complete"] == STUDIES
    assert report["executor"]["workers"] == 2 and report["threads_per_task"] >= 1
    assert outputs_of(tmp_path) == outputs_of(serial[0])
    assert leftovers(tmp_path) == []


def _first_started_attempt(out, prefix, timeout=60):
    """(task folder, pid) of the first attempt of a task whose name starts with prefix."""
    runs = pathlib.Path(out) / ".batch" / "runs"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for mark in sorted(runs.glob(f"*/{prefix}*/*.started")):
            try:
                return mark.parent.name, json.loads(mark.read_text())["pid"]
            except (OSError, ValueError):
                pass  # being written
        time.sleep(0.01)
    raise AssertionError("no task started")


def test_a_killed_worker_s_task_runs_again_and_every_study_completes_once(cohort, serial, tmp_path):
    killed = {}

    def kill_a_worker():
        # study09 tracks a whole 4D sequence in one task (about a second): killed 0.3 s into it
        killed["task"], killed["pid"] = _first_started_attempt(tmp_path, "study09")
        time.sleep(0.3)
        os.kill(killed["pid"], signal.SIGKILL)

    killer = threading.Thread(target=kill_a_worker)
    killer.start()
    report = meshseg.batch.run(cohort, tmp_path, workers=2, retries=2, progress=False)
    killer.join()
    assert killed["pid"] != os.getpid()
    assert report["counts"]["complete"] == STUDIES
    tasks = {t["task"]: t for s in report["studies"] for t in s["tasks"]}
    victim = tasks[killed["task"]]
    assert victim["status"] == "complete" and victim["attempts"] == 2
    assert [a["finished"] for a in victim["retried"]["attempts"]].count("complete") == 1
    assert victim["retried"]["submissions"] == 2
    study = next(s for s in report["studies"] if s["id"] == "study09")
    assert study["retried"] == [killed["task"]]
    assert "retried: " + killed["task"] in (tmp_path / "report.md").read_text()
    # every other task ran once and completed once
    for name, task in tasks.items():
        if name != killed["task"]:
            assert task["attempts"] == 1 and task["status"] == "complete", name
    assert leftovers(tmp_path) == []
    assert outputs_of(tmp_path) == outputs_of(serial[0])


def test_a_corrupt_study_is_reported_and_the_other_eleven_complete(cohort, tmp_path):
    copy = tmp_path / "cohort"
    shutil.copytree(os.path.dirname(cohort), copy)
    corrupt = copy / "study03.nrrd"
    data = corrupt.read_bytes()
    corrupt.write_bytes(data[: len(data) // 2])  # the header promises more voxels than the file holds
    out = tmp_path / "out"
    report = meshseg.batch.run(str(copy / "manifest.json"), out, workers=2, progress=False)
    assert report["counts"] == {"complete": STUDIES - 1, "skipped": 0, "failed": 1, "interrupted": 0}
    failed = next(s for s in report["studies"] if s["status"] == "failed")
    assert failed["id"] == "study03"
    assert "study03.nrrd" in failed["error"] and failed["tasks"][0]["step"] == "load"
    assert not (out / "study03").exists() or outputs_of(out / "study03") == {}
    assert "study03 | failed" in (out / "report.md").read_text()
    assert leftovers(out) == []


def _manifest(tmp_path, cohort, change):
    with open(cohort, encoding="utf-8") as file:
        manifest = json.load(file)
    change(manifest)
    path = pathlib.Path(os.path.dirname(cohort)) / f"changed_{len(list(tmp_path.iterdir()))}.json"
    path.write_text(json.dumps(manifest))
    return str(path)


@pytest.mark.parametrize("change, message", [
    (lambda m: m["studies"][2].update(volum=m["studies"][2].pop("volume")),
     "study 'study02' (studies[2]): field 'volum' is not known"),
    (lambda m: m["studies"][4]["steps"].append({"step": "segment_everything"}),
     "study 'study04' (studies[4]).steps[4].step: 'segment_everything' is not a step"),
    (lambda m: m["studies"][9]["steps"][0].update(iterations="ten"),
     "study 'study09' (studies[9]).steps[0] (track).iterations: needs a whole number"),
    (lambda m: m["studies"][1].update(mesh="missing.vtk"),
     "study 'study01' (studies[1]).mesh: 'missing.vtk' does not exist"),
    (lambda m: m["studies"][5].update(id="study00"),
     "study 'study00' (studies[5]).id: 'study00' is used by studies[0] too"),
    (lambda m: m["studies"][0]["steps"].append({"step": "track"}),
     "study 'study00' (studies[0]).steps[4]: track needs a time series"),
    (lambda m: m.update(sudies=m.pop("studies")), "manifest: field 'sudies' is not known"),
])
def test_a_manifest_with_a_wrong_field_is_refused_before_any_work(cohort, tmp_path, change, message):
    path = _manifest(tmp_path, cohort, change)
    out = tmp_path / "out"
    with pytest.raises(meshseg.batch.ManifestError) as error:
        meshseg.batch.run(path, out, workers=2, progress=False)
    assert message in str(error.value)
    assert not out.exists()  # nothing ran, nothing was written
    command = subprocess.run([os.environ["MESHSEG_CLI"], "batch", path, "--out", str(out)], capture_output=True,
                             text=True, timeout=120)
    assert command.returncode == 2
    assert message in command.stderr and len(command.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_ctrl_c_stops_cleanly_and_the_second_run_does_only_what_was_missing(cohort, serial, tmp_path):
    out = tmp_path / "out"
    runner = subprocess.Popen([os.environ["MESHSEG_CLI"], "batch", cohort, "--out", str(out), "--workers", "2"],
                              stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(list(out.glob("*/.batch/*.json"))) < 3 and time.monotonic() < deadline and runner.poll() is None:
        time.sleep(0.02)
    runner.send_signal(signal.SIGINT)
    stdout, stderr = runner.communicate(timeout=120)
    assert runner.returncode == 130, stderr
    assert "interrupted" in stderr
    first = json.loads((out / "report.json").read_text())
    assert first["interrupted"] and first["counts"]["interrupted"] > 0, first["counts"]
    assert first["counts"]["complete"] >= 1 and first["counts"]["failed"] == 0
    assert leftovers(out) == []
    done_first = {s["id"] for s in first["studies"] if s["status"] == "complete"}
    serial_outputs = outputs_of(serial[0])
    for name, data in outputs_of(out).items():  # whatever is there is complete and right
        assert data == serial_outputs[name], name

    second = meshseg.batch.run(cohort, out, workers=2, progress=False)
    status = {s["id"]: s["status"] for s in second["studies"]}
    assert {i for i, s in status.items() if s == "skipped"} >= done_first
    assert second["counts"]["complete"] + second["counts"]["skipped"] == STUDIES
    for study in second["studies"]:  # what was complete did not run again; what was missing ran once
        ran = sum(t["attempts"] for t in study["tasks"])
        missing = sum(t["status"] != "skipped" for t in study["tasks"])
        assert ran == missing, study["id"]
        if study["id"] in done_first:
            assert ran == 0, study["id"]
    assert outputs_of(out) == serial_outputs
    third = meshseg.batch.run(cohort, out, workers=2, progress=False)
    assert third["counts"]["skipped"] == STUDIES and third["executor"]["workers"] == 0  # no cluster needed


def test_a_changed_output_is_made_again(cohort, serial, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(serial[0], out)
    (out / "study02" / "mesh.vtk").write_bytes(b"damaged")
    report = meshseg.batch.run(cohort, out, workers=0, progress=False)
    status = {s["id"]: s["status"] for s in report["studies"]}
    assert status["study02"] == "complete"
    assert [i for i, s in status.items() if s != "skipped"] == ["study02"]
    assert outputs_of(out) == outputs_of(serial[0])


def test_the_command_prints_progress_and_the_report(cohort, serial, tmp_path):
    out = tmp_path / "out"
    command = subprocess.run([os.environ["MESHSEG_CLI"], "batch", cohort, "--out", str(out), "--workers", "0"],
                             capture_output=True, text=True, timeout=300)
    assert command.returncode == 0, command.stderr
    assert f"{STUDIES}/{STUDIES} studies: {STUDIES} complete, 0 failed" in command.stderr
    assert f"{STUDIES} complete, 0 skipped, 0 failed" in command.stdout
    assert outputs_of(out) == outputs_of(serial[0])
    help_text = subprocess.run([os.environ["MESHSEG_CLI"], "batch", "--help"], capture_output=True, text=True)
    assert help_text.returncode == 0 and "--scheduler ADDRESS" in help_text.stdout


if __name__ == "__main__":
    sys.exit(pytest.main([__file__]))
