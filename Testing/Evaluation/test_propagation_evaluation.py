"""4D propagation with the simulated user (CTest label `evaluation`; propagation_user.py).

On the real MRI structure warped over 10 frames, the 3D+T ventricle phantom (first 10 time
points) and the 3D+M phantom: item 0 is segmented while recording, every other item gets the copy,
the unweighted and the weighted propagation, and is measured and then corrected. The report goes to
$MESHSEG_EVALUATION_OUTPUT; docs/evaluation.md quotes a run of it.

Asserted: the report is complete; every mesh of every mode is free of self-intersections; the
unweighted propagation reproduces item 0's work on every item (its Dice within 0.02 of the copy's:
the replay found each item's cut and ran every drag). Not met by this version, and so reported in
docs/evaluation.md rather than asserted: that propagation beats the copy on every item and cuts the
correction drags (issue 11) - it ends where the copy does, and the weighted one below it."""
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
        for mode in propagation_user.MODES:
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
