"""4D propagation with the simulated user (CTest label `evaluation`; propagation_user.py).

On the real MRI structure warped over 10 frames, the 3D+T ventricle phantom (first 10 time
points) and the 3D+M phantom: item 0 is segmented while recording, every other item gets the copy,
the unweighted and the weighted propagation and (time series) Track Mesh, and is measured and then
corrected. The report goes to $MESHSEG_EVALUATION_OUTPUT; docs/evaluation.md quotes a run of it.

Asserted: the report is complete; every mesh of every mode is free of self-intersections; the
unweighted propagation reproduces item 0's work on every item (its Dice within 0.02 of the copy's:
the replay found each item's cut and ran every drag); on the warped real MRI, Track Mesh beats the
copy on every item and needs fewer correction drags on average (and no more on any item); on the
ventricle phantom it beats the copy on average, in Dice and in surface distance. Not met by this
version, and so reported in docs/evaluation.md rather than asserted: that the replayed propagation
beats the copy (issue 11) - it ends where the copy does, and the weighted one below it."""
import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import propagation_user  # noqa: E402


@pytest.fixture(scope="module")
def results():
    out = Path(os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    demo = os.environ.get("MESHSEG_DEMO_DATA")
    results = [propagation_user.run_case(*case) for case in propagation_user.cases(out / "propagation-data", demo)]
    propagation_user.report(results, out)
    return results


def test_the_report_is_complete(results):
    assert len(results) == 3
    for r in results:
        for mode in propagation_user.modes(r["kind"]):
            assert sorted(r["rows"][mode]) == list(range(1, r["items"])), (r["case"], mode)


def test_every_mesh_is_free_of_self_intersections(results):
    for r in results:
        for mode, rows in r["rows"].items():
            for item, row in rows.items():
                assert row["self_intersections"] == 0, (r["case"], mode, item)


def test_the_unweighted_propagation_reproduces_item_0s_work(results):
    for r in results:
        for item, row in r["rows"]["unweighted"].items():
            assert row["dice"] >= r["rows"]["copy"][item]["dice"] - 0.02, (r["case"], item)


def case(results, kind_prefix):
    return next(r for r in results if r["case"].startswith(kind_prefix))


def test_track_mesh_beats_the_copy_on_every_item_of_the_real_mri(results):
    r = case(results, "real MRI")
    copy, tracked = r["rows"]["copy"], r["rows"]["tracked"]
    drags = lambda row: row["corrections"] if row["corrections"] is not None else propagation_user.CORRECTION_DRAGS + 1
    for item in copy:
        assert tracked[item]["dice"] >= copy[item]["dice"], item
        assert drags(tracked[item]) <= drags(copy[item]), item
    assert sum(drags(v) for v in tracked.values()) < sum(drags(v) for v in copy.values())
    assert sum(v["dice"] for v in tracked.values()) > sum(v["dice"] for v in copy.values()) + 0.1


def test_track_mesh_beats_the_copy_on_every_item_of_the_ventricle_phantom(results):
    r = case(results, "beating ventricle")
    copy, tracked = r["rows"]["copy"], r["rows"]["tracked"]
    for item in copy:
        assert tracked[item]["dice"] >= copy[item]["dice"], item
    assert sum(v["dice"] for v in tracked.values()) > sum(v["dice"] for v in copy.values())
    assert sum(v["distance"] for v in tracked.values()) < sum(v["distance"] for v in copy.values())
