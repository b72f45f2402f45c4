"""atomic_write and output_dir: complete files or nothing, even when interrupted or killed."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from gamodel.errors import InputError
from gamodel.io import atomic_write, output_dir

REPO = Path(__file__).resolve().parents[1]


def _listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_atomic_write_replaces_and_leaves_no_temp(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")
    with atomic_write(target) as fh:
        fh.write("new")
        assert target.read_text() == "old"  # not visible until the block ends
    assert target.read_text() == "new"
    assert _listing(tmp_path) == ["a.txt"]
    assert oct(target.stat().st_mode & 0o777) != "0o600"  # umask applied, not mkstemp's 0600


def test_atomic_write_binary(tmp_path):
    with atomic_write(tmp_path / "b.bin", "wb") as fh:
        fh.write(b"\x00\x01")
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"


@pytest.mark.parametrize("exc", [RuntimeError, KeyboardInterrupt])
def test_atomic_write_error_keeps_old_file(tmp_path, exc):
    target = tmp_path / "a.txt"
    target.write_text("old")
    with pytest.raises(exc):
        with atomic_write(target) as fh:
            fh.write("half")
            raise exc()
    assert target.read_text() == "old"
    assert _listing(tmp_path) == ["a.txt"]


def test_atomic_write_bad_folder_is_input_error(tmp_path):
    with pytest.raises(InputError, match="cannot write"):
        with atomic_write(tmp_path / "missing" / "a.txt") as fh:
            fh.write("x")
    with pytest.raises(ValueError):
        with atomic_write(tmp_path / "a.txt", "a"):
            pass


def test_output_dir_new_folder(tmp_path):
    target = tmp_path / "deep" / "run"
    with output_dir(target) as tmp:
        assert tmp.parent == target.parent and tmp != target and not target.exists()
        (tmp / "x.csv").write_text("1")
    assert _listing(target) == ["x.csv"]
    assert _listing(target.parent) == ["run"]


def test_output_dir_empty_existing_folder_is_fine(tmp_path):
    (tmp_path / "run").mkdir()
    with output_dir(tmp_path / "run") as tmp:
        (tmp / "x").write_text("1")
    assert _listing(tmp_path / "run") == ["x"]


def test_output_dir_refuses_existing_without_overwrite(tmp_path):
    target = tmp_path / "run"
    target.mkdir()
    (target / "old").write_text("keep")
    with pytest.raises(InputError, match="exists; use --overwrite"):
        with output_dir(target):
            pytest.fail("body must not run")
    assert _listing(target) == ["old"] and _listing(tmp_path) == ["run"]


def test_output_dir_refuses_a_file(tmp_path):
    (tmp_path / "run").write_text("x")
    with pytest.raises(InputError, match="not a folder"):
        with output_dir(tmp_path / "run"):
            pass


def test_output_dir_overwrite_replaces_only_on_success(tmp_path):
    target = tmp_path / "run"
    target.mkdir()
    (target / "old").write_text("keep")
    for exc in (RuntimeError, KeyboardInterrupt):
        with pytest.raises(exc):
            with output_dir(target, overwrite=True) as tmp:
                (tmp / "new").write_text("half")
                raise exc()
        assert _listing(target) == ["old"] and _listing(tmp_path) == ["run"]
    with output_dir(target, overwrite=True) as tmp:
        (tmp / "new").write_text("done")
    assert _listing(target) == ["new"] and _listing(tmp_path) == ["run"]


def test_output_dir_refuses_a_folder_that_appeared_during_the_run(tmp_path):
    target = tmp_path / "run"
    with pytest.raises(InputError, match="exists"):
        with output_dir(target) as tmp:
            (tmp / "new").write_text("x")
            target.mkdir()
            (target / "other").write_text("someone else")
    assert _listing(target) == ["other"] and _listing(tmp_path) == ["run"]


SCRIPT = """
import signal, sys, time
from pathlib import Path
from gamodel.io import output_dir, atomic_write
# a shell's background job inherits SIGINT ignored: take it back, as a terminal's process has it
signal.signal(signal.SIGINT, signal.default_int_handler)
with output_dir(sys.argv[1], overwrite=True) as tmp:
    with atomic_write(tmp / "part.csv") as fh:
        fh.write("frame\\n")
    print("started", flush=True)
    time.sleep(30)
"""


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_interrupted_process_leaves_previous_run(tmp_path, sig):
    target = tmp_path / "run"
    target.mkdir()
    (target / "complete.csv").write_text("previous")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-c", SCRIPT, str(target)], stdout=subprocess.PIPE, env=env)
    assert proc.stdout.readline().strip() == b"started"
    proc.send_signal(sig)
    proc.wait(timeout=20)
    assert _listing(target) == ["complete.csv"]
    assert (target / "complete.csv").read_text() == "previous"
    leftovers = [p for p in _listing(tmp_path) if p != "run"]
    if sig == signal.SIGINT:
        assert leftovers == []  # KeyboardInterrupt cleans up
    else:
        assert leftovers and all(p.startswith(f".run.tmp-{proc.pid}-") for p in leftovers)  # hidden
        with output_dir(target, overwrite=True) as tmp:  # the next run removes the dead one's folder
            (tmp / "new.csv").write_text("x")
        assert _listing(tmp_path) == ["run"] and _listing(target) == ["new.csv"]


def test_stale_folders_of_live_processes_are_kept(tmp_path):
    live = tmp_path / f".run.tmp-{os.getppid()}-abc"
    live.mkdir()
    other = tmp_path / ".runner.tmp-999999999-abc"  # another target's folder
    other.mkdir()
    with output_dir(tmp_path / "run") as tmp:
        (tmp / "x").write_text("1")
    assert _listing(tmp_path) == [".run.tmp-%d-abc" % os.getppid(), ".runner.tmp-999999999-abc", "run"]


def test_overwrite_without_renameat2(tmp_path, monkeypatch):
    import gamodel.io.atomic as atomic

    monkeypatch.setattr(atomic, "_exchange", lambda a, b: False)
    target = tmp_path / "run"
    target.mkdir()
    (target / "old").write_text("keep")
    with output_dir(target, overwrite=True) as tmp:
        (tmp / "new").write_text("done")
    assert _listing(target) == ["new"] and _listing(tmp_path) == ["run"]
