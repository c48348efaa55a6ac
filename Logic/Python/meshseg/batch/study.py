"""One task of a batch: a study's steps on some of its items, run where a Dask worker (or the runner
itself) runs it (docs/batch.md). The steps are the Python API's calls; every output goes through
outputs.TaskOutputs (written, read back, checked, renamed when the task has succeeded), and the
task's record lists them with their checksums.
"""

import os
import socket
import time
import uuid
import warnings

import numpy

from .. import _core
from .manifest import MESH_EXTENSIONS
from .outputs import RECORDS, TaskOutputs, write_json


def task_name(study_id, item=None):
    """The task's name: the study's id, or 'id.item_<i>' for one item of a sequence."""
    return study_id if item is None else f"{study_id}.item_{item}"


def record_path(study_folder, name):
    return os.path.join(study_folder, RECORDS, name + ".json")


class _Attempt:
    """Marks in the run's folder that this task started (and finished) here: the runner counts them
    to say which task ran more than once (after its worker died)."""

    def __init__(self, folder):
        os.makedirs(folder, exist_ok=True)
        self.id = f"{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.path = os.path.join(folder, self.id)
        write_json(self.path + ".started", {"pid": os.getpid(), "host": socket.gethostname(), "time": time.time()})

    def finished(self, status):
        write_json(self.path + ".finished", {"status": status, "time": time.time()})


class _Study:
    """The scene of one study: its image, its start mesh made active on its item."""

    def __init__(self, study):
        self.scene = _core.Scene()
        self.logic = _core.Logic(self.scene)
        self.warnings = []
        if "volume" in study:
            self.image = self.scene.add_volume_from_file(study["volume"])
            self.items, self.active = 1, 0
        else:
            if isinstance(study["sequence"], list):
                self.image = self.scene.add_volume_sequence_from_files(study["sequence"], kind=study["kind"])
            else:
                self.image = self.scene.add_volume_sequence_from_file(study["sequence"], kind=study["kind"])
            self.items, self.active = len(self.image), study["item"]
            if self.active >= self.items:
                raise ValueError(f"item {self.active} is not in the sequence of {self.items} items")
        mesh = self._start(study)
        if self.is_sequence:
            self.logic.set_active(mesh, self.image, self.active)
        else:
            self.logic.set_active(mesh, self.image)

    @property
    def is_sequence(self):
        return isinstance(self.image, _core.VolumeSequenceNode)

    def volume(self, item):
        return self.image[item] if self.is_sequence else self.image

    def mesh(self, item):
        return self.logic.mesh_of(item) if self.is_sequence else self.logic.active_mesh

    def _start(self, study):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            if "mesh" in study:
                mesh = self.scene.add_mesh_from_file(study["mesh"])
            else:
                segments = self.scene.add_segmentation_from_file(study["segmentation"],
                                                                 reference=self.volume(self.active))
                mesh = self._segment(segments, study.get("segment"), study["segmentation"])
        self.warnings += [str(w.message) for w in caught]
        return mesh

    @staticmethod
    def _segment(segments, wanted, path):
        if wanted is None:
            if len(segments) != 1:
                names = ", ".join(f"'{s.name}' ({s.label_value})" for s in segments)
                raise ValueError(f"{path} has {len(segments)} segments ({names}): name one with \"segment\"")
            return segments[0]
        for segment in segments:
            if segment.name == wanted or (not isinstance(wanted, str) and segment.label_value == wanted):
                return segment
        raise ValueError(f"{path} has no segment {wanted!r}")

    def reference_of(self, study, item):
        reference = study.get("reference")
        if isinstance(reference, list):
            return reference[item] if item < len(reference) else None
        return reference if item == self.active else None


def _parameters(step, *names):
    """The step's parameters the manifest gives (the others keep the API's defaults)."""
    return {name: step[name] for name in names if name in step}


def _detect_edges(state, step):
    result = state.study.logic.detect_edges(**{k: v for k, v in step.items() if k != "step"})
    return {"edge_voxels": result["edge_voxels"], "classes": result["classes"], "method": result["method"]}


def _replay(state, step):
    logic = state.study.logic
    details = {"applied": logic.replay(step["operations"])}
    targets = state.other_items()
    if state.study.is_sequence and step["propagate"] and targets:
        result = logic.propagate(step["operations"], targets=targets, weighted=step["weighted"],
                                 threads=state.threads, **_parameters(step, "sigma"))
        details["propagated"] = {str(i): {"applied": a, "left_out": s}
                                 for i, a, s in zip(result["items"], result["applied"], result["skipped"])}
    return details


def _track(state, step):
    targets = state.other_items()
    if not targets:
        return {"items": []}
    result = state.study.logic.track_mesh(targets=targets, threads=state.threads,
                                          **_parameters(step, "iterations", "smoothing", "update_smoothing", "margin"))
    return {"items": result["items"], "largest_move": result["largest_move"], "scaled_to": result["scaled_to"]}


def _export(state, step):
    study = state.study
    for item in state.items:
        mesh, volume, prefix = study.mesh(item), study.volume(item), state.prefix(item)
        if "mesh" in step["formats"]:
            state.outputs.mesh(prefix + "mesh." + step["mesh_format"], mesh)
        if "labelmap" in step["formats"]:
            state.outputs.labelmap(prefix + "labelmap.nrrd", _core.labelmap.from_mesh(mesh, volume))
        if "seg.nrrd" in step["formats"]:
            state.outputs.segmentation(prefix + "segmentation.seg.nrrd", study.scene, [mesh], volume)
    return {}


def _reference_labelmap(scene, path, label):
    reference = scene.add_volume_from_file(path)
    if label is None:
        return reference
    inside = (reference.array == label).astype(numpy.uint8)
    if not inside.any():
        raise ValueError(f"the reference {path} has no voxel of label {label:g}")
    return scene.add_volume_from_array(inside, reference.spacing, reference.origin, reference.direction,
                                       name="reference")


def _compare(state, step):
    study, compared = state.study, {}
    for item in state.items:
        path = study.reference_of(state.spec, item)
        if path is None:
            continue
        mesh = study.mesh(item)
        if path.lower().endswith(MESH_EXTENSIONS):
            reference = study.scene.add_mesh_from_file(path)
            figures = _core.metrics.compare(mesh, reference, **_parameters(step, "tolerance"))
        else:
            reference = _reference_labelmap(study.scene, path, state.spec.get("reference_label"))
            figures = _core.metrics.compare(_core.labelmap.from_mesh(mesh, reference), reference,
                                            **_parameters(step, "tolerance"))
        figures["quality"] = _core.metrics.quality(mesh)
        state.outputs.json(state.prefix(item) + "metrics.json", figures)
        compared[str(item)] = {key: figures[key] for key in ("dice", "assd", "hd95", "surface_dice")}
        compared[str(item)]["self_intersections"] = figures["quality"]["self_intersections"]
    state.metrics.update(compared)
    return compared


STEPS = {"detect_edges": _detect_edges, "replay": _replay, "track": _track, "export": _export, "compare": _compare}


class _TaskState:
    def __init__(self, task, study, outputs):
        self.spec, self.study, self.outputs = task["study"], study, outputs
        self.items = task["items"] if task["items"] is not None else list(range(study.items))
        bad = [i for i in self.items if not 0 <= i < study.items]
        if bad:
            raise ValueError(f"item {bad[0]} is not in the sequence of {study.items} items")
        self.threads = task["threads"]
        self.metrics = {}  # item -> the comparison's main figures (the report's columns)

    def other_items(self):
        return [i for i in self.items if i != self.study.active]

    def prefix(self, item):
        return f"item_{item}/" if self.study.is_sequence else ""


def run_task(task):
    """Run one task (a dict the runner made: study, items, out folder, names, threads) and return its
    record: status 'complete' with outputs (sha256), metrics and seconds, or 'failed' with the error."""
    started = time.perf_counter()
    spec = task["study"]
    folder = os.path.join(task["out"], spec["id"])
    attempt = _Attempt(task["attempts"])
    record = {"study": spec["id"], "task": task["name"], "items": task["items"], "attempt": attempt.id,
              "fingerprint": task["fingerprint"], "seconds": {}}
    outputs, step_name = None, "load"
    try:
        outputs = TaskOutputs(folder, task["name"], attempt.id)
        clock = time.perf_counter()
        study = _Study(spec)
        record["seconds"]["load"] = time.perf_counter() - clock
        state = _TaskState(task, study, outputs)
        details = {}
        for number, step in enumerate(spec["steps"]):
            step_name = step["step"]
            clock = time.perf_counter()
            details[f"{number}.{step_name}"] = STEPS[step_name](state, step)
            record["seconds"][f"{number}.{step_name}"] = time.perf_counter() - clock
        step_name = "commit"
        outputs.commit()
        record.update(status="complete", outputs=outputs.files, metrics=state.metrics, details=details,
                      warnings=study.warnings,
                      checks_seconds=outputs.checking_seconds)
        record["seconds"]["total"] = time.perf_counter() - started
        write_json(record_path(folder, task["name"]), record)
    except Exception as error:  # a study's failure is reported; the other studies go on
        if outputs is not None:
            outputs.discard()
        record.update(status="failed", step=step_name, error=f"{type(error).__name__}: {error}")
        record["seconds"]["total"] = time.perf_counter() - started
    attempt.finished(record["status"])
    return record
