"""The association benchmark's rows (gamodel bench --only association), on a few frames."""

from __future__ import annotations

from gamodel.bench import association


def test_murty_and_gating_rows():
    rows = association.murty_rows(quick=True) + [association.gating_row(quick=True)]
    assert [r["item"] for r in rows[:3]] == [name for name, _ in association.murty_matrices()]
    assert all(r["textbook ms"] > 0 and r["k_best ms"] > 0 for r in rows[:3])
    assert rows[3]["section"] == "gating" and rows[3]["ms"] > 0


def test_case_rows_score_every_method():
    rows = association.case_rows("walking", frames=8, sigma_q=0.01)
    assert [r["item"] for r in rows] == [name for name, _ in association.methods()]
    for r in rows:
        assert r["ms/frame"] > 0 and 0.0 <= r["frames ok"] <= 1.0 and 0.0 <= r["dets ok"] <= 1.0
        assert {f"{k} ms" for k in association.STAGES} <= set(r)
    assert rows[0]["dets ok"] > 0.9  # the full method on a small perturbation
