"""A task's outputs: written into the attempt's own partial folder, read back and checked there, and
renamed into place only when the whole task has succeeded (docs/batch.md). An attempt that is killed
leaves files only in its partial folder, which the end of the run removes.
"""

import hashlib
import json
import os
import shutil
import time
import warnings

import numpy

from .. import _core

PARTIAL = ".partial"  # <study folder>/.partial/<task>/<attempt>/: what a running attempt has written so far
RECORDS = ".batch"    # <study folder>/.batch/<task>.json: a complete task's outputs, checksums, metrics


class OutputCheckError(RuntimeError):
    """An output that was written but does not read back as what it must be."""


def sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def write_json(path, value):
    """JSON with sorted keys (the same value gives the same bytes), written under a temporary name and
    renamed."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    temporary = f"{path}.{os.getpid()}.tmp"
    with open(temporary, "w", encoding="utf-8") as file:
        json.dump(value, file, indent=1, sort_keys=True)
        file.write("\n")
        file.flush()
        os.fsync(file.fileno())
    os.replace(temporary, path)


def read_json(path):
    with open(path, encoding="utf-8") as file:
        return json.load(file)


class TaskOutputs:
    """The files one task writes, under their names relative to the study folder."""

    def __init__(self, study_folder, task_name, attempt):
        self.study_folder = study_folder
        self.partial = os.path.join(study_folder, PARTIAL, task_name, attempt)
        self.files = {}  # relative name -> sha256 of the checked file in the partial folder
        self.checking_seconds = 0.0  # reading back, checking and hashing (the runner's overhead)
        os.makedirs(self.partial)

    def _path(self, name):
        path = os.path.join(self.partial, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        return path

    def _done(self, name, path, check_started):
        self.files[name] = sha256(path)
        self.checking_seconds += time.perf_counter() - check_started

    def mesh(self, name, mesh):
        """A mesh file, read back: it holds exactly the mesh (vertices bit for bit, triangles in order), and
        the mesh is closed, manifold, finite and free of self-intersections. An STL file (single precision,
        merged vertices) is read back as a mesh and checked as such."""
        path = self._path(name)
        mesh.save(path)
        check_started = time.perf_counter()
        if name.endswith(".stl"):
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # a reader's repair means the file is not what was written
                written = _core.Scene().add_mesh_from_file(path)
        else:
            difference = mesh.difference_to_file(path)
            if difference:
                raise OutputCheckError(f"{name}: the written file does not hold the mesh ({difference})")
            written = mesh  # the file holds it exactly: what is checked of the mesh holds for the file
        check = written.check()
        if not check["closed"] or not check["manifold"] or written.n_faces != mesh.n_faces:
            raise OutputCheckError(f"{name}: the written mesh is not a closed manifold of {mesh.n_faces} faces "
                                   f"(closed {check['closed']}, manifold {check['manifold']}, {written.n_faces} faces)")
        if not numpy.isfinite(written.vertices).all():
            raise OutputCheckError(f"{name}: the written mesh has coordinates that are not finite")
        crossings = _core.metrics.self_intersections(written)
        if crossings:
            raise OutputCheckError(f"{name}: the mesh has {crossings} self-intersecting triangle pairs")
        self._done(name, path, check_started)

    def labelmap(self, name, label_volume):
        """A labelmap, read back: the same grid and the same voxels inside."""
        path = self._path(name)
        label_volume.save(path)
        check_started = time.perf_counter()
        back = _core.Scene().add_volume_from_file(path)
        if back.shape != label_volume.shape or not numpy.array_equal(back.array != 0, label_volume.array != 0):
            raise OutputCheckError(f"{name}: the written labelmap does not read back as the one written")
        self._done(name, path, check_started)

    def segmentation(self, name, scene, meshes, reference_volume):
        """A .seg.nrrd for 3D Slicer, read back as an image of the reference's grid."""
        path = self._path(name)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # an empty segment would be left out of the file
            scene.save_segmentation(path, meshes, reference_volume)
        check_started = time.perf_counter()
        back = _core.Scene().add_volume_from_file(path)
        if back.shape[-3:] != reference_volume.shape or not numpy.count_nonzero(back.array):
            raise OutputCheckError(f"{name}: the written segmentation does not read back on the reference's grid")
        self._done(name, path, check_started)

    def json(self, name, value):
        path = self._path(name)
        write_json(path, value)
        check_started = time.perf_counter()
        read_json(path)
        self._done(name, path, check_started)

    def commit(self):
        """Every checked file renamed into the study folder (each rename is atomic)."""
        for name in sorted(self.files):
            target = os.path.join(self.study_folder, name)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            os.replace(os.path.join(self.partial, name), target)
        self.discard()

    def discard(self):
        shutil.rmtree(self.partial, ignore_errors=True)
        for folder in (os.path.dirname(self.partial), os.path.dirname(os.path.dirname(self.partial))):
            try:
                os.rmdir(folder)  # the task's and the study's partial folders, when no other attempt uses them
            except OSError:
                break


def complete_outputs(study_folder, record):
    """Does every output a task's record lists exist with its checksum?"""
    try:
        return all(sha256(os.path.join(study_folder, name)) == digest for name, digest in record["outputs"].items())
    except (OSError, KeyError, TypeError, AttributeError):
        return False
