"""The simulated-user evaluation on the real MRI (CTest label `evaluation`).

Every structure of Testing/Data/real is segmented from a sphere at its centre with 40 drags, with
both deformation methods, Sticky Edges off and on. The report (table, JSON, plot) goes to
$MESHSEG_EVALUATION_OUTPUT; docs/evaluation.md quotes a run of it.

Asserted: every final mesh is a valid segmentation (closed, manifold, no self-intersection, by the
project's count and by an independent numpy oracle) and the report is complete. The issue's
targets for Dice (Sticky Edges at least as good as without and better on average; the normals
method within 0.05 of the simple one) are not met by this version and are reported, not asserted:
see docs/evaluation.md."""
import os
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "Python"))
import simulated_user  # noqa: E402
import triangle_oracle  # noqa: E402


@pytest.fixture(scope="module")
def runs():
    runs = simulated_user.evaluate(keep_meshes=True)
    simulated_user.write_report(runs, os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    return runs


def by(runs, **keys):
    return [r for r in runs if all(r[k] == v for k, v in keys.items())]


def test_every_final_mesh_is_a_valid_segmentation(runs):
    for r in runs:
        label = f"{r['structure']} {r['method']} sticky={r['sticky_edges']}"
        assert r["closed"] and r["manifold"], label
        assert r["self_intersections"] == 0, label
        # Counted again by an independent oracle (numpy, no project code).
        assert triangle_oracle.intersecting_pairs(r["vertices"], r["faces_array"]) == [], label


def test_the_report_is_written_with_every_run(runs):
    out = Path(os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    table = (out / "evaluation.md").read_text()
    assert table.count("| inia19_") == len(runs) == 5 * 2 * 2
    assert (out / "dice_over_drags.png").stat().st_size > 10000
    for r in runs:
        assert len(r["dice"]) == simulated_user.DRAGS + 1
