"""gamodel batch on a local Dask cluster of 2 worker processes, on short simulated takes: every
trial's run folder as gamodel track writes it, a corrupt trial failing alone, resuming, --force,
a subject calibration the participant's trials wait for, a worker killed mid-batch.

The takes are 60 frames and one pass (refit_span = 0) so that the file stays under a minute;
every cluster is shut down at the end of its fixture (no worker process left behind), and
faulthandler ends a hung test instead of letting it hang CI.
"""

from __future__ import annotations

import csv
import faulthandler
import json
import logging
import os
import signal
import threading
import time
from pathlib import Path

import pytest

from gamodel import io
from gamodel.cli import main

distributed = pytest.importorskip("dask.distributed")

HEAD = '[defaults]\nmodel = "two_legs"\nfps = 60\nrefit_span = 0\n'
TIMINGS = ("fps", "timings_s", "timings_us_per_frame", "seconds")


@pytest.fixture(scope="module", autouse=True)
def no_hang():
    """End the run with every thread's traceback if this file hangs (the module's fixtures,
    set up after this autouse one, included)."""
    faulthandler.dump_traceback_later(600, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


WALKS = ("walk1", "walk2", "walk3", "walk4", "walk5")


@pytest.fixture(scope="module")
def takes(tmp_path_factory) -> Path:
    """P1/walk1 ... walk5: simulated walking takes (truth beside them); P1/bad: a corrupt one
    (the issue's 6 trials)."""
    root = tmp_path_factory.mktemp("takes")
    for seed, name in enumerate(WALKS + ("bad",), start=1):
        assert main(["simulate", "walking", "--frames", "60", "--seed", str(seed), "--quiet",
                     "--out", str(root / "P1" / name)]) == 0
    (root / "P1" / "bad" / "detections.csv").write_text("frame,camera,u,v\n0,cam_1,oops,1\n")
    return root


@pytest.fixture(scope="module")
def cluster():
    """A shared local cluster of 2 worker processes (gamodel batch --scheduler ADDRESS)."""
    import psutil
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0", silence_logs=logging.ERROR) as cl:
        with distributed.Client(cl) as client:
            yield client
    deadline = time.monotonic() + 20
    while workers_left(psutil) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert workers_left(psutil) == []


def workers_left(psutil) -> list:
    """Our child processes but multiprocessing's resource tracker (it lives as long as we do)."""
    kids = psutil.Process().children(recursive=True)
    return [p.pid for p in kids if "resource_tracker" not in " ".join(p.cmdline())]


def spec(folder: Path, text: str, name: str = "batch.toml") -> str:
    (folder / name).write_text(text)
    return str(folder / name)


def rows(out: Path) -> dict:
    with open(out / "summary.csv", newline="") as fh:
        return {r["name"]: r for r in csv.DictReader(fh)}


def stripped(report: dict):
    """report.json without its timings (they differ from run to run)."""
    if isinstance(report, dict):
        return {k: stripped(v) for k, v in report.items() if k not in TIMINGS}
    if isinstance(report, list):
        return [stripped(v) for v in report]
    return report


def hidden(out: Path) -> list:
    """Temporary folders left in DIR (a run killed half-way); .batch is the resume state."""
    return [p.name for p in out.iterdir() if p.name.startswith(".") and p.name != ".batch"]


@pytest.fixture(scope="module")
def first_run(takes, tmp_path_factory):
    """The 6 takes by a glob, on the default local cluster (--workers 2): (rc, out, seconds)."""
    out = tmp_path_factory.mktemp("batch") / "out"
    text = HEAD + '[[glob]]\ndetections = "P1/*/detections.csv"\n'
    start = time.perf_counter()
    rc = main(["batch", spec(takes, text), "--out", str(out), "--workers", "2", "--quiet"])
    return rc, out, time.perf_counter() - start


def test_every_trial_runs_and_a_corrupt_one_fails_alone(first_run):
    rc, out, _ = first_run
    got = rows(out)
    assert rc == 1 and sorted(got) == ["bad", *WALKS]
    assert got["bad"]["status"] == "failed" and "detections.csv:2" in got["bad"]["error"]
    for name in WALKS:
        assert got[name]["status"] == "ok" and got[name]["error"] == ""
        assert int(got[name]["frames"]) == 60 and float(got[name]["rmse_mm"]) < 50
        assert (out / name / "report.json").is_file()
        report = json.loads((out / name / "report.json").read_text())
        assert int(got[name]["frames_uncertain"]) == report["frames_uncertain"]
    assert not (out / "bad").exists() and hidden(out) == []
    page = (out / "summary.html").read_text()
    assert "<table>" in page and page.count("<img") >= 3  # a figure per metric


def test_a_trial_folder_is_what_gamodel_track_writes(first_run, takes, tmp_path):
    _, out, _ = first_run
    take = takes / "P1" / "walk2"
    assert main(["track", "--model", "two_legs", "--fps", "60", "--refit-span", "0", "--quiet",
                 "--calib", str(take / "calib.toml"), "--detections",
                 str(take / "detections.csv"), "--out", str(tmp_path / "ref")]) == 0
    names = sorted(p.name for p in (tmp_path / "ref").iterdir())
    assert sorted(p.name for p in (out / "walk2").iterdir()) == names
    for name in names:
        a, b = (out / "walk2" / name).read_bytes(), (tmp_path / "ref" / name).read_bytes()
        if name == "report.json":
            a, b = stripped(json.loads(a)), stripped(json.loads(b))
        assert a == b, name


def test_a_second_run_skips_every_trial_and_force_redoes_them(first_run, takes, cluster):
    _, out, _ = first_run
    good = spec(takes, HEAD + '[[glob]]\ndetections = "P1/walk*/detections.csv"\n', "good.toml")
    addr = ["--scheduler", cluster.scheduler.address, "--quiet"]
    before = {n: (out / n / "report.json").stat().st_mtime_ns for n in ("walk1", "walk2")}
    assert main(["batch", good, "--out", str(out), *addr]) == 0
    assert {r["resumed"] for r in rows(out).values()} == {"True"}
    assert {n: (out / n / "report.json").stat().st_mtime_ns for n in before} == before
    assert main(["batch", good, "--out", str(out), "--force", *addr]) == 0
    assert {r["resumed"] for r in rows(out).values()} == {"False"}
    assert all((out / n / "report.json").stat().st_mtime_ns != t for n, t in before.items())


def test_a_changed_setting_redoes_only_its_trials(first_run, takes, cluster, tmp_path):
    _, out, _ = first_run
    text = HEAD + ('[[trial]]\nname = "walk1"\ndetections = "P1/walk1/detections.csv"\n'
                   'calib = "P1/walk1/calib.toml"\n[[trial]]\nname = "walk2"\nseed = 5\n'
                   'detections = "P1/walk2/detections.csv"\ncalib = "P1/walk2/calib.toml"\n')
    assert main(["batch", spec(takes, text, "seed.toml"), "--out", str(out), "--quiet",
                 "--scheduler", cluster.scheduler.address]) == 0
    got = rows(out)
    assert (got["walk1"]["resumed"], got["walk2"]["resumed"]) == ("True", "False")
    assert json.loads((out / "walk2" / "report.json").read_text())["settings"]["seed"] == 5


def write_static_trc(take: Path, path: Path) -> None:
    """The take's true markers as a labelled TRC: a subject calibration recording."""
    from gamodel.data.recording import Recording, write_trc
    truth = io.read_markers(take / "truth.csv")
    write_trc(path, Recording(truth.names, truth.xyz, 60.0))


def test_the_subject_calibration_runs_before_the_participants_trials(takes, cluster, tmp_path):
    write_static_trc(takes / "P1" / "walk1", takes / "static.trc")
    text = (HEAD + '[participant.P1.fit]\nc3d = "static.trc"\nmax_frames = 20\n'
            '[[glob]]\ndetections = "P1/walk2/detections.csv"\nparticipant = "P1"\n'
            '[[trial]]\nname = "alone"\n'
            'detections = "P1/walk1/detections.csv"\ncalib = "P1/walk1/calib.toml"\n')
    out = tmp_path / "out"
    assert main(["batch", spec(takes, text, "fit.toml"), "--out", str(out), "--quiet",
                 "--scheduler", cluster.scheduler.address]) == 0
    fitted = out / "subjects" / "P1.yaml"
    assert fitted.is_file() and sorted(rows(out)) == ["alone", "walk2"]
    model = {n: json.loads((out / n / "report.json").read_text())["settings"]["model"]
             for n in rows(out)}
    assert model == {"alone": "two_legs", "walk2": str(fitted)}


def test_a_failed_calibration_fails_its_participants_trials(takes, cluster, tmp_path):
    (takes / "broken.trc").write_text("not a trc\n")
    text = (HEAD + '[participant.P1.fit]\nc3d = "broken.trc"\n'
            '[[glob]]\ndetections = "P1/walk[12]/detections.csv"\nparticipant = "P1"\n')
    out = tmp_path / "out"
    assert main(["batch", spec(takes, text, "broken.toml"), "--out", str(out), "--quiet",
                 "--scheduler", cluster.scheduler.address]) == 1
    errors = {r["error"].split(":")[0] for r in rows(out).values()}
    assert errors == {"subject calibration subjects/P1 failed"}


def test_a_recording_is_rendered_before_its_trial_is_tracked(takes, cluster, tmp_path):
    write_static_trc(takes / "P1" / "walk2", takes / "take2.trc")
    text = HEAD + ('[[trial]]\nname = "r"\n'
                   'render = { recording = "take2.trc", markers = "two_legs", ring = 3 }\n')
    out = tmp_path / "out"
    assert main(["batch", spec(takes, text, "render.toml"), "--out", str(out), "--quiet",
                 "--scheduler", cluster.scheduler.address]) == 0
    row = rows(out)["r"]
    assert row["status"] == "ok" and float(row["rmse_mm"]) < 50  # the rendering's truth
    assert (out / "rendered" / "r" / "detections.csv").is_file()


def _kill_first_busy_worker(client, killed: list) -> None:
    """SIGKILL the worker process that first holds one of the batch's tasks."""
    pids = client.run(os.getpid)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not killed:
        for worker, keys in client.processing().items():
            if any(str(k).startswith("gamodel-") for k in keys) and worker in pids:
                os.kill(pids[worker], signal.SIGKILL)
                killed.append(worker)
                return
        time.sleep(0.05)


def test_a_killed_worker_is_retried_and_every_output_is_whole(takes, cluster, tmp_path):
    text = HEAD.replace("refit_span = 0\n", "") + (
        '[[glob]]\ndetections = "P1/walk1/detections.csv"\n')  # two passes: long enough to kill
    out, killed = tmp_path / "out", []
    killer = threading.Thread(target=_kill_first_busy_worker, args=(cluster, killed))
    killer.start()
    rc = main(["batch", spec(takes, text, "kill.toml"), "--out", str(out), "--quiet",
               "--scheduler", cluster.scheduler.address])
    killer.join(timeout=60)
    assert killed, "no worker was killed: the test proved nothing"
    assert rc == 0 and {r["status"] for r in rows(out).values()} == {"ok"}
    report = json.loads((out / "walk1" / "report.json").read_text())
    assert report["frames_tracked"] == 60
    assert io.read_markers(out / "walk1" / "markers.csv").xyz.shape[0] == 60
    assert hidden(out) == []
