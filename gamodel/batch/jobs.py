"""One unit of a batch: a ``gamodel track`` trial, a ``gamodel fit-model`` subject calibration or
a ``gamodel render`` of a trial's recording, as the argv its command parses, checked by that
command's own parser before any work."""

from __future__ import annotations

import argparse
import functools
import importlib
from dataclasses import dataclass
from pathlib import Path

from gamodel.errors import GamodelError, InputError

# options the batch sets itself: a spec that sets them is refused
OWNED = ("out", "overwrite", "quiet")
# the steps a trial may wait for: DIR/<folder>/ holds their outputs, the word names them
STEPS = {"fit-model": ("subjects", "subject calibration"), "render": ("rendered", "rendering")}
MODEL_SUFFIXES = (".yaml", ".yml", ".py")


@dataclass(frozen=True)
class Job:
    """A command to run on a worker. ``argv`` holds the command's options but not ``--out``
    (``out``), so the resume key does not change when DIR moves; ``inputs`` are the files whose
    bytes the key covers; ``needs`` names the jobs (a subject calibration, a rendering) this one
    waits for."""

    name: str
    command: str
    argv: tuple[str, ...]
    out: Path
    inputs: tuple[Path, ...] = ()
    needs: tuple[str, ...] = ()
    truth: Path | None = None

    @property
    def is_trial(self) -> bool:
        return self.command == "track"

    def output_whole(self) -> bool:
        """Its output is there: a run folder is renamed into place whole (report.json in it
        means all of it), so is a rendered one (detections.csv); a fitted model is a file."""
        inside = {"track": "report.json", "render": "detections.csv"}.get(self.command)
        return (self.out / inside).is_file() if inside else self.out.is_file()

    def full_argv(self) -> list[str]:
        """The argv the worker runs: the options, then the batch's own --out, --overwrite (a
        stale run folder is replaced, atomically) and --quiet."""
        return [*self.argv, "--out", str(self.out), "--overwrite", "--quiet"]


class _Raising(argparse.ArgumentParser):
    """argparse whose usage errors raise a one-line InputError (a spec's mistake, not an exit)."""

    def error(self, message):
        raise InputError(" ".join(message.split()))


@functools.lru_cache(maxsize=None)
def command_parser(command: str) -> argparse.ArgumentParser:
    """The parser of ``gamodel COMMAND``, built by the command's own add_parser."""
    module = importlib.import_module(f"gamodel.commands.{command.replace('-', '_')}")
    sub = _Raising(prog="gamodel").add_subparsers()
    module.add_parser(sub)
    return sub.choices[command]


def parse(command: str, argv) -> argparse.Namespace:
    """``gamodel COMMAND ARGV``'s arguments; a bad one raises InputError."""
    return command_parser(command).parse_args(list(argv))


def options(command: str) -> dict:
    """Argument dest -> argparse action of a command (positionals too), the batch's own
    options left out."""
    acts = command_parser(command)._actions
    return {a.dest: a for a in acts if a.dest not in OWNED + ("help",)}


def tokens(action, value, base: Path) -> list[str]:
    """The argv words of one option set to ``value`` in the spec (paths relative to ``base``);
    ValueError with what was expected."""
    flag = max(action.option_strings, key=len) if action.option_strings else None
    if isinstance(action, argparse._StoreTrueAction):
        if not isinstance(value, bool):
            raise ValueError(f"must be true or false (got {value!r})")
        return [flag] if value else []
    if isinstance(value, (bool, list, dict)):
        raise ValueError(f"must be a string or a number (got {value!r})")
    model = action.dest in ("model", "markers") and str(value).endswith(MODEL_SUFFIXES)
    if action.type is Path or model:
        value = str((base / str(value)).resolve())
    if not flag:
        return [str(value)]
    # --shift=-1,0,0: a value that starts with '-' would read as a flag of its own
    return [f"{flag}={value}"] if str(value).startswith("-") else [flag, str(value)]


def model_file(model: str) -> Path | None:
    """The file a --model value is read from (a user's file, or a packaged model's YAML)."""
    from gamodel.kinematics.spec import available_models, standard_model_path
    if Path(model).is_file():
        return Path(model)
    return standard_model_path(model) if model in available_models() else None


def input_files(command: str, args, pending=()) -> tuple[Path, ...]:
    """The files a parsed command reads: its Path options given, and the model's file; those
    of the ``pending`` dests (another job writes them) left out."""
    found = [getattr(args, d) for d, a in options(command).items()
             if a.type is Path and getattr(args, d, None) is not None and d not in pending]
    if "model" not in pending and getattr(args, "model", None):
        found.append(model_file(args.model))
    return tuple(Path(p) for p in found if p is not None)


def check(command: str, args, pending=()) -> None:
    """What the command checks before reading anything, and that the files it reads exist
    (but those of the ``pending`` dests: another job writes them first)."""
    if command == "track":
        from gamodel.commands import track
        track.check(argparse.Namespace(**{**vars(args), **dict.fromkeys(pending)}))
    for p in input_files(command, args, tuple(pending) + ("model",)):
        if not p.is_file():
            raise InputError("file not found", file=str(p))


def origin_dest(err: GamodelError, pieces: list) -> str | None:
    """The option a command's error is about: its flag (``--fps``, ``argument --fps: ...``),
    or the option whose words hold the file it names; ``pieces``: (dest, argv words)."""
    words = err.message.split()
    flag = err.key or (words[1].rstrip(":") if words[:1] == ["argument"] and len(words) > 1 else "")
    if flag.startswith("--"):
        return flag[2:].replace("-", "_")
    return next((dest for dest, argv in pieces if err.file and err.file in argv), None)


def bare_message(err: GamodelError) -> str:
    """The error's text without its flag (the spec names the key instead)."""
    text = err.message
    if text.startswith("argument "):
        text = text.split(":", 1)[-1]
    return text.strip()
