"""The batch manifest (docs/batch.md): which studies, what to run on each, checked before anything runs.

A manifest is JSON: {"version": 1, "defaults": {...}, "studies": [{...}, ...]}. Every study names
its image (`volume`, or `sequence`: a 4D file or a list of 3D files), its start (`mesh`, or
`segmentation` with an optional `segment`), an optional `reference` and its `steps`; `defaults`
gives any study field but `id` to every study that does not set it. Paths are relative to the
manifest's folder. `load` returns the studies resolved (absolute paths, recorded operations read,
defaults applied) or raises ManifestError naming the study and the field.
"""

import json
import math
import os
import re

MESH_EXTENSIONS = (".obj", ".stl", ".ply", ".off", ".vtk", ".vtp")
VOLUME_EXTENSIONS = (".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd")
EXPORT_FORMATS = ("mesh", "labelmap", "seg.nrrd")
STUDY_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$")


class ManifestError(ValueError):
    """A manifest that cannot run: the message names the study (or the top level) and the field."""


class _Field:
    """One checked field: `check(value, where, context)` returns the value as the runner uses it
    (`context` resolves the paths a field may name)."""

    def __init__(self, check, required=False, default=None):
        self.check, self.required, self.default = check, required, default


def _fail(where, message):
    raise ManifestError(f"{where}: {message}")


def _number(low=None, high=None, integer=False, low_open=False, allow_none=False):
    def check(value, where, context=None):
        if value is None and allow_none:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            _fail(where, f"needs a {'whole ' if integer else ''}number, not {json.dumps(value)}")
        if integer and value != int(value):
            _fail(where, f"needs a whole number, not {value}")
        if low is not None and (value <= low if low_open else value < low):
            _fail(where, f"must be {'>' if low_open else '>='} {low}, not {value}")
        if high is not None and value > high:
            _fail(where, f"must be <= {high}, not {value}")
        return int(value) if integer else float(value)
    return check


def _boolean(value, where, context=None):
    if not isinstance(value, bool):
        _fail(where, f"needs true or false, not {json.dumps(value)}")
    return value


def _choice(*options):
    def check(value, where, context=None):
        if value not in options:
            _fail(where, f"must be one of {', '.join(map(json.dumps, options))}, not {json.dumps(value)}")
        return value
    return check


class _Context:
    """Where relative paths start."""

    def __init__(self, base):
        self.base = base

    def path(self, value, where, extensions=None):
        if not isinstance(value, str) or not value:
            _fail(where, f"needs a file path, not {json.dumps(value)}")
        path = os.path.normpath(os.path.join(self.base, value))
        if not os.path.exists(path):
            _fail(where, f"'{value}' does not exist ({path})")
        if extensions and not os.path.isdir(path) and not path.lower().endswith(extensions):
            _fail(where, f"'{value}' is none of {', '.join(extensions)}")
        return path


def _operations(value, where, context):
    """Recorded operations: a list of dicts as Logic.stop_recording returns them, inline or a JSON file."""
    source = value
    if isinstance(value, str):
        path = context.path(value, where, (".json",))
        try:
            with open(path, encoding="utf-8") as file:
                value = json.load(file)
        except (OSError, ValueError) as error:
            _fail(where, f"'{source}' is not readable JSON ({error})")
    if not isinstance(value, list) or not value or not all(isinstance(op, dict) for op in value):
        _fail(where, "needs a non-empty list of recorded operations (dicts as Logic.stop_recording returns them)")
    for number, op in enumerate(value):
        if not isinstance(op.get("type"), str):
            _fail(where, f"operation {number} has no 'type'")
    return value


def _formats(value, where, context=None):
    if not isinstance(value, list) or not value or any(v not in EXPORT_FORMATS for v in value) \
            or len(set(value)) != len(value):
        _fail(where, f"needs a list of distinct formats from {', '.join(EXPORT_FORMATS)}, not {json.dumps(value)}")
    return value


# The steps and their parameters: those of the Python API's calls keep its names and, left out, its
# defaults (docs/scripting-api.md); replay's and export's own have theirs here.
STEPS = {
    "detect_edges": {
        "method": _Field(_choice("log", "canny", "auto")),
        "kernel_size": _Field(_number(3, 99, integer=True)),
        "sigma": _Field(_number(0, low_open=True)),
        "zero_crossing_threshold": _Field(_number(0)),
        "canny_upper": _Field(_number(0)),
        "canny_lower": _Field(_number(0)),
        "edge_preserving": _Field(_boolean),
    },
    "replay": {
        "operations": _Field(_operations, required=True),
        "propagate": _Field(_boolean, default=True),
        "weighted": _Field(_boolean, default=True),
        "sigma": _Field(_number(0, low_open=True)),
    },
    "track": {
        "iterations": _Field(_number(1, 1000, integer=True)),
        "smoothing": _Field(_number(0, low_open=True)),
        "update_smoothing": _Field(_number(0, 10)),
        "margin": _Field(_number(0)),
    },
    "export": {
        "formats": _Field(_formats, default=["mesh", "labelmap", "seg.nrrd"]),
        "mesh_format": _Field(_choice(*(e[1:] for e in MESH_EXTENSIONS)), default="vtk"),
    },
    "compare": {
        "tolerance": _Field(_number(0, low_open=True)),
    },
}

STUDY_FIELDS = ("id", "volume", "sequence", "kind", "item", "mesh", "segmentation", "segment", "reference",
                "reference_label", "steps", "tasks")
TOP_FIELDS = ("version", "description", "defaults", "studies")


def _step(value, where, context, study):
    if not isinstance(value, dict) or not isinstance(value.get("step"), str):
        _fail(where, 'needs an object with "step": one of ' + ", ".join(STEPS))
    name = value["step"]
    if name not in STEPS:
        _fail(where + ".step", f"'{name}' is not a step (steps: {', '.join(STEPS)})")
    fields = STEPS[name]
    for key in value:
        if key != "step" and key not in fields:
            _fail(f"{where} ({name})", f"field '{key}' is not known (fields: {', '.join(fields)})")
    step = {"step": name}
    for key, field in fields.items():
        here = f"{where} ({name}).{key}"
        if key not in value:
            if field.required:
                _fail(here, "is required")
            if field.default is not None:
                step[key] = field.default
        else:
            step[key] = field.check(value[key], here, context)
    if name == "track" and ("sequence" not in study or study["kind"] != "time"):
        _fail(where, 'track needs a time series ("sequence" with "kind": "time")')
    if name == "compare" and "reference" not in study:
        _fail(where, "compare needs the study's \"reference\"")
    return step


def _study(raw, number, defaults, context, seen):
    where = f"studies[{number}]"
    if not isinstance(raw, dict):
        _fail(where, "needs an object")
    if isinstance(raw.get("id"), str):
        where = f"study '{raw['id']}' ({where})"
    for key in raw:
        if key not in STUDY_FIELDS:
            _fail(where, f"field '{key}' is not known (fields: {', '.join(STUDY_FIELDS)})")
    merged = {**defaults, **raw}
    if "id" not in raw:
        _fail(where, "field 'id' is required (a name for the study's output folder)")
    study_id = raw["id"]
    if not isinstance(study_id, str) or not STUDY_ID.match(study_id):
        _fail(where + ".id", "needs letters, digits, '.', '_' or '-' (at most 100, not starting with '.', '_' or '-')")
    if study_id in seen:
        _fail(where + ".id", f"'{study_id}' is used by studies[{seen[study_id]}] too")
    seen[study_id] = number
    study = {"id": study_id}

    if ("volume" in merged) == ("sequence" in merged):
        _fail(where, "needs one of 'volume' (a 3D file) and 'sequence' (a 4D file or a list of 3D files)")
    if "volume" in merged:
        study["volume"] = context.path(merged["volume"], where + ".volume", VOLUME_EXTENSIONS)
        if "kind" in raw or "item" in raw or raw.get("tasks") == "items":
            _fail(where, "'kind', 'item' and 'tasks': \"items\" belong to a 'sequence'")
        items = 1
    else:
        sequence = merged["sequence"]
        if isinstance(sequence, list):
            if len(sequence) < 2:
                _fail(where + ".sequence", "a list of 3D files needs at least two")
            study["sequence"] = [context.path(p, f"{where}.sequence[{i}]", VOLUME_EXTENSIONS)
                                 for i, p in enumerate(sequence)]
            items = len(sequence)
        else:
            study["sequence"] = context.path(sequence, where + ".sequence", VOLUME_EXTENSIONS)
            items = None  # known when the file is read (a task checks 'item' then)
        study["kind"] = _choice("time", "modality")(merged.get("kind", "time"), where + ".kind")
        study["item"] = _number(0, integer=True)(merged.get("item", 0), where + ".item")
        if items is not None and study["item"] >= items:
            _fail(where + ".item", f"is {study['item']}, but the sequence has {items} items")
    study["tasks"] = _choice("study", "items")(merged.get("tasks", "study"), where + ".tasks")
    if study["tasks"] == "items" and "sequence" not in study:
        study["tasks"] = "study"  # a default for sequences; a 3D study is one task

    if ("mesh" in merged) == ("segmentation" in merged):
        _fail(where, "needs one of 'mesh' (a start mesh) and 'segmentation' (a .seg.nrrd or a labelmap)")
    if "mesh" in merged:
        study["mesh"] = context.path(merged["mesh"], where + ".mesh", MESH_EXTENSIONS)
        if "segment" in raw:
            _fail(where + ".segment", "belongs to a 'segmentation'")
    else:
        study["segmentation"] = context.path(merged["segmentation"], where + ".segmentation", VOLUME_EXTENSIONS)
        segment = merged.get("segment")
        if segment is not None and (isinstance(segment, bool) or not isinstance(segment, (str, int, float))):
            _fail(where + ".segment", f"needs a segment name or a label value, not {json.dumps(segment)}")
        study["segment"] = segment

    if "reference" in merged:
        reference = merged["reference"]
        extensions = MESH_EXTENSIONS + VOLUME_EXTENSIONS
        if isinstance(reference, list):
            if "sequence" not in study:
                _fail(where + ".reference", "a list (one per item) belongs to a 'sequence'")
            if items is not None and len(reference) != items:
                _fail(where + ".reference", f"lists {len(reference)} references for {items} items")
            study["reference"] = [None if r is None else context.path(r, f"{where}.reference[{i}]", extensions)
                                  for i, r in enumerate(reference)]
        else:
            study["reference"] = context.path(reference, where + ".reference", extensions)
        if "reference_label" in merged:
            study["reference_label"] = _number()(merged["reference_label"], where + ".reference_label")
    elif "reference_label" in raw:
        _fail(where + ".reference_label", "belongs to a 'reference'")

    steps = merged.get("steps")
    if not isinstance(steps, list) or not steps:
        _fail(where + ".steps", "needs a non-empty list of steps (here or in 'defaults')")
    study["steps"] = [_step(s, f"{where}.steps[{i}]", context, study) for i, s in enumerate(steps)]
    if not {"export", "compare"} & {s["step"] for s in study["steps"]}:
        _fail(where + ".steps", "writes nothing: add an 'export' or a 'compare' step")
    return study


def load(manifest):
    """The resolved studies of a manifest (a path to its JSON, or the dict itself with paths relative to
    the current folder). Raises ManifestError before anything runs."""
    if isinstance(manifest, (str, os.PathLike)):
        path = os.fspath(manifest)
        try:
            with open(path, encoding="utf-8") as file:
                raw = json.load(file)
        except OSError as error:
            raise ManifestError(f"{path}: cannot be read ({error.strerror})") from None
        except ValueError as error:
            raise ManifestError(f"{path}: not valid JSON ({error})") from None
        context = _Context(os.path.dirname(os.path.abspath(path)))
    elif isinstance(manifest, dict):
        raw, context = manifest, _Context(os.getcwd())
    else:
        raise ManifestError(f"manifest: needs a path or a dict, not {type(manifest).__name__}")
    if not isinstance(raw, dict):
        raise ManifestError("manifest: needs a JSON object with 'studies'")
    for key in raw:
        if key not in TOP_FIELDS:
            _fail("manifest", f"field '{key}' is not known (fields: {', '.join(TOP_FIELDS)})")
    if raw.get("version", 1) != 1:
        _fail("manifest.version", f"is {json.dumps(raw.get('version'))}; this runner reads version 1")
    defaults = raw.get("defaults", {})
    if not isinstance(defaults, dict):
        _fail("manifest.defaults", "needs an object of study fields")
    for key in defaults:
        if key not in STUDY_FIELDS or key == "id":
            _fail("manifest.defaults", f"field '{key}' is not a study field for every study")
    studies = raw.get("studies")
    if not isinstance(studies, list) or not studies:
        _fail("manifest.studies", "needs a non-empty list of studies")
    seen = {}
    return [_study(s, n, defaults, context, seen) for n, s in enumerate(studies)]
