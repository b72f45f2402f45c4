"""Issue 16, recordings: a seeded corpus of corrupt C3D and TRC files (byte flips, truncations,
parameter edits, extreme numbers). Each must read correctly or be refused with exit 2 and one
line; none may crash the process (ezc3d dies with SIGSEGV on some), hang, or grow without bound.

The C3D corpus is checked three ways: every file by the parameter-section walker in-process;
every file it accepts by ezc3d in one memory- and time-limited child (no signal allowed); and a
sample of both through ``gamodel render`` (``gamodel.cli.main``; safe in-process because the
reader runs ezc3d in a child of its own).
"""

from __future__ import annotations

import json
import random
import struct
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from gamodel import cli
from gamodel.data import c3dcheck
from gamodel.data.recording import Recording, read_recording, write_trc
from gamodel.errors import InputError

MOCAP = Path(__file__).resolve().parents[2] / "shared" / "data" / "mocap"
SAMPLE = MOCAP / "c3dorg_Sample01_Eb015pi_walk.c3d"  # 156 kB, analog channels, INTEL floats
SEED, N_FLIPS, N_CUTS = 16, 320, 40
pytestmark = pytest.mark.skipif(not SAMPLE.is_file(), reason="shared mocap data not available")

MEMORY = 2 << 30  # the address-space limit of the children that run the whole CLI


def one_line(code, err, *expected):
    """Exit 2 with one line (no traceback) that says each of ``expected``."""
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    for text in expected:
        assert text in err, err


def run_limited(args, timeout=60.0):
    """``gamodel ARGS`` in a child with a 2 GB address space: (exit status, stderr, seconds)."""
    code = ("import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (%d, %d)); "
            "from gamodel.cli import main; sys.exit(main(sys.argv[1:]))" % (MEMORY, MEMORY))
    start = time.perf_counter()
    res = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True,
                         timeout=timeout, check=False)
    return res.returncode, res.stderr, time.perf_counter() - start


def render(capsys, path, out, labels="RFT1,RFT2,RFT3"):
    code = cli.main(["render", str(path), "--markers", labels, "--ring", "3", "--frames", "0:20",
                     "--out", str(out), "--quiet"])
    return code, capsys.readouterr().err


# ------------------------------------------------------------------ the corpus

def _param_end(raw: bytes) -> int:
    start = (raw[0] - 1) * 512
    return start + raw[start + 2] * 512


def _edits(raw: bytes) -> dict:
    """Named parameter edits of SAMPLE: dimensions, counts and rates a corrupt file could hold."""
    sec = c3dcheck.check_c3d(SAMPLE)
    labels, rate = sec.get("POINT", "LABELS").at, sec.get("POINT", "RATE").at
    used, frames = sec.get("POINT", "USED").at, sec.get("POINT", "FRAMES").at
    out = {"labels_255x255": {labels + 2: b"\xff\xff"}, "labels_7_dims": {labels + 1: b"\x07"},
           "labels_0x0": {labels + 2: b"\x00\x00"}, "used_plus_1": {used + 2: struct.pack("<h", 27)},
           "frames_x100": {frames + 2: struct.pack("<h", 32000)}, "header_points_9999": {2: struct.pack("<H", 9999)},
           "header_analog_odd": {4: struct.pack("<H", 63)}, "data_start_0": {16: b"\x00\x00"},
           "processor_99": {_param_end(raw) - 9 * 512 + 3: b"\x63"}}
    for name, value in (("inf", float("inf")), ("1e-30", 1e-30), ("nan", float("nan")), ("-50", -50.0)):
        out[f"rate_{name}"] = {rate + 2: struct.pack("<f", value)}
    return out


def _apply(raw: bytes, edit: dict) -> bytes:
    data = bytearray(raw)
    for at, new in edit.items():
        data[at:at + len(new)] = new
    return bytes(data)


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    """{name: path}: N_FLIPS single-byte flips over the header and parameter section, N_CUTS
    truncations, and the named parameter edits, all seeded."""
    folder, raw = tmp_path_factory.mktemp("c3d"), SAMPLE.read_bytes()
    rng, end, files = random.Random(SEED), _param_end(raw), {}
    for i in range(N_FLIPS):
        at = rng.randrange(end)
        files[f"flip{i}_byte{at}"] = _apply(raw, {at: bytes([(raw[at] + rng.randrange(1, 256)) % 256])})
    for at in (2836, 3652):  # the two of issue 16 (SIGSEGV in ezc3d)
        files[f"issue_byte{at}"] = _apply(raw, {at: bytes([raw[at] ^ 0xFF])})
    cuts = sorted({rng.randrange(len(raw)) for _ in range(N_CUTS - 4)} | {0, 511, 512, end - 1})
    files.update({f"cut{n}": raw[:n] for n in cuts})
    files.update({name: _apply(raw, edit) for name, edit in _edits(raw).items()})
    paths = {}
    for name, data in files.items():
        paths[name] = folder / f"{name}.c3d"
        paths[name].write_bytes(data)
    return paths


@pytest.fixture(scope="module")
def verdicts(corpus):
    """{name: None (accepted) or the one-line error} of the walker, and its slowest call."""
    out, slowest = {}, 0.0
    for name, path in corpus.items():
        start = time.perf_counter()
        try:
            c3dcheck.check_c3d(path)
            out[name] = None
        except InputError as err:
            out[name] = str(err)
        slowest = max(slowest, time.perf_counter() - start)
    assert slowest < 0.5, slowest
    return out


BATCH = """import json, resource, sys, time
resource.setrlimit(resource.RLIMIT_AS, ({mem}, {mem}))
import ezc3d
from gamodel.data.c3dread import _arrays
for path in sys.argv[1:]:
    start = time.perf_counter()
    try:
        _arrays(ezc3d.c3d(path))
        status = "ok"
    except Exception as err:
        status = type(err).__name__
    print(json.dumps([path, status, time.perf_counter() - start]), flush=True)
"""


def test_the_walker_refuses_the_known_crashes_in_one_line(verdicts, corpus):
    for name in ("issue_byte2836", "issue_byte3652", "labels_255x255", "labels_7_dims", "header_points_9999",
                 "header_analog_odd", "data_start_0", "processor_99", "used_plus_1", "frames_x100", "cut0", "cut512"):
        assert verdicts[name] is not None, name
        assert "\n" not in verdicts[name] and verdicts[name].startswith(str(corpus[name]) + ":"), verdicts[name]
    accepted = [n for n, v in verdicts.items() if v is None]
    assert 0.5 * N_FLIPS < len(accepted) < len(verdicts), len(accepted)  # most flips hit names, text, values


def test_ezc3d_survives_every_file_the_walker_accepts(verdicts, corpus):
    """One child, 2 GB, runs ezc3d on each accepted file: no signal, none slower than 3 s."""
    accepted = [str(corpus[n]) for n, v in verdicts.items() if v is None]
    res = subprocess.run([sys.executable, "-c", BATCH.format(mem=MEMORY), *accepted], capture_output=True,
                         text=True, timeout=120, check=False)
    done = [json.loads(line) for line in res.stdout.splitlines()]
    assert res.returncode == 0, (res.returncode, accepted[len(done)] if len(done) < len(accepted) else "")
    assert len(done) == len(accepted) and max(s for _, _, s in done) < 3.0


SAMPLED = ("issue_byte2836", "issue_byte3652", "labels_255x255", "labels_7_dims", "labels_0x0",
           "rate_inf", "rate_1e-30", "rate_nan", "rate_-50", "cut0", "cut511", "data_start_0")


def test_the_cli_answers_a_sample_of_the_corpus(verdicts, corpus, capsys, tmp_path):
    """Through ``gamodel render``: the named cases and every 40th flip either render or exit 2."""
    names = list(SAMPLED) + [n for n in corpus if n.startswith("flip")][::40]
    for name in names:
        start = time.perf_counter()
        code, err = render(capsys, corpus[name], tmp_path / name)
        assert time.perf_counter() - start < 10.0, name
        if code == 0:
            assert verdicts[name] is None, name
            continue
        one_line(code, err, corpus[name].name)
    if "rate_1e-30" in names:
        code, err = render(capsys, corpus["rate_1e-30"], tmp_path / "again")
        one_line(code, err, "POINT:RATE must be a frame rate", "(got 1e-30)")


def test_a_segfault_in_the_reader_is_one_line(corpus, monkeypatch, capsys, tmp_path):
    """With the walker switched off, ezc3d really crashes (issue 16's byte 2836) and really
    grows (POINT:LABELS 255 x 255): in its child, so this process reports one line."""
    monkeypatch.setattr(c3dcheck, "check_c3d", lambda path: None)
    code, err = render(capsys, corpus["issue_byte2836"], tmp_path / "a")
    one_line(code, err, "cannot read C3D (ezc3d crashed with SIGSEGV")
    start = time.perf_counter()
    code, err = render(capsys, corpus["labels_255x255"], tmp_path / "b")
    one_line(code, err, "cannot read C3D (it needs more than 1.0 GB of memory")
    assert time.perf_counter() - start < 20.0


def test_the_whole_cli_stays_bounded_on_the_worst_files(corpus, tmp_path):
    """The real entry point, memory-limited: exit 2 and one line, within seconds."""
    for name in ("labels_7_dims",):
        code, err, seconds = run_limited(["render", corpus[name], "--markers", "RFT1", "--ring", "3",
                                          "--out", tmp_path / name])
        one_line(code, err, "is corrupt")
        assert seconds < 20.0, seconds


# ------------------------------------------------------------------ TRC

@pytest.fixture(scope="module")
def trc(tmp_path_factory):
    """SAMPLE's first 60 frames as a TRC (mm)."""
    rec = read_recording(SAMPLE).frames(0, 60)
    path = tmp_path_factory.mktemp("trc") / "walk.trc"
    write_trc(path, rec)
    return path


def _trc_corpus(raw: bytes) -> dict:
    rng, files = random.Random(SEED), {}
    header_end = raw.index(b"\n", raw.index(b"X1")) + 1
    for i in range(150):
        at = rng.randrange(header_end + 2000)
        files[f"flip{i}"] = raw[:at] + bytes([rng.randrange(256)]) + raw[at + 1:]
    for i, n in enumerate(sorted(rng.randrange(len(raw)) for _ in range(30))):
        files[f"cut{i}"] = raw[:n]
    text = raw.decode()
    for value in ("inf", "1e-30", "nan", "1e400"):
        files[f"rate_{value}"] = text.replace("\n50.0\t50.0\t", f"\n{value}\t50.0\t", 1).encode()
    files["coordinate_1e30"] = text.replace("\t", "\t1e30", 3).encode()
    return files


def test_trc_corpus_reads_or_is_one_line(trc, tmp_path):
    raw, good = trc.read_bytes(), read_recording(trc)
    results = {"read": 0, "refused": 0}
    for name, data in _trc_corpus(raw).items():
        path = tmp_path / f"{name}.trc"
        path.write_bytes(data)
        start = time.perf_counter()
        try:
            rec = read_recording(path)
        except InputError as err:
            assert "\n" not in str(err) and str(err).startswith(str(path) + ":"), str(err)
            results["refused"] += 1
        else:
            assert isinstance(rec, Recording) and np.isfinite(rec.fps) and 1e-3 <= rec.fps <= 1e6
            assert np.nanmax(np.abs(rec.points), initial=0.0) <= 1e5
            results["read"] += 1
        assert time.perf_counter() - start < 2.0, name
    assert results["read"] and results["refused"] > 30, results
    assert good.fps == 50.0


@pytest.mark.parametrize("value", ["inf", "1e-30"])
def test_render_refuses_a_trc_data_rate_of(value, trc, tmp_path, capsys):
    bad = tmp_path / "bad.trc"
    bad.write_text(trc.read_text().replace("\n50.0\t50.0\t", f"\n{value}\t50.0\t", 1))
    code, err = render(capsys, bad, tmp_path / "out")
    one_line(code, err, "bad.trc:3: DataRate must be a frame rate in 0.001..1e+06 Hz", f"(got {float(value):g})")
    assert not (tmp_path / "out").exists()
