"""Check a C3D file's header and parameter section before ezc3d reads it.

Why by hand: ezc3d trusts the file. A single flipped byte in the parameter section makes it read
past its buffers (SIGSEGV, the process dies with no message), and an edited dimension list
(POINT:LABELS 255 x 255, or 7 dimensions) makes it allocate 12-16 GB before failing. Neither
ezc3d nor any other installed library validates a parameter section, so this module walks it
with :mod:`struct` (the record layout of the C3D user guide, ch. 3) and refuses anything
inconsistent, with one line naming the byte offset. ezc3d then only sees well-formed files; the
reader still runs it in a child process (:mod:`gamodel.data.c3dread`) for whatever this misses.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field
from pathlib import Path

from gamodel.errors import InputError

BLOCK = 512
TYPE_SIZE = {-1: 1, 1: 1, 2: 2, 4: 4}  # char, byte, int16, float32
MAX_VALUES = 1_000_000  # elements of one parameter: far above any real file (labels: thousands)
MAX_POINTS = 100_000  # markers per frame
MAX_ANALOG = 1_000_000  # analog values per frame


@dataclass
class Param:
    """One parameter record: data type (-1 char, 1 byte, 2 int16, 4 float), dimensions, values."""

    dtype: int
    dims: tuple
    values: tuple = ()
    at: int = 0  # byte offset of the data type (then the number of dimensions, the dimensions)


@dataclass
class Section:
    """What the header and the parameter section say: byte order, counts and the parameters."""

    end: str
    header: dict
    groups: dict = field(default_factory=dict)  # id -> name
    params: dict = field(default_factory=dict)  # (group name, param name) -> Param

    def get(self, group: str, name: str):
        return self.params.get((group, name))


class _Bad(Exception):
    """A structural problem at a byte offset (turned into an InputError naming the file)."""

    def __init__(self, offset: int, message: str, truncated: bool = False):
        super().__init__(f"byte {offset}: {message}")
        self.what = "is truncated or not a C3D file" if truncated else "is corrupt"


def check_c3d(path) -> Section:
    """Validate ``path``'s header and parameter section against each other and the file size;
    InputError (one line) on the first problem, else the parsed :class:`Section`."""
    path = Path(path)
    try:
        data = _read_head(path)
        size = path.stat().st_size
    except OSError as err:
        raise InputError(f"cannot read C3D ({err.strerror or err})", file=str(path)) from None
    try:
        sec = _walk(data, size)
        _check_counts(sec, size)
    except _Bad as err:
        raise InputError(f"{err.what} ({err})", file=str(path)) from None
    return sec


def _read_head(path: Path) -> bytes:
    """The header block and the parameter section (at most 255 blocks after block 255)."""
    with open(path, "rb") as fh:
        head = fh.read(BLOCK)
        if len(head) < BLOCK or head[1] != 0x50 or head[0] < 2:
            return head
        fh.seek(0)
        return fh.read(BLOCK * (head[0] - 1 + 255))


def _walk(data: bytes, size: int) -> Section:
    if len(data) < BLOCK:
        raise _Bad(0, f"no complete 512-byte header (file has {size} bytes)", True)
    if data[1] != 0x50 or data[0] < 2:
        raise _Bad(0, f"header must start with a parameter block >= 2 and 0x50 (got {data[0]}, {data[1]:#x})", True)
    start = (data[0] - 1) * BLOCK
    if len(data) < start + 4:
        raise _Bad(start, f"the parameter section is past the end of the file ({size} bytes)", True)
    n_blocks, processor = data[start + 2], data[start + 3] - 83
    if processor not in (1, 2, 3):
        raise _Bad(start + 3, f"processor type must be 84, 85 or 86 (got {data[start + 3]})")
    if n_blocks < 1 or len(data) < start + n_blocks * BLOCK:
        raise _Bad(start + 2, f"the parameter section ({n_blocks} blocks) must lie in the file ({size} bytes)", True)
    sec = Section(">" if processor == 3 else "<", _header(data, ">" if processor == 3 else "<", processor))
    _records(sec, data[:start + n_blocks * BLOCK], start + 4)
    return sec


def _header(data: bytes, end: str, processor: int) -> dict:
    keys = ("points", "analog", "first", "last", "gap")
    head = dict(zip(keys, struct.unpack(end + "5H", data[2:12])))
    head["scale"] = _float(data[12:16], end, processor)
    head["data_block"], head["analog_per_frame"] = struct.unpack(end + "2H", data[16:20])
    head["rate"] = _float(data[20:24], end, processor)
    head["processor"] = processor
    return head


def _float(raw: bytes, end: str, processor: int) -> float:
    """A float32; DEC (processor 2) stores it with the halves swapped and the exponent 2 higher."""
    if processor == 2:  # DEC is little-endian with the 16-bit halves swapped (sign in byte 1)
        return struct.unpack("<f", raw[2:4] + raw[0:2])[0] / 4.0
    return struct.unpack(end + "f", raw)[0]


def _records(sec: Section, data: bytes, pos: int) -> None:
    """Walk the group and parameter records from ``pos`` to the last one (offset 0 or name length 0)."""
    end = len(data)
    while pos + 2 <= end:
        n_chars, gid = abs(struct.unpack("b", data[pos:pos + 1])[0]), struct.unpack("b", data[pos + 1:pos + 2])[0]
        if n_chars == 0:
            return
        nxt = _record(sec, data, pos, n_chars, gid)
        if nxt is None:
            return
        pos = nxt
    raise _Bad(pos, "the parameter section ends inside a record")


def _record(sec: Section, data: bytes, pos: int, n_chars: int, gid: int):
    """Parse one record at ``pos``; the position of the next one (None after the last)."""
    if gid == 0:
        raise _Bad(pos + 1, "a group id must not be 0")
    name = _text(data, pos + 2, n_chars, pos)
    at = pos + 2 + n_chars
    offset = _unpack(sec, "h", data, at)
    if offset and (offset < 2 or at + offset > len(data)):
        raise _Bad(at, f"next-record offset {offset} leaves the parameter section")
    limit = at + offset if offset else len(data)
    if gid < 0:
        _description(data, at + 2, limit)
        known = sec.groups.get(-gid)
        if (known is not None and known != name) or (known is None and name in sec.groups.values()):
            raise _Bad(pos, f"group id {-gid} or name {name} is used by two groups")
        sec.groups[-gid] = name
    else:
        _parameter(sec, data, at + 2, limit, (gid, name))
    return at + offset if offset else None


def _text(data: bytes, at: int, n: int, pos: int) -> str:
    raw = data[at:at + n]
    if len(raw) < n or not all(32 <= b < 127 for b in raw):
        raise _Bad(pos, f"a group or parameter name must be {n} printable ASCII characters (got {raw[:20]!r})")
    return raw.decode("ascii").upper()


def _unpack(sec: Section, fmt: str, data: bytes, at: int):
    width = struct.calcsize(fmt)
    if at + width > len(data):
        raise _Bad(at, "the parameter section ends inside a record")
    return struct.unpack(sec.end + fmt, data[at:at + width])[0]


def _description(data: bytes, at: int, limit: int) -> int:
    if at >= limit:
        raise _Bad(at, "a record ends before its description length")
    n = data[at]
    if n > 127:  # ezc3d reads this byte as signed: a "negative" length crashes it
        raise _Bad(at, f"a description length must be at most 127 (got {n})")
    if at + 1 + n > limit:
        raise _Bad(at, f"a description of {n} characters overruns its record")
    return at + 1 + n


def _parameter(sec: Section, data: bytes, at: int, limit: int, key: tuple) -> int:
    """A parameter's type, dimensions and values, which must fit before ``limit``."""
    if at + 2 > limit:
        raise _Bad(at, "a parameter record ends before its dimensions")
    dtype, ndim = struct.unpack("b", data[at:at + 1])[0], data[at + 1]
    if dtype not in TYPE_SIZE:
        raise _Bad(at, f"data type must be -1, 1, 2 or 4 (got {dtype})")
    if ndim > 7:
        raise _Bad(at + 1, f"a parameter has at most 7 dimensions (got {ndim})")
    dims = tuple(data[at + 2:at + 2 + ndim])
    count = math.prod(dims)
    if ndim and count > MAX_VALUES:
        raise _Bad(at + 2, f"dimensions {'x'.join(map(str, dims))} are implausible ({count} values, limit {MAX_VALUES})")
    nbytes = count * TYPE_SIZE[dtype]
    start = at + 2 + ndim
    if start + nbytes > limit:
        raise _Bad(at + 2, f"dimensions {'x'.join(map(str, dims)) or 'scalar'} need {nbytes} bytes but the record has {max(limit - start, 0)}")
    sec.params[key] = Param(dtype, dims, _values(sec, data[start:start + nbytes], dtype, count), at)
    return _description(data, start + nbytes, limit)


def _values(sec: Section, raw: bytes, dtype: int, count: int) -> tuple:
    """Numbers of the few parameters checked here (char arrays are left to ezc3d)."""
    if dtype == -1 or count > 16:
        return ()
    if dtype == 4:
        return tuple(_float(raw[4 * i:4 * i + 4], sec.end, sec.header["processor"]) for i in range(count))
    fmt = {1: "B", 2: "h"}[dtype]
    return struct.unpack(f"{sec.end}{count}{fmt}", raw)


def _check_counts(sec: Section, size: int) -> None:
    """Group ids, the POINT/ANALOG counts against the header, and the data against the file size."""
    sec.params = {(sec.groups.get(g, g), n): p for (g, n), p in sec.params.items()}
    orphans = sorted({g for g, _ in sec.params if isinstance(g, int)})
    if orphans:
        raise _Bad(0, f"parameters of group id {orphans[0]} have no group record")
    head = sec.header
    if head["points"] > MAX_POINTS or head["analog"] > MAX_ANALOG:
        raise _Bad(2, f"implausible counts: {head['points']} points, {head['analog']} analog values per frame")
    _check_point(sec, head)
    _check_analog(sec, head)
    n_frames = head["last"] - head["first"] + 1 if head["last"] >= head["first"] else 0
    frames = _scalar(sec, "POINT", "FRAMES")
    if frames is not None and frames > n_frames and n_frames < 65535:  # FRAMES > 65535 overflows the header
        raise _Bad(0, f"POINT:FRAMES is {frames} but the header holds frames {head['first']}..{head['last']}")
    n_frames = max(n_frames, int(frames or 0))
    per_value = 4 if head["scale"] < 0 else 2
    need = (head["data_block"] - 1) * BLOCK + n_frames * (4 * head["points"] + head["analog"]) * per_value
    if head["data_block"] < 2 or size < need:
        raise _Bad(16, f"the data section (block {head['data_block']}, {n_frames} frames) must end "
                   f"by the end of the file ({size} bytes, needs {need})", size >= need)


def _check_point(sec: Section, head: dict) -> None:
    used, start = _scalar(sec, "POINT", "USED"), _scalar(sec, "POINT", "DATA_START")
    if used is not None and used != head["points"]:
        raise _Bad(2, f"POINT:USED is {used} but the header says {head['points']} points")
    if start is not None and start != head["data_block"]:
        raise _Bad(16, f"POINT:DATA_START is {start} but the header says block {head['data_block']}")
    for name, value in (("POINT:SCALE", _scalar(sec, "POINT", "SCALE")), ("header scale", head["scale"])):
        if value is not None and not (math.isfinite(value) and abs(value) < 1e6):
            raise _Bad(12, f"{name} must be a finite scale factor (got {value})")


def _check_analog(sec: Section, head: dict) -> None:
    """ezc3d indexes ANALOG:SCALE and OFFSET by channel and GEN_SCALE[0] without bounds checks."""
    if not head["analog"]:
        return
    per = head["analog_per_frame"]
    if not per or head["analog"] % per:
        raise _Bad(18, f"{head['analog']} analog values per frame is not a multiple of {per} samples per frame")
    channels = head["analog"] // per
    used = _scalar(sec, "ANALOG", "USED")
    if used is not None and used != channels:
        raise _Bad(4, f"ANALOG:USED is {used} but the header says {channels} channels")
    for name, need in (("SCALE", channels), ("OFFSET", channels), ("GEN_SCALE", 1)):
        p = sec.get("ANALOG", name)
        if p is None or p.dtype == -1 or math.prod(p.dims) < need:
            raise _Bad(0, f"ANALOG:{name} must hold {need} numbers for {channels} analog channels")


def _scalar(sec: Section, group: str, name: str):
    """The first value of a numeric parameter, or None when absent or not numeric."""
    p = sec.get(group, name)
    if p is None or p.dtype == -1 or not p.values:
        return None
    value = p.values[0]
    return value % 65536 if p.dtype == 2 and name in ("USED", "FRAMES", "DATA_START") else value
