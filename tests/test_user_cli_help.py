"""``gamodel --help`` and every subcommand's help: fast (none of scipy, matplotlib, ezc3d, cffi
imported: checked in a fresh interpreter), plain text (no reStructuredText backticks), and
``gamodel --version``."""

import json
import subprocess
import sys
from importlib.metadata import version

import pytest

from gamodel.cli import COMMANDS, main

HEAVY = ("scipy", "matplotlib", "ezc3d", "cffi")


def _help_imports(*argv) -> dict:
    """(exit status, heavy modules imported, seconds) of gamodel.cli.main(argv) in a fresh
    interpreter."""
    code = ("import json, sys, time\nt = time.perf_counter()\nfrom gamodel.cli import main\n"
            f"try:\n    main({list(argv)!r})\nexcept SystemExit as e:\n    code = e.code\n"
            "print(json.dumps({'code': code, 'seconds': time.perf_counter() - t, "
            f"'heavy': [m for m in {HEAVY!r} if m in sys.modules]}}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_top_level_help_imports_nothing_heavy():
    got = _help_imports("--help")
    assert got["code"] == 0 and got["heavy"] == []


@pytest.mark.parametrize("command", COMMANDS)
def test_subcommand_help_imports_nothing_heavy(command):
    got = _help_imports(command, "--help")
    assert got["code"] == 0 and got["heavy"] == [], got


@pytest.mark.parametrize("argv", [["--help"]] + [[c, "--help"] for c in COMMANDS])
def test_help_is_plain_text(argv, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    text = capsys.readouterr().out
    assert exit_.value.code == 0 and "usage: gamodel" in text
    assert "`" not in text


def test_top_level_help_lists_every_command_with_a_summary(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert "track a subject from unlabelled detections" in text
    assert all(f"    {c}" in text for c in COMMANDS)


def test_simulate_lists_the_simulators_motions():
    from gamodel.commands.simulate import MOTION_NAMES
    from gamodel.data.sim.motions import MOTIONS
    assert MOTION_NAMES == tuple(sorted(MOTIONS))


def test_version(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out.strip() == f"gamodel {version('gamodel')}"


def test_unknown_command_is_one_line(capsys):
    assert pytest.raises(SystemExit, main, ["trakc"]).value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "trakc" in err
