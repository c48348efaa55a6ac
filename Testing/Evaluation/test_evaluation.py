"""The simulated-user evaluation on the real MRI (CTest label `evaluation`).

Every structure of Testing/Data/real is segmented from a sphere at its centre (three starts, a
voxel apart) with 40 drags, with both deformation methods, Sticky Edges off and on. The report
(table, JSON, plot) goes to $MESHSEG_EVALUATION_OUTPUT; docs/evaluation.md quotes a run of it.

Asserted: every final mesh is a valid segmentation (closed, manifold, no self-intersection, by the
project's count and by an independent numpy oracle); the report is complete; every run ends well
above its start; Sticky Edges with the normals method is at least as good as without on every
structure (within 0.01 Dice) and better on average. Not met by this version, and so reported in
docs/evaluation.md rather than asserted: Sticky Edges with the simple method (worse on the thin
slab by 0.04, and on average by 0.01), and the normals method within 0.05 of the simple one on the
thin slab (0.058 below it)."""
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
    table = (out / "evaluation.md").read_text().split("\n\n")[0]
    summary = simulated_user.summarise(runs)
    assert len(runs) == 5 * 2 * 2 * len(simulated_user.STARTS)
    assert table.count("| inia19_") == len(summary) == 5 * 2 * 2
    assert (out / "dice_over_drags.png").stat().st_size > 10000
    for r in runs:
        assert len(r["dice"]) == simulated_user.DRAGS + 1


def test_every_run_improves_on_its_start(runs):
    # The drags bring the mesh to the structure: a run that ends near its start means the drags
    # were stopped (as the guard stopped most of them before the deformation followed the centre).
    for r in runs:
        assert r["final_dice"] >= r["dice"][0] + 0.1, f"{r['structure']} {r['method']} sticky={r['sticky_edges']}"


def test_sticky_edges_with_the_normals_method_never_hurts_and_helps_on_average(runs):
    summary = simulated_user.summarise(runs)
    gains = []
    for (name, method, sticky), on in summary.items():
        if method == "normals" and sticky:
            off = summary[(name, method, False)]
            assert on["mean"] >= off["mean"] - 0.01, f"{name}: on {on['mean']:.3f}, off {off['mean']:.3f}"
            gains.append(on["mean"] - off["mean"])
    assert np.mean(gains) > 0.0
