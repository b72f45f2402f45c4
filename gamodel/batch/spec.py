"""The batch spec: a TOML file of trials, read into checked :class:`~gamodel.batch.jobs.Job` s.

Levels, each overriding the one before (Pose2Sim's session -> participant -> trial):
``[defaults]``, ``[participant.NAME]`` (and its subject calibration ``[participant.NAME.fit]``,
``gamodel fit-model`` options) and each ``[[trial]]`` or ``[[glob]]`` entry. Keys are
``gamodel track`` options by their long name without dashes; paths are relative to the spec's
folder. Every mistake is one InputError ``batch.toml:LINE: trial[3].calib: file not found``,
raised before any work starts (docs/cli.md, ``gamodel batch``).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from gamodel.batch import jobs as J
from gamodel.batch.places import Place, place, scan
from gamodel.errors import GamodelError, InputError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

TOP = ("defaults", "participant", "trial", "glob")
OWN_KEYS = ("name", "participant", "truth")  # spec keys that are no option of gamodel track
SUBJECTS = J.STEPS["fit-model"][0]  # DIR/subjects/<participant>.yaml: the fitted models
RENDERED = J.STEPS["render"][0]  # DIR/rendered/<trial>/: a trial's rendered recording
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*$")


class Spec:
    """A spec file being read: its path, its tables' places, its folder for relative paths."""

    def __init__(self, path: Path, out: Path):
        self.path, self.out, self.base = path, out, path.resolve().parent
        text = _read(path)
        try:
            self.doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            at = re.search(r"\(at line (\d+), column \d+\)", str(err))
            what = str(err)[:at.start()].strip() if at else str(err)
            raise InputError(f"is not valid TOML ({what})", file=str(path),
                             line=int(at.group(1)) if at else None) from None
        self.places = scan(str(path), text)

    def at(self, label: str) -> Place:
        return place(self.places, str(self.path), label)


def _read(path: Path) -> str:
    if not path.is_file():
        raise InputError("file not found", file=str(path))
    return path.read_text(encoding="utf-8")


def load(path, out) -> list[J.Job]:
    """Every job of the spec at ``path`` for the output folder ``out``: the subject
    calibrations and renderings first, then the trials in the spec's order; InputError on any
    mistake."""
    spec = Spec(Path(path), Path(out).resolve())
    _check_top(spec)
    defaults = level(spec, spec.doc.get("defaults", {}), spec.at("defaults"))
    people = _table(spec, "participant", spec.doc.get("participant", {}))
    levels = {n: {**defaults, **level(spec, t, spec.at(f"participant.{n}"), skip=("fit",))}
              for n, t in people.items()}
    fits = {n: fit_job(spec, n, levels[n]) for n, t in people.items() if "fit" in t}
    trials = [track_job(spec, p, t, defaults, levels, fits) for p, t in entries(spec)]
    _check_names(trials)
    jobs = [*fits.values(), *(r for _, _, r in trials if r), *(j for j, _, _ in trials)]
    check_outputs(spec.out, jobs)
    return jobs


def _check_top(spec: Spec) -> None:
    for key, value in spec.doc.items():
        if key not in TOP:
            raise spec.at("").error(key, f"is not a table of a batch spec (expected one of "
                                         f"{', '.join(TOP)})")
        kind = list if key in ("trial", "glob") else dict
        if not isinstance(value, kind):
            form = f"[[{key}]] entries" if kind is list else f"a [{key}] table"
            raise spec.at("").error(key, f"must be {form}")


def _table(spec: Spec, label: str, value) -> dict:
    """A table of tables (``[participant.NAME]``), each name checked."""
    for name, table in value.items():
        if not isinstance(table, dict) or not NAME.match(name):
            raise spec.at(f"{label}.{name}").error("", "must be a table named with letters, "
                                                       "digits, '.', '_' or '-'")
    return value


def level(spec: Spec, table: dict, at: Place, own=(), skip=()) -> dict:
    """One level's options: dest -> (value, its Place); ``own``: the spec's own keys this level
    may hold (a trial's name, ...), ``skip``: tables read elsewhere; unknown keys refused."""
    known = J.options("track")
    out = {}
    for key, value in table.items():
        dest = key.replace("-", "_")
        if dest in J.OWNED:
            raise at.error(key, "is set by gamodel batch (DIR/<name>, replaced when stale)")
        if dest not in known and dest not in tuple(own) + tuple(skip):
            raise at.error(key, f"is not an option of gamodel track (expected one of "
                                f"{', '.join(sorted(known))})")
        if dest not in skip:
            out[dest] = (value, at)
    return out


def entries(spec: Spec):
    """(Place, trial table) of every ``[[trial]]``, then of every ``[[glob]]`` match."""
    for i, table in enumerate(spec.doc.get("trial", [])):
        yield spec.at(f"trial[{i}]"), table
    for i, table in enumerate(spec.doc.get("glob", [])):
        yield from expand(spec, spec.at(f"glob[{i}]"), table)


def expand(spec: Spec, at: Place, table: dict):
    """A ``[[glob]]``: one trial per file its ``detections`` pattern matches (sorted); the
    strings ``name`` (default ``{folder}``), ``participant``, ``calib`` (default calib.toml,
    beside each match) and ``truth`` may name ``{folder}``, ``{parent}`` and ``{stem}``."""
    pattern = table.get("detections")
    if not isinstance(pattern, str):
        raise at.error("detections", "must be a glob pattern, e.g. 'session1/*/detections.csv'")
    matches = sorted(p for p in spec.base.glob(pattern) if p.is_file())
    if not matches:
        raise at.error("detections", f"matches no file (pattern {pattern!r})")
    for match in matches:
        yield at, _one_match(at, table, match)


def _one_match(at: Place, table: dict, match: Path) -> dict:
    folder = match.parent
    subs = {"folder": folder.name, "parent": folder.parent.name, "stem": match.stem}
    out = {**table, "name": table.get("name", "{folder}"), "detections": str(match),
           "calib": table.get("calib", "calib.toml")}
    for key in ("name", "participant", "calib", "truth"):
        if isinstance(out.get(key), str):
            try:
                out[key] = out[key].format(**subs)
            except (KeyError, IndexError, ValueError):
                raise at.error(key, "may name {folder}, {parent} and {stem} only") from None
    for key in ("calib", "truth"):
        if key in out:
            out[key] = str(folder / out[key])
    return out


def fit_job(spec: Spec, person: str, options: dict) -> J.Job:
    """The subject calibration of ``[participant.NAME.fit]``: ``gamodel fit-model`` with those
    options (the model from the participant's level unless given), out DIR/subjects/NAME.yaml."""
    at = spec.at(f"participant.{person}.fit")
    table = spec.doc["participant"][person]["fit"]
    if not isinstance(table, dict):
        raise at.error("", "must be a table of gamodel fit-model options (c3d = ..., ...)")
    table = {k.replace("-", "_"): (v, at) for k, v in table.items()}
    merged = {"model": options["model"], **table} if "model" in options else table
    out = spec.out / SUBJECTS / f"{person}.yaml"
    argv = _argv(spec, "fit-model", merged)
    args = _parsed(spec, "fit-model", argv, out, merged, at)
    return J.Job(f"{SUBJECTS}/{person}", "fit-model", tuple(argv), out,
                 J.input_files("fit-model", args))


def track_job(spec: Spec, at: Place, table: dict, defaults: dict, levels: dict, fits: dict):
    """(Job, its Place, its rendering Job or None) of one trial: the defaults, its participant's
    level, its own options; its model the fitted subject's when the participant has one, its
    detections and calibration the rendering's when it has a ``render`` table."""
    name, person = _trial_name(at, table), _trial_person(at, table, levels)
    own = level(spec, table, at, OWN_KEYS, ("render",))
    merged = {**(levels[person] if person else defaults), **own}
    fit, render = fits.get(person), render_job(spec, at, name, table)
    pending = ("model",) * bool(fit) + ("calib", "detections") * bool(render)
    if fit is not None:  # the participant's fitted subject replaces the model
        merged["model"] = (str(fit.out), merged.get("model", (None, at))[1])
    if render is not None:
        merged.update(detections=(str(render.out / "detections.csv"), at),
                      calib=(str(render.out / "calib.toml"), at))
    argv, out = _argv(spec, "track", merged), spec.out / name
    args = _parsed(spec, "track", argv, out, merged, at, pending)
    if fit is None and J.model_file(args.model) is None:
        raise merged["model"][1].error("model", f"is not a packaged model or a file "
                                                f"(got {args.model!r})")
    truth = render.out if render else truth_folder(spec, merged, args.detections)
    needs = tuple(j.name for j in (fit, render) if j is not None)
    job = J.Job(name, "track", tuple(argv), out, J.input_files("track", args, pending), needs,
                truth)
    return job, at, render


def _trial_name(at: Place, table: dict) -> str:
    if not isinstance(table.get("name"), str) or not NAME.match(table["name"]):
        raise at.error("name", "must be a name of letters, digits, '.', '_' or '-' (the run "
                               f"folder's; got {table.get('name')!r})")
    return table["name"]


def _trial_person(at: Place, table: dict, levels: dict) -> str | None:
    person = table.get("participant")
    if person is not None and person not in levels:
        raise at.error("participant", f"is not a [participant.NAME] table (got {person!r})")
    return person


def render_job(spec: Spec, trial: Place, name: str, table: dict) -> J.Job | None:
    """A trial's ``render`` table: ``gamodel render`` of its recording (``recording``, and
    that command's options), out DIR/rendered/NAME/, whose detections and calibration the
    trial tracks (and whose truth gives its RMSE)."""
    if "render" not in table:
        return None
    at = spec.at(f"{trial.label}.render")
    for key in ("detections", "calib"):
        if key in table:
            raise trial.error(key, "comes from the trial's render (leave it out)")
    if not isinstance(table["render"], dict):
        raise at.error("", "must be a table of gamodel render options (recording = ..., ...)")
    opts = {k.replace("-", "_"): (v, at) for k, v in table["render"].items()}
    out = spec.out / RENDERED / name
    argv = _argv(spec, "render", opts)
    args = _parsed(spec, "render", argv, out, opts, at)
    return J.Job(f"{RENDERED}/{name}", "render", tuple(argv), out, J.input_files("render", args))


def _argv(spec: Spec, command: str, merged: dict) -> list[str]:
    """The command's argv words of the merged options, in their order."""
    return [w for _, words in _pieces(spec, command, merged) for w in words]


def _pieces(spec: Spec, command: str, merged: dict) -> list[tuple[str, list]]:
    """(dest, its argv words) of each option; a value of the wrong kind refused at its key."""
    known = J.options(command)
    out = []
    for dest, (value, at) in merged.items():
        if dest in OWN_KEYS:
            continue
        if dest not in known:
            raise at.error(dest, f"is not an option of gamodel {command} (expected one of "
                                 f"{', '.join(sorted(known))})")
        try:
            out.append((dest, J.tokens(known[dest], value, spec.base)))
        except ValueError as err:
            raise at.error(dest, str(err)) from None
    return out


def _parsed(spec: Spec, command: str, argv: list, out: Path, merged: dict, at: Place,
            pending=()):
    """The command's parse and checks of ``argv`` (but of the files another job writes), an
    error re-raised at its spec key."""
    try:
        args = J.parse(command, argv + ["--out", str(out)])
        J.check(command, args, pending)
    except GamodelError as err:
        dest = J.origin_dest(err, _pieces(spec, command, merged))
        where = merged[dest][1] if dest in merged else at
        raise where.error(dest if dest in merged else "", J.bare_message(err)) from None
    return args


def truth_folder(spec: Spec, merged: dict, detections: Path) -> Path | None:
    """The trial's truth (for RMSE in the summary): ``truth`` if given, else the detections'
    folder when it holds truth.csv and truth_assoc.csv (a simulated take)."""
    if "truth" in merged:
        value, at = merged["truth"]
        folder = (spec.base / str(value)).resolve()
        if not (folder / "truth.csv").is_file():
            raise at.error("truth", f"must be a folder with truth.csv (got {value!r})")
        return folder
    folder = Path(detections).parent
    ok = all((folder / f).is_file() for f in ("truth.csv", "truth_assoc.csv"))
    return folder if ok else None


def _check_names(trials: list) -> None:
    seen = {}
    for job, at, _ in trials:
        if job.name in (SUBJECTS, RENDERED):
            raise at.error("name", f"{job.name!r} is the folder of the batch's own steps")
        if job.name in seen:
            raise at.error("name", f"is also the name of {seen[job.name]} ({job.name!r})")
        seen[job.name] = at.label


def check_outputs(out: Path, jobs: list) -> None:
    """DIR a folder that can be written, and no job's output taken by the wrong kind of file."""
    from gamodel.io import check_output_dir
    check_output_dir(out, overwrite=True)  # DIR holds earlier runs: only its writability
    for job in jobs:
        folder = job.command != "fit-model"
        if job.out.is_file() if folder else job.out.is_dir():
            kind = "a file" if folder else "a folder"
            raise InputError(f"exists and is {kind}; it is {job.name}'s output", file=str(job.out))

