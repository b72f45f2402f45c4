"""Matching a recording's marker labels to a model's markers, and picking the shipped model that
fits a recording's marker set best (``gamodel fit-model`` without ``--model``).

A model marker matches a recording label when one of its names (the marker's name, then its
``aliases:`` in the YAML, then an explicit ``--map`` entry before both) equals the label exactly,
or without the label's subject prefix (``meinard:LKNE`` is ``LKNE``), or ignoring case and which
separator (spaces, underscores, dots, hyphens) is used (``r knee 1`` is ``R_KNEE_1``, but
``l_toe`` is not ``LTOE``: a separator is never dropped, as in
:func:`gamodel.data.render.resolve_label`). Written here rather than with
:func:`gamodel.data.render.resolve_label` because ranking models needs every label's match at
once, without raising on the first marker a model lacks.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from gamodel.errors import InputError

_SEP = re.compile(r"[\s_.\-]+")
MIN_MATCHED = 3  # fewer markers than this cannot fix a rigid segment: no model "matches"


@dataclass(frozen=True)
class Match:
    """How one model's markers map onto a recording's labels.

    cols: per model marker, the recording column (None: missing); matched: (marker, label) pairs;
    missing: model markers with no label; extra: recording labels no marker uses.
    """

    model: str
    cols: tuple
    matched: tuple
    missing: tuple
    extra: tuple

    @property
    def n_matched(self) -> int:
        return len(self.matched)


def _keys(label: str) -> tuple[str, str, str]:
    """The label as written, without its subject prefix, and that folded (case and separators)."""
    bare = str(label).split(":")[-1].strip()
    return str(label), bare, _SEP.sub("_", bare).casefold()


def _find(names, keyed) -> int | None:
    """The recording column one of ``names`` matches (first name, strictest key first); a name
    matching several labels equally is an error (two subjects' ``LKNE``)."""
    for name in names:
        want = _keys(name)
        for level in range(3):
            hits = [i for i, k in keyed if k[level] == want[level] and k[level]]
            if len(hits) > 1:
                raise InputError(f"matches several recording labels (columns {hits})",
                                 key=f"marker {name!r}")
            if hits:
                return hits[0]
    return None


def match_labels(spec, labels, mapping: dict | None = None) -> Match:
    """Match the model ``spec`` (gamodel.kinematics.spec.Model) to the recording ``labels``;
    ``mapping`` {model marker: recording label} is tried before the marker's own names."""
    mapping = mapping or {}
    keyed = [(i, _keys(lab)) for i, lab in enumerate(labels)]
    cols, taken = [], set()
    for m in spec.markers:
        names = ([mapping[m.name]] if m.name in mapping else []) + [m.name, *m.aliases]
        col = _find(names, [(i, k) for i, k in keyed if i not in taken])
        cols.append(col)
        if col is not None:
            taken.add(col)
    names = [m.name for m in spec.markers]
    matched = tuple((n, labels[c]) for n, c in zip(names, cols) if c is not None)
    missing = tuple(n for n, c in zip(names, cols) if c is None)
    extra = tuple(str(lab) for i, lab in enumerate(labels) if i not in taken and str(lab).strip())
    return Match(spec.name, tuple(cols), matched, missing, extra)


def rank_models(labels, candidates=None) -> list[tuple[str, Match]]:
    """Every shipped model (or ``candidates``: names or paths) matched to ``labels``, best first:
    highest matched minus half the missing (a full-body model does not win a lower-body
    recording by one stray trunk label, nor a 4-marker model a partly labelled recording of a
    larger set), then most matched, then name."""
    from gamodel.kinematics.parse import load_model
    from gamodel.kinematics.spec import shipped_models
    names = list(shipped_models() if candidates is None else candidates)
    out = [(name, match_labels(load_model(name), labels)) for name in names]
    return sorted(out, key=lambda nm: (0.5 * len(nm[1].missing) - nm[1].n_matched,
                                       -nm[1].n_matched, nm[0]))


def best_model(labels, source: str = "recording") -> tuple[str, Match, list]:
    """(name, Match, runners-up [(name, Match)]) of the shipped model matching ``labels`` best;
    InputError when none matches at least :data:`MIN_MATCHED` markers."""
    ranked = rank_models(labels)
    name, match = ranked[0]
    if match.n_matched < MIN_MATCHED:
        raise InputError(f"no shipped model matches its marker labels (best: {name} with "
                         f"{match.n_matched}); give --model", file=source)
    return name, match, [nm for nm in ranked[1:] if nm[1].n_matched]


def format_match(match: Match, n_markers: int) -> str:
    """The matched, missing and extra markers of a match, one line each."""
    pairs = ", ".join(n if lab.split(":")[-1] == n else f"{n}={lab}" for n, lab in match.matched)
    return "\n".join([
        f"matched {match.n_matched} of {n_markers} model markers: {pairs or '-'}",
        f"missing (no label in the recording): {', '.join(match.missing) or '-'}",
        f"extra (recording labels not in the model): {', '.join(match.extra) or '-'}"])


def format_choice(name: str, match: Match, runners: list, n_markers: int) -> str:
    """The picked model, its runners-up with their counts, and its match."""
    others = ", ".join(f"{n} ({m.n_matched} of {len(m.cols)})" for n, m in runners[:4]) or "none"
    return (f"model: {name} (matches {match.n_matched} of its {n_markers} markers; "
            f"runners-up: {others})\n" + format_match(match, n_markers))
