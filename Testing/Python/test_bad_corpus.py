"""Feeds every file of the bad-input corpus (Testing/Data/bad/make_bad_corpus.py) to every reader,
through Python and through `meshseg`: each gives its documented outcome (a clear error of the
documented type, or the documented warning), nothing crashes, memory does not grow over repeated
rounds, and a scene that a failed read was added to is unchanged."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

CLI = os.environ["MESHSEG_CLI"]
GENERATOR = Path(__file__).resolve().parents[1] / "Data" / "bad" / "make_bad_corpus.py"

# Run in a child process per reader, so that a crash shows as a return code instead of killing
# the test; it prints one JSON object: {file: [outcome, message]}, and the memory growth.
RUNNER = r"""
import json, sys, warnings, meshseg
corpus, reader, demo, rounds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
files = json.loads(sys.argv[5])

def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20

scene = meshseg.Scene()
volume = scene.add_volume_from_file(demo + "/mr_brain.nrrd")
mesh = scene.add_mesh_from_file(demo + "/mr_brain_start_sphere.obj")
before = (len(scene.nodes), mesh.vertices.tobytes(), volume.array.tobytes())
sequence = meshseg.Scene()
items = sequence.add_volume_sequence_from_file(demo + "/multimodal.nrrd")
sphere = sequence.add_mesh_from_file(demo + "/multimodal_start_sphere.obj")
logic = meshseg.Logic(sequence)
logic.set_active(sphere, items, item=0)

def remove_added(count):
    for node in scene.nodes[count:][::-1]:  # a mesh before its display node
        scene.remove_node(node)

def read(path):
    count = len(scene.nodes)
    if reader == "mesh":
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            scene.add_mesh_from_file(path)
        remove_added(count)
        return [str(w.message) for w in caught]
    if reader == "volume":
        scene.add_volume_from_file(path)
        remove_added(count)
        return []
    if reader == "sequence":
        scene.add_volume_sequence_from_file(path)
        remove_added(count)
        return []
    if reader == "scene":
        meshseg.Scene.load(path)
        return []
    if reader == "segmentation":
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            scene.add_segmentation_from_file(path)
        remove_added(count)
        return [str(w.message) for w in caught]
    if reader == "operations":
        try:  # Python's own parser reads the text; what it refuses never reaches the logic
            with open(path, encoding="utf-8", errors="replace") as f:
                ops = json.loads(f.read())
        except (ValueError, RecursionError) as e:
            raise ValueError("not JSON: " + str(e).splitlines()[0])
        if not isinstance(ops, list):
            raise ValueError("not a list")
        result = logic.propagate(ops, targets=[1], weighted=False)
        logic.undo()
        return result["skipped_why"]  # what a target could not apply, with the reason
    raise SystemExit("unknown reader " + reader)

outcomes, memory = {}, []
for round in range(rounds):
    for name in files:
        try:
            found = read(corpus + "/" + name)
            outcome = ["accepted", "; ".join(found)]
        except (meshseg.DataError, OSError, ValueError, RuntimeError, MemoryError, TypeError, RecursionError) as e:
            outcome = [type(e).__name__ if not isinstance(e, meshseg.DataError) else "DataError", str(e)]
            if isinstance(e, OSError) and not isinstance(e, (FileNotFoundError, PermissionError)):
                outcome[0] = "OSError"
        outcomes[name] = outcome
        if (len(scene.nodes), mesh.vertices.tobytes(), volume.array.tobytes()) != before:
            outcomes[name] = ["scene changed", ""]
    memory.append(rss_mb())
print(json.dumps({"outcomes": outcomes, "memory": memory}))
"""

READER_OF_EXTENSION = {".obj": "mesh", ".off": "mesh", ".ply": "mesh", ".stl": "mesh", ".vtk": "mesh", ".vtp": "mesh",
                       ".nrrd": "volume", ".nhdr": "volume", ".nii": "volume", ".gz": "volume", ".mha": "volume",
                       ".mrml": "scene", ".json": "operations"}
DOCUMENTED_ERRORS = {"DataError", "OSError", "FileNotFoundError", "ValueError"}


def kind_of(name):
    """The reader a corpus file is meant for: its folder for segmentation files (NRRD files that
    are also volumes), else its extension."""
    return "segmentation" if name.startswith("segmentation/") else READER_OF_EXTENSION[Path(name).suffix]


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bad")
    subprocess.run([sys.executable, str(GENERATOR), str(folder)], check=True, capture_output=True)
    return folder, json.loads((folder / "MANIFEST.json").read_text())


def clear(message):
    return ("\n" not in message.strip() and "\x1b[" not in message and "(0x" not in message and
            "std::" not in message and "itk::" not in message and message.strip() != "")


def expected_outcome(expected, outcome):
    kind, message = outcome
    if expected == "accepted":
        return kind == "accepted"
    if expected.startswith("warning: "):
        return kind == "accepted" and expected[len("warning: "):] in message
    if expected == "OSError":
        return kind in ("OSError", "FileNotFoundError")
    return kind == expected or (expected == "ValueError" and kind == "DataError")


def run_reader(corpus_folder, reader, files, demo, rounds):
    result = subprocess.run([sys.executable, "-c", "import meshseg\n" + RUNNER, str(corpus_folder), reader, str(demo),
                             str(rounds), json.dumps(files)], capture_output=True, text=True, timeout=1200)
    assert result.returncode == 0, f"reader {reader} crashed or failed ({result.returncode}): {result.stderr[-2000:]}"
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_every_corpus_file_through_every_python_reader(corpus, demo):
    folder, manifest = corpus
    tried, wrong = 0, []
    files = sorted(manifest)
    for reader in ("mesh", "volume", "sequence", "scene", "operations", "segmentation"):
        report = run_reader(folder, reader, files, demo, rounds=2)
        growth = report["memory"][-1] - report["memory"][0]
        assert growth < 30.0, f"reader {reader}: memory grew {growth:.1f} MB over repeated rounds ({report['memory']})"
        for name, outcome in report["outcomes"].items():
            tried += 1
            kind = kind_of(name)
            own = kind == reader or (kind == "volume" and reader == "sequence")
            if own:
                ok = expected_outcome(manifest[name], outcome)
            else:  # another kind's file: a documented error, or a valid file of that kind (a
                # hostile segmentation file is often a valid volume)
                ok = outcome[0] in DOCUMENTED_ERRORS or (outcome[0] == "accepted" and (
                    manifest[name] != "DataError" or kind == "segmentation"))
            if outcome[0] != "accepted":
                ok = ok and clear(outcome[1])
            if not ok:
                wrong.append(f"{reader} <- {name}: expected {manifest[name] if own else 'an error'}, got {outcome}")
    print(f"bad-input corpus: {len(manifest)} files, {tried} (reader, file) cases through Python")
    assert not wrong, "\n".join(wrong)


def test_every_corpus_file_through_the_command_line(corpus, demo):
    folder, manifest = corpus
    tried, wrong = 0, []
    for name, expected in sorted(manifest.items()):
        kind = kind_of(name)
        path = str(folder / name)
        if kind == "segmentation":
            command = [CLI, "mesh-from-labelmap", path, "--all", "--out", str(folder / "segments")]
        elif kind == "operations":
            command = [CLI, "replay", path, "--volume", str(demo / "mr_brain.nrrd"), "--mesh",
                       str(demo / "mr_brain_start_sphere.obj"), "--out", str(folder / "replayed.obj")]
        elif kind == "scene":
            continue  # the command line reads no scene files
        else:
            command = [CLI, "info", path]
        result = subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=folder)
        tried += 1
        if result.returncode < 0:
            wrong.append(f"{name}: crashed with signal {-result.returncode}")
        elif expected == "accepted" or (expected.startswith("warning: ") and kind != "operations"):
            # (an operation that propagation skips with a warning is an error when `meshseg replay`
            # applies it to the mesh it names)
            if result.returncode != 0:
                wrong.append(f"{name}: expected to be read, got {result.stderr.strip()}")
        elif result.returncode != 1 or not result.stderr.startswith("meshseg: error:") or not clear(result.stderr):
            wrong.append(f"{name}: expected one clear error line, got {result.returncode}: {result.stderr!r}")
    assert not (folder / "replayed.obj").exists()
    print(f"bad-input corpus: {tried} files through meshseg")
    assert not wrong, "\n".join(wrong)
