"""Interactions to a good segmentation (interaction_user.py, CTest label `evaluation`; issue 27).

CI runs the subset of interaction_user.structure_set(full=False): the five small structures, two
large ones at 0.5 mm and two small and two large at 1 mm, from a click and from the sphere, the
inexact hand over five seeds and the exact hand once. docs/evaluation.md quotes the full table
(`--full`).

Asserted: every mesh after every interaction is a valid segmentation (closed, manifold, no
self-intersection by the project's count after every step and by an independent numpy oracle at
the end); the report is complete; with the outline tool, 20 interactions of the inexact hand from
the sphere reach a higher mean Dice on the five small structures than the 40 drags of the drag
evaluation (simulated_user.py, docs/evaluation.md: 0.777, simple, Sticky Edges off, exact hand);
every run ends above its start; Sticky Edges, judged by the paired comparison with the inexact
hand, helps on average and costs no structure more than 0.01 Dice per 40 drags. Not met, and so reported in docs/evaluation.md rather than asserted:
the issue's targets (Dice 0.85 within 15 interactions on every structure, a mean of 0.88 after 20).
"""
import os
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "Python"))
import interaction_user  # noqa: E402
import simulated_user  # noqa: E402
import triangle_oracle  # noqa: E402

# The drag evaluation's mean final Dice after 40 drags, simple method, Sticky Edges off
# (docs/evaluation.md, the exact hand): what 20 interactions with the outline must beat.
DRAG_USER_AFTER_40 = 0.777


@pytest.fixture(scope="module")
def runs():
    runs = interaction_user.evaluate()
    interaction_user.write_report(runs, os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    return runs


def test_every_mesh_after_every_interaction_is_a_valid_segmentation(runs):
    for r in runs:
        label = f"{r['structure']} {r['start']} {r['hand']} seed {r['seed']}"
        assert r["closed"] and r["manifold"], label
        assert r["self_intersections"] == 0, label  # the largest count over the run's steps
        assert triangle_oracle.intersecting_pairs(r["vertices"], r["faces_array"]) == [], label


def test_the_report_is_written_with_every_configuration(runs):
    out = Path(os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    table = (out / "interactions.md").read_text().split("\n\n")[0]
    names = interaction_user.structure_set(full=False)
    summary = interaction_user.summarise(runs)
    assert len(summary) == len(names) * 2 * 2
    assert table.count("| inia19_") == len(summary)
    for key, v in summary.items():
        assert v["runs"] == (len(interaction_user.SEEDS) if key[2] == "inexact" else 1), key
    for r in runs:
        assert r["interactions"][-1] == interaction_user.INTERACTIONS, f"{r['structure']} stopped early"
        assert len(r["tools"]) == len(r["dice"]) == len(r["interactions"])


def test_twenty_interactions_with_the_outline_beat_forty_drags(runs):
    small = simulated_user.structure_names()
    values = [interaction_user.dice_at(r, 20) for r in runs
              if r["structure"] in small and r["start"] == "sphere" and r["hand"] == "inexact"]
    assert len(values) == len(small) * len(interaction_user.SEEDS)
    assert np.mean(values) > DRAG_USER_AFTER_40, f"{np.mean(values):.3f}"


def test_sticky_edges_helps_the_inexact_hand_on_average_and_costs_no_structure_a_hundredth():
    # The paired comparison (each drag both ways on the same mesh), three seeds per structure.
    table = interaction_user.sticky_table(hands=("inexact",))
    interaction_user.write_sticky_report(table, os.environ.get("MESHSEG_EVALUATION_OUTPUT", "evaluation-output"))
    means = {name: np.mean(sums) for (name, _), sums in table.items()}
    assert np.mean(list(means.values())) > 0.0, means
    for name, mean in means.items():
        assert mean >= -0.01, f"{name}: {mean:+.4f} per 40 drags"


def test_every_run_ends_above_its_start(runs):
    for r in runs:
        assert r["dice"][-1] > r["dice"][0], f"{r['structure']} {r['start']} {r['hand']} seed {r['seed']}"
