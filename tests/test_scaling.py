"""The scaling benchmark (issue 18): its rows, and its verdicts on the targets."""

from gamodel.bench import scaling


def _row(cams, fps, acc):
    return {"section": "cameras", "item": cams, "cpu frames/s": fps, "assoc %": acc}


def test_target_rows_judge_each_target():
    rows = [_row(3, 1600.0, 99.9), _row(12, 400.0, 100.0), _row(40, 260.0, 99.7)]
    verdict = {r["item"]: r["note"] for r in scaling.target_rows(rows)}
    assert verdict[">= 1,500 frames/s at 3 cameras"] == "PASS"
    assert verdict[">= 500 frames/s at 12 cameras"] == "FAIL"
    assert verdict[">= 250 frames/s at 40 cameras"] == "PASS"
    assert verdict["assoc % never below 3 cameras'"] == "FAIL at [40]"


def test_a_short_sweep_tracks_every_rig_as_well_as_three_cameras():
    rows = [scaling.run_rig(m, 20) for m in (3, 8)]
    for r in rows:
        assert r["frames"] == 20 and r["lost"] == 0 and r["cpu frames/s"] > 0
        assert r["assoc us"] >= r["score us"] > 0
    assert rows[1]["assoc %"] >= rows[0]["assoc %"] - 0.05
    assert scaling.target_rows(rows)[-1]["note"] == "PASS"
