"""Correcting an automatic segmentation on the real MRI (CTest label `evaluation`; issue 26):
correction_user.py's failures of every structure of Testing/Data/real imported and corrected by
20 drags of the evaluation's user (simple method, Sticky Edges off; the table of docs/evaluation.md
adds the normals method with Sticky Edges on, run by hand), against that user from the sphere.

Asserted: every imported and every corrected mesh is a valid segmentation (closed, manifold, no
self-intersection, by the independent triangle oracle); every correction improves the Dice and
the mean surface distance of its import; the corrected result exported as .seg.nrrd holds exactly
the corrected mesh's labelmap (read by an independent NRRD reader), and imported again and
exported untouched it gives the same voxels. Not met by this version, and so reported in
docs/evaluation.md rather than asserted: reaching Dice 0.9 from the import in fewer drags than
from the sphere on every structure (the user's kernel of at most 6 mm, and half the mesh's size,
corrects a surface that is everywhere 1 to 1.5 mm off only patch by patch)."""
import os
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "Python"))
import correction_user  # noqa: E402
import triangle_oracle  # noqa: E402
from independent_nrrd import read_nrrd, segment_voxels  # noqa: E402

OUT = Path(os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output")) / "correction-data"


@pytest.fixture(scope="module")
def evaluation():
    corrections, spheres = correction_user.evaluate(OUT, users=(("simple", False),))
    correction_user.write_report(corrections, spheres, OUT.parent)
    return corrections, spheres


def name(r):
    return f"{r['structure']} {r['failure']} {r['method']}"


def test_every_imported_and_corrected_mesh_is_a_valid_segmentation(evaluation):
    corrections, _ = evaluation
    assert len(corrections) == 5 * len(correction_user.FAILURES)
    for r in corrections:
        for stage in ("imported", "corrected"):
            mesh = r[stage]
            assert mesh["check"]["closed"] and mesh["check"]["manifold"], (name(r), stage)
            assert mesh["self_intersections"] == 0, (name(r), stage)
            assert triangle_oracle.intersecting_pairs(mesh["vertices"], mesh["faces"]) == [], (name(r), stage)


def test_every_correction_improves_on_its_import(evaluation):
    corrections, _ = evaluation
    for r in corrections:
        assert r["final_dice"] > r["dice_at_import"], name(r)
        assert r["distance_final"] < r["distance_at_import"], name(r)


def test_the_corrected_result_goes_to_a_seg_nrrd_and_back_unchanged(evaluation):
    corrections, _ = evaluation
    for r in corrections:
        _, keys, voxels = read_nrrd(r["exported"])
        k, j, i = np.nonzero(r["corrected_mask"])
        assert segment_voxels(keys, voxels, 0) == set(zip(i.tolist(), j.tolist(), k.tolist())), name(r)
        _, keys_again, voxels_again = read_nrrd(r["exported_again"])
        assert segment_voxels(keys_again, voxels_again, 0) == segment_voxels(keys, voxels, 0), name(r)


def test_the_report_is_written(evaluation):
    corrections, spheres = evaluation
    table = (OUT.parent / "correction.md").read_text()
    assert table.count("| inia19_") == len(corrections)
    assert len(spheres) == 5 and all(len(s["dice"]) == correction_user.SPHERE_DRAGS + 1 for s in spheres)
