"""Which models are the project's own: they alone regenerate into the package.

Import-light (no jinja2 or symengine), for :mod:`codegen.cli` and :mod:`codegen.emit` alike.
"""

from __future__ import annotations

from pathlib import Path

from gamodel.kinematics.spec import available_models, standard_model_path


def packaged(source) -> bool:
    """Whether ``source`` is one of the project's own models: a packaged name, or a YAML file in
    gamodel/models/ (resolved as :func:`gamodel.kinematics.parse.load_model` does)."""
    path = Path(str(source))
    if str(source) in available_models() and not path.exists():
        return True
    folder = standard_model_path("leg").parent.resolve()
    return path.suffix == ".yaml" and path.is_file() and path.resolve().parent == folder


def regen_command(source) -> str:
    """The regeneration command a generated file's header names: in place for a packaged model,
    with ``--out`` for a user's (which must never be regenerated into the package)."""
    if packaged(source):
        return f"gamodel generate {Path(str(source)).stem}"
    return f"gamodel generate {Path(str(source)).name} --out FOLDER (FOLDER: where this file is, never the package)"
