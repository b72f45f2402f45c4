"""Ctrl-C at any point of a command is one line and exit status 130: while the console script's
modules import (gamodel._console), while a command's modules import (gamodel.cli.main), and
during the work (the output folder left as it was)."""

import signal
import subprocess
import sys
import time

from gamodel import cli


def test_interrupt_while_a_command_imports_is_one_line(monkeypatch, capsys):
    def importing(command):
        raise KeyboardInterrupt  # as if Ctrl-C arrived while numpy / scipy import
    monkeypatch.setattr(cli, "build_parser", importing)
    assert cli.main(["demo", "--out", "x"]) == 130
    assert capsys.readouterr().err == "gamodel demo: interrupted\n"


def test_interrupt_before_main_is_one_line():
    """The console script's module takes Ctrl-C over as its first statement."""
    code = ("import os, signal, time, gamodel._console; os.kill(os.getpid(), signal.SIGINT); "
            "time.sleep(5); print('not interrupted')")
    res = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 130 and res.stderr == "gamodel: interrupted\n" and not res.stdout


def test_interrupt_during_a_command_leaves_nothing(tmp_path):
    """A real demo interrupted after its modules have loaded: one line, 130, no output folder."""
    out = tmp_path / "demo"
    code = ("import sys, faulthandler; faulthandler.enable(); import gamodel._console as c; "
            "sys.argv = ['gamodel', 'demo', '--out', sys.argv[1]]; sys.exit(c.run())")
    proc = subprocess.Popen([sys.executable, "-c", code, str(out)],
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    time.sleep(3.0)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err[-3000:]
    assert err.strip().splitlines()[-1] == "gamodel demo: interrupted"
    assert len(err.strip().splitlines()) <= 2  # a progress line may precede it
    assert list(tmp_path.iterdir()) == []


def test_simulate_and_track_never_load_clifford(tmp_path):
    """clifford JIT-compiles with numba at import (about 2 s, and a Ctrl-C inside LLVM's compile
    could crash the process): the simulator and the tracker need none of it."""
    code = ("import sys; from gamodel.cli import main; d = sys.argv[1]; "
            "assert main(['simulate', 'walking', '--frames', '30', '--out', d + '/s', '--quiet']) == 0; "
            "assert main(['track', '--model', 'two_legs', '--calib', d + '/s/calib.toml', "
            "'--detections', d + '/s/detections.csv', '--fps', '100', '--out', d + '/r', "
            "'--quiet']) == 0; "
            "print(sorted(m for m in ('clifford', 'numba', 'sympy') if m in sys.modules))")
    res = subprocess.run([sys.executable, "-c", code, str(tmp_path)], check=False,
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    assert res.stdout.strip() == "[]"
