"""Vertex correspondences against the replayed propagation (CTest label `evaluation`;
correspondence_experiment.py). On the warped real MRI and the ventricle phantom: item 0 is
segmented, Track Mesh gives every item its own mesh, item 0 is corrected while recording, and the
correction is carried to every item by copy, replay, correspondences and Track Mesh again. The
report goes to $MESHSEG_EVALUATION_OUTPUT; docs/evaluation.md quotes a run of it.

Asserted: the report is complete; what the logic hands back (copy, replay, Track Mesh) is free of
self-intersections; the replayed propagation carries the correction onto the items' own meshes
better than a copy of item 0's mesh, on average in Dice and in surface distance. The
correspondence transfers are a prototype that was measured and not built (their Dice and
self-intersections are reported, not asserted)."""
import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import correspondence_experiment as experiment  # noqa: E402

LOGIC_MODES = ("copy", "replay", "tracked again")


@pytest.fixture(scope="module")
def results():
    out = Path(os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    results = [experiment.run_case(*case)
               for case in experiment.cases(out / "correspondence-data", os.environ["MESHSEG_DEMO_DATA"])]
    experiment.report(results, out)
    return results


def test_the_report_is_complete(results):
    assert len(results) == 2
    for r in results:
        items = len(r["rows"]["copy"]["items"])
        assert items == 9, r["case"]
        for mode, row in r["rows"].items():
            assert len(row["items"]) == items, (r["case"], mode)
        assert {"closest point", "by index"} <= set(r["rows"])


def test_what_the_logic_hands_back_is_free_of_self_intersections(results):
    for r in results:
        for mode in LOGIC_MODES:
            for item, (_, _, pairs) in enumerate(r["rows"][mode]["items"], start=1):
                assert pairs == 0, (r["case"], mode, item)


def test_the_replay_carries_corrections_onto_tracked_meshes_better_than_a_copy(results):
    for r in results:
        replay, copy = r["rows"]["replay"]["items"], r["rows"]["copy"]["items"]
        assert sum(d for d, _, _ in replay) > sum(d for d, _, _ in copy), r["case"]
        assert sum(s for _, s, _ in replay) < sum(s for _, s, _ in copy), r["case"]
